// The fluid (SPEC 5, Eq 10): constant viscosity and density rho (read in
// createFields.H), pressure p [Pa], interstitial velocity U, its face flux
// phi, the void fraction n and the fluid-volume flux nPhi = n_f phi.
// Weakly compressible (c_f > 0 in transportProperties): the density field
// rhoField = rho (1 + c_f (p - p0)) of the mass balance (pEqn.H); the
// momentum equation keeps the constant rho (= rho0, see pEqn.H).

const bpm::fluidProperties& fluid = fluidPtr();

const dimensionedScalar& rho = fluid.rho();
const dimensionedScalar& nu = fluid.nu();

if (fluid.compressible())
{
    Info<< "Weakly compressible fluid: rho = " << rho.value()
        << " (1 + " << fluid.compressibility().value() << " (p - "
        << fluid.p0().value() << ")) kg/m^3, p in Pa" << nl << endl;
}
else
{
    Info<< "Incompressible fluid (compressibility 0)" << nl << endl;
}

// Gravity, Eq 10's n g: constant/g if present, zero without it (the DEM's
// gravity is set apart, in demProperties' integration dictionary)
uniformDimensionedVectorField g
(
    IOobject
    (
        "g",
        runTime.constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    ),
    dimensionedVector("g", dimAcceleration, Zero)
);

Info<< "Fluid gravity g = " << g.value() << " m/s^2" << nl << endl;

Info<< "Reading field p [Pa]\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U (interstitial velocity)\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

// Void fraction: computed from the particles (voidFractionModel)
volScalarField n
(
    IOobject
    (
        "n",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);

surfaceScalarField nf("nf", fvc::interpolate(n));

Info<< "Reading/calculating face flux field phi\n" << endl;
surfaceScalarField phi
(
    IOobject
    (
        "phi",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    fvc::flux(U)
);

surfaceScalarField nPhi
(
    IOobject
    (
        "nPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    nf*phi
);

// The density of the mass balance [kg/m^3]; written only when compressible
volScalarField rhoField
(
    IOobject
    (
        "rho",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        fluid.compressible() ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
    ),
    rho*(1 + fluid.compressibility()*(p - fluid.p0()))
);

// The dynamic viscosity of each cell [Pa s] (the permeability model's
// n^2 mu/k)
volScalarField muField
(
    IOobject
    (
        "mu",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    mesh,
    fluid.mu(),
    zeroGradientFvPatchScalarField::typeName
);

// psi = d rho/d p [kg/(m^3 Pa)] and, for a real fluid (model CO2 or water
// in transportProperties), rho, psi and mu of every cell from p
volScalarField psiField
(
    IOobject
    (
        "psi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    rhoField*fluid.compressibility()
);

if (fluid.variable())
{
    fluid.correct(p, rhoField, psiField, muField);
    rhoField.oldTime();
    muField.writeOpt() = IOobject::AUTO_WRITE;
    Info<< "Real fluid (" << fluid.model() << "): rho from "
        << gMin(rhoField.primitiveField()) << " to "
        << gMax(rhoField.primitiveField()) << " kg/m^3, mu from "
        << gMin(muField.primitiveField()) << " to "
        << gMax(muField.primitiveField()) << " Pa s" << nl << endl;
}

// A compressible fluid's storage term fixes the pressure level: no
// reference cell. The old-time p is kept from the first step on (the
// storage term's ddt(n, p))
// Cell vectors of face fluxes (U from the corrected flux): the mesh's
// inverse geometric tensors, once (bpm::cellReconstruction)
const bpm::cellReconstruction cellReconstruct(mesh);

label pRefCell = 0;
scalar pRefValue = 0.0;
if (fluid.compressible())
{
    p.oldTime();
}
else
{
    setRefCell(p, pimple.dict(), pRefCell, pRefValue);
}
mesh.setFluxRequired(p.name());
