/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "permeabilityModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::bpm::permeabilityModel>
Foam::bpm::permeabilityModel::New
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
{
    const word modelType
    (
        couplingDict.getOrDefault<word>("permeabilityModel", "none")
    );

    Info<< "Selecting permeability model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict,
            "permeabilityModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<permeabilityModel>
    (
        cstrIter()(couplingDict.optionalSubDict(modelType + "Coeffs"), mesh)
    );
}


// ************************************************************************* //
