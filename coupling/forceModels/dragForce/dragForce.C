/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "dragForce.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Law>
Foam::bpm::forceModels::dragForce<Law>::dragForce
(
    const dictionary& coeffs,
    const fvMesh& mesh,
    const fluidProperties& fluid
)
:
    forceModel(coeffs, mesh, fluid),
    UName_(coeffs.getOrDefault<word>("U", "U")),
    nName_(coeffs.getOrDefault<word>("n", "n"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Law>
void Foam::bpm::forceModels::dragForce<Law>::addForce
(
    const couplingParticles& particles,
    vectorField& force,
    scalarField& beta
) const
{
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    const volScalarField& n = mesh_.lookupObject<volScalarField>(nName_);

    const scalar mu = fluid_.mu().value();
    const scalar rho = fluid_.rho().value();

    const labelList& cell = particles.cell();
    const vectorField& v = particles.v();
    const scalarField& d = particles.d();
    const scalarField& V = particles.V();

    const vectorField Up(particles.interpolate(U, interpolation_));
    const scalarField np(particles.interpolate(n, interpolation_));

    forAll(cell, i)
    {
        if (cell[i] < 0)
        {
            continue;
        }

        const vector slip = Up[i] - v[i];
        const ::bpm::correlations::DragInput in
        {
            np[i], mag(slip), d[i], mu, rho
        };
        const scalar b = Law::betaPerVolume(in)*V[i];

        force[i] += b*slip;
        beta[i] += b;
    }
}


// ************************************************************************* //
