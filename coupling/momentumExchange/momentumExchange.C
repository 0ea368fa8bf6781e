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
    const vectorField& force,
    const scalarField& beta
)
{
    scalarField& K = Ksl_.primitiveFieldRef();
    vectorField& Us = Us_.primitiveFieldRef();
    vectorField& Fp = Fp_.primitiveFieldRef();

    K = Zero;
    Us = Zero;
    Fp = Zero;

    const labelList& cell = particles.cell();
    const vectorField& v = particles.v();

    forAll(cell, i)
    {
        const label c = cell[i];
        if (c >= 0)
        {
            K[c] += beta[i];
            Us[c] += beta[i]*v[i];
            Fp[c] += force[i];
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
