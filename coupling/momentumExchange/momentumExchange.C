/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "momentumExchange.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::momentumExchange::momentumExchange(const fvMesh& mesh)
:
    mesh_(mesh),
    Ksl_
    (
        IOobject
        (
            "Ksl",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimDensity/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    Us_
    (
        IOobject
        (
            "Us",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    Fp_
    (
        IOobject
        (
            "Fp",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::momentumExchange::update
(
    const couplingParticles& particles,
    const particleCellWeights& weights,
    const vectorField& force,
    const scalarField& beta
)
{
    if (weights.size() != particles.size())
    {
        FatalErrorInFunction
            << "Cell weights of " << weights.size() << " particles for "
            << particles.size() << " coupled particles"
            << exit(FatalError);
    }

    scalarField& K = Ksl_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();
    vectorField& Fp = Fp_.primitiveFieldRef();

    K = Zero;
    Us = Zero;
    Fp = Zero;

    const vectorField& v = particles.v();

    forAll(v, i)
    {
        for (label k = weights.begin(i); k < weights.end(i); ++k)
        {
            const label c = weights.cell(k);
            const scalar w = weights.weight(k);
            K[c] += w*beta[i];
            Us[c] += w*beta[i]*v[i];
            Fp[c] += w*force[i];
        }
    }

    const scalarField& V = mesh_.V();

    forAll(K, c)
    {
        if (K[c] > 0)
        {
            Us[c] /= K[c];
        }
        K[c] /= V[c];
        Fp[c] /= V[c];
    }

    Ksl_.correctBoundaryConditions();
    Us_.correctBoundaryConditions();
    Fp_.correctBoundaryConditions();
}


// ************************************************************************* //
