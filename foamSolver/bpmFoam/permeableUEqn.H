// Momentum with a permeability model's tensor resistance K (SPEC 5b),
// included by UEqn.H: as OpenFOAM's porousSimpleFoam with implicit
// porosity, the resistance is kept out of the matrix and its diagonal is
// taken as the tensor
//     AU = A I + K/rho,     rTU = AU^-1,
// so that U = rTU & (H + K Us/rho + n g - n grad(p)/rho): implicit in K
// at any size (a tight rock's K/rho ~ 1e12 1/s against 1/dt ~ 1e4). The
// scalar drag of the force models (Ksl) stays in UEqn.
//
// Differences from the scalar-drag path, written down: the pressure and
// body forces enter as cell gradients (not as face fluxes: a hydrostatic
// state is kept to discretisation error, not exactly), no ddtCorr, and
// constrainPressure is not applied (fixedFluxPressure patches are not
// supported with a permeability model; use zeroGradient or fixedValue).
{
    const scalarField A(UEqn.A());

    trTU = tmp<volTensorField>::New
    (
        IOobject
        (
            "rTU",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedTensor(dimTime, Zero),
        zeroGradientFvPatchTensorField::typeName
    );
    volTensorField& rTU = trTU.ref();

    // A real fluid's density cell by cell (rhoField), else rho0
    const bool cellRho = fluid.variable();
    // inv(A I + K/rho) from K's eigen-decomposition (the model's): a
    // cofactor inverse cancels to zero (a floating-point exception) when K
    // spans 1e6 and more between along and across a crack
    forAll(A, celli)
    {
        const scalar rhoc = cellRho ? rhoField[celli] : rho.value();
        rTU[celli] = permeability->rTU(celli, A[celli], rhoc);
    }
    rTU.correctBoundaryConditions();

    if (pimple.momentumPredictor())
    {
        // U = rTU & (H + K Us/rho + n g - n grad(p)/rho), cell by cell in
        // K's eigenbasis (permeabilityModel::rTUdot; not the field product
        // rTU & tmp, which aliases: permeablePEqn.H, HbyA)
        const volVectorField b
        (
            "bU",
            cellRho
          ? UEqn.H() + n*g - n*fvc::grad(p)/rhoField
          : UEqn.H() + n*g - n*fvc::grad(p)/rho
        );
        forAll(U, celli)
        {
            const scalar rhoc = cellRho ? rhoField[celli] : rho.value();
            U[celli] = permeability->rTUdot(celli, A[celli], rhoc, b[celli]);
        }
        U.correctBoundaryConditions();
    }
}
