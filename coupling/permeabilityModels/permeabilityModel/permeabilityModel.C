/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

\*---------------------------------------------------------------------------*/

#include "permeabilityModel.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
    defineTypeNameAndDebug(permeabilityModel, 0);
    defineRunTimeSelectionTable(permeabilityModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bpm::permeabilityModel::permeabilityModel
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    coeffs_(coeffs),
    mesh_(mesh),
    K_
    (
        IOobject
        (
            "Kperm",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedSymmTensor(dimDensity/dimTime, Zero),
        zeroGradientFvPatchSymmTensorField::typeName
    ),
    KAxes_(mesh.nCells(), tensor::I),
    KValues_(mesh.nCells(), Zero),
    k_
    (
        IOobject
        (
            "kPerm",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedSymmTensor(dimArea, Zero),
        zeroGradientFvPatchSymmTensorField::typeName
    ),
    Us_
    (
        IOobject
        (
            "UsPerm",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    pumping_
    (
        IOobject
        (
            "pumping",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tensor Foam::bpm::permeabilityModel::rTU
(
    const label c,
    const scalar A,
    const scalar rho
) const
{
    const tensor& a = KAxes_[c];
    const vector& kappa = KValues_[c];
    tensor r(Zero);
    for (direction i = 0; i < 3; ++i)
    {
        const vector ai(a.row(i));
        r += (ai*ai)/(A + kappa.component(i)/rho);
    }
    return r;
}


Foam::vector Foam::bpm::permeabilityModel::rTUdot
(
    const label c,
    const scalar A,
    const scalar rho,
    const vector& b
) const
{
    const tensor& a = KAxes_[c];
    const vector& kappa = KValues_[c];
    const vector& us = Us_[c];
    vector r(Zero);
    for (direction i = 0; i < 3; ++i)
    {
        const vector ai(a.row(i));
        const scalar ki = kappa.component(i)/rho;
        r += ai*(((ai & b) + ki*(ai & us))/(A + ki));
    }
    return r;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::bpm::permeabilityModel::readCoeff
(
    const word& keyword,
    const bool positive,
    const std::optional<scalar> defaultValue,
    const scalar upper
) const
{
    if (!coeffs_.found(keyword) && defaultValue)
    {
        return *defaultValue;
    }
    if (!coeffs_.found(keyword))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry '" << keyword << "' is missing in " << coeffs_.name()
            << nl << exit(FatalIOError);
    }
    const scalar value = coeffs_.get<scalar>(keyword);
    if
    (
        !std::isfinite(value) || value < 0 || (positive && value == 0)
     || value > upper
    )
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry '" << keyword << "' in " << coeffs_.name() << " is "
            << value << "; expected a finite value "
            << (positive ? "> 0" : ">= 0")
            << (upper < GREAT ? " and <= " + std::to_string(upper) : "")
            .c_str() << nl << exit(FatalIOError);
    }
    return value;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bpm::permeabilityModel::addForce
(
    const couplingParticles& particles,
    const particleCellWeights& weights,
    const volScalarField& n,
    const volVectorField& U,
    const volVectorField& darcyDrag,
    vectorField& force
) const
{
    const scalarField& V = particles.V();

    for (label i = 0; i < weights.size(); ++i)
    {
        for (label k = weights.begin(i); k < weights.end(i); ++k)
        {
            const label c = weights.cell(k);
            const scalar solid = 1 - n[c];
            if (solid <= SMALL)
            {
                continue;
            }
            const vector D =
                (1 - pumping_[c])*darcyDrag[c]
              + pumping_[c]*(K_[c] & (U[c] - Us_[c]));
            force[i] += weights.weight(k)*V[i]/solid*D;
        }
    }
}


// ************************************************************************* //
