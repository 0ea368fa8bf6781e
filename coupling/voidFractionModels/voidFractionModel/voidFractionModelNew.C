/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::bpm::voidFractionModel>
Foam::bpm::voidFractionModel::New
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
{
    const word modelType(couplingDict.get<word>("voidFractionModel"));

    Info<< "Selecting void fraction model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict,
            "voidFractionModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<voidFractionModel>
    (
        cstrIter()(couplingDict.optionalSubDict(modelType + "Coeffs"), mesh)
    );
}


// ************************************************************************* //
