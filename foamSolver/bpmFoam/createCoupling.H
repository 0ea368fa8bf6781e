// The coupling layer (libbpmCoupling): the particles as seen by the fluid
// and the exchange fields Ksl, Us, Fp. The void-fraction and force models
// (constant/couplingProperties) are selected in createFields.H.

bpm::couplingParticles couplingParticles(mesh);

bpm::momentumExchange exchange(mesh);

// Per-particle fluid force [N] and drag coefficient [kg/s]
vectorField particleForce;
scalarField particleBeta;

// Seconds spent in the coupling (location, void fraction, forces)
double couplingSeconds = 0;

Info<< nl;

// The injection record (couplingProperties' optional `injection`
// sub-dictionary: the borehole patch): postProcessing/injection/breaks.dat
bpm::injectionTable injection(couplingProperties, mesh);
