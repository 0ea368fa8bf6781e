// The coupling layer (libbpmCoupling): the particles as seen by the fluid
// and the exchange fields Ksl, Us, Fp. The void-fraction and force models
// (constant/couplingProperties) are selected in createFields.H.

bpm::couplingParticles couplingParticles(mesh);

bpm::momentumExchange exchange(mesh);

// The bonds as the permeability model sees them (intact, broken)
bpm::bondNetwork bondNetwork;

// The DEM step count and particle count of the last exchange's location:
// the second exchange of a fluid step (after the fluid solve, the DEM not
// stepped since) reuses the location, the void fraction and the bond
// network (couple.H)
std::uint64_t coupledDemSteps = 0;
label coupledParticles = -1;

// Per-particle fluid force [N] and drag coefficient [kg/s]
vectorField particleForce;
scalarField particleBeta;

// Seconds spent in the coupling (location, void fraction, forces) and in
// its parts: location; void fraction (with n_f, nPhi); forces (models,
// exchange fields, copy into libdem)
double couplingSeconds = 0;
double couplingLocationSeconds = 0;
double couplingVoidFractionSeconds = 0;
double couplingForceSeconds = 0;
label nCouplings = 0;

Info<< nl;

// The injection record (couplingProperties' optional `injection`
// sub-dictionary: the borehole patch): postProcessing/injection/breaks.dat
bpm::injectionTable injection(couplingProperties, mesh);
