/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "pressureGradient.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace forceModels
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(forceModel, pressureGradient, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::forceModels::pressureGradient::pressureGradient
(
    const dictionary& coeffs,
    const fvMesh& mesh,
    const fluidProperties& fluid
)
:
    forceModel(coeffs, mesh, fluid),
    pName_(coeffs.getOrDefault<word>("p", "p"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::forceModels::pressureGradient::addForce
(
    const couplingParticles& particles,
    vectorField& force,
    scalarField&
) const
{
    // With the bore wall's traction (boreholeTraction), the gradient of
    // the load pressure <p>Load: the pore pressure beyond the wall
    const word loadName(pName_ + "Load");
    const bool load = mesh_.foundObject<volScalarField>(loadName);
    const volScalarField& p =
        mesh_.lookupObject<volScalarField>(load ? loadName : pName_);
    const volVectorField gradP(fvc::grad(p));

    const labelList& cell = particles.cell();
    const scalarField& V = particles.V();

    const vectorField gradPp(particles.interpolate(gradP, interpolation_));

    forAll(cell, i)
    {
        if (cell[i] >= 0)
        {
            force[i] -= V[i]*gradPp[i];
        }
    }
}


// ************************************************************************* //
