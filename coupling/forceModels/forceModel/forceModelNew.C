/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "forceModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::bpm::forceModel> Foam::bpm::forceModel::New
(
    const word& modelType,
    const dictionary& couplingDict,
    const fvMesh& mesh,
    const fluidProperties& fluid
)
{
    Info<< "Selecting force model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict,
            "forceModels",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<forceModel> model
    (
        cstrIter()
        (
            couplingDict.optionalSubDict(modelType + "Coeffs"),
            mesh,
            fluid
        )
    );
    model->interpolation_ =
        couplingParticles::interpolationScheme(couplingDict);

    return model;
}


Foam::PtrList<Foam::bpm::forceModel> Foam::bpm::forceModel::NewList
(
    const dictionary& couplingDict,
    const fvMesh& mesh,
    const fluidProperties& fluid
)
{
    const wordList modelTypes(couplingDict.get<wordList>("forceModels"));

    PtrList<forceModel> models(modelTypes.size());

    forAll(modelTypes, i)
    {
        models.set(i, New(modelTypes[i], couplingDict, mesh, fluid));
    }

    return models;
}


// ************************************************************************* //
