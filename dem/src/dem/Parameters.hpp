// Parameters: the plain structs through which every caller (the OpenFOAM
// solver, utilities, tests, the benchmark) configures libdem. libdem never
// parses files; the OpenFOAM side reads dictionaries and fills these.
//
// SI units throughout: m, kg, s, N, Pa.
#pragma once

#include "dem/Vec3.hpp"

#include <cstdint>

namespace dem
{

//- Linear contact model (particle-particle and particle-wall), SPEC 2.
struct ContactParameters
{
    //- How kn, ks are obtained for a contact
    enum class Stiffness
    {
        modulus,   //!< kn = 2 R~ Ec, R~ = (RA + RB)/2   (paper Eq 2, 3)
        series     //!< kn = knA knB/(knA + knB) from per-particle values (Eq 4, 5)
    };

    Stiffness stiffness = Stiffness::modulus;

    //- Contact effective modulus Ec [Pa] (modulus mode)
    double modulus = 1.0e9;

    //- Normal-to-shear stiffness ratio kn/ks [-] (modulus mode)
    double stiffnessRatio = 1.0;

    //- Particle-particle Coulomb friction coefficient mu [-]
    double friction = 0.5;

    //- Rolling resistance coefficient mu_r [-] of unbonded particle-particle
    //  contacts (PFC's rrlinear): kr = ks Rbar^2, |Mr| <= mu_r Rbar Fn,
    //  Rbar = RA RB/(RA + RB). 0: none (free rolling)
    double rollingFriction = 0.0;
};

//- Parallel bond (Potyondy & Cundall 2004, doi:10.1016/j.ijrmms.2004.09.011)
struct BondParameters
{
    //- How per-bond strengths are drawn from (mean, std)
    enum class Distribution
    {
        normal,    //!< truncated normal: non-positive draws are redrawn
        weibull    //!< two-parameter Weibull with that mean and std
    };

    //- Bond modulus Eb [Pa]: kn_b = Eb/(2 R~) [Pa/m]            (Eq 6)
    double modulus = 1.0e9;

    //- kn_b/ks_b [-]
    double stiffnessRatio = 1.0;

    //- Bond radius multiplier lambda: Rb = lambda min(RA, RB) [-]
    double radiusMultiplier = 1.0;

    //- Tensile strength sigma_c: mean and standard deviation [Pa]
    double tensileStrength = 1.0e7;
    double tensileStrengthStd = 0.0;

    //- Cohesion c of the shear strength tau_c = c + sigma tan(phi) [Pa]
    double cohesion = 1.0e7;
    double cohesionStd = 0.0;

    //- Friction angle phi of the shear strength [rad] (paper: 0)
    double frictionAngle = 0.0;

    //- Distribution of sigma_c and c over the bonds
    Distribution strengthDistribution = Distribution::normal;

    //- Moment contribution factor beta in [0, 1] of the failure check
    //  (PFC5 pb_mcf): sigma = -Fn/A + beta |Ms| Rb/I, tau likewise [-]
    double momentFactor = 1.0;

    //- Group-wise strength reduction (the paper's section 2.2 calibration):
    //  bonds fall into strengthGroups size classes by the smaller radius of
    //  their pair, equal widths over the world's radius range at bonding,
    //  group 0 the largest; group g's sigma_c and c are multiplied by
    //  1 - groupReduction g/(strengthGroups - 1). 1 group: no reduction.
    int strengthGroups = 1;
    double groupReduction = 0.0;

    //- Pairs whose surface gap is at most this are bonded at genesis [m]
    double gapTolerance = 0.0;

    //- The bond law: PFC's parallel bond (with the linear contact beside
    //  it), or the flat joint (Potyondy 2012, models/FlatJoint.hpp), whose
    //  face replaces both. Stiffness per area (modulus, stiffnessRatio),
    //  face radius (radiusMultiplier) and the strengths (sigma_c, c, phi,
    //  their distribution and groups) are the same entries for both.
    enum class Model { parallel, flatJoint };
    Model model = Model::parallel;

    struct FlatJoint
    {
        int radialElements = 1;        //!< Nr >= 1 rings
        int angularElements = 3;       //!< Na >= 3 sectors per ring
        double gappedFraction = 0.0;   //!< elements installed unbonded, [0, 1]
        double installationGap = 0.0;  //!< their opening at installation [m]
        double residualFriction = 0.0; //!< mu of unbonded elements [-]
    };
    FlatJoint flatJoint;
};

//- Time integration (central difference / leapfrog, as PFC)
struct IntegrationParameters
{
    //- Local non-viscous damping alpha [-]: 0.7 quasi-static, 0 dynamic
    double damping = 0.7;

    //- Fraction of the critical time step used [-]
    double safety = 0.8;

    //- A fixed time step [s]; 0: automatic from the stiffest contact/bond
    double timeStep = 0.0;

    //- Verlet skin [m]; 0: half the smallest radius
    double skin = 0.0;

    //- Body acceleration (gravity) [m/s^2], off by default
    Vec3 gravity{0.0, 0.0, 0.0};

    //- Density scaling for quasi-static runs (PFC): each particle's inertial
    //  mass and moment of inertia are raised just enough that the time step
    //  (timeStep, or by default the critical step of the slowest particle
    //  times safety) is stable for it. Gravity still uses the true mass.
    //  Dynamics are not physical with it: use it for genesis, lab tests
    //  and quasi-static loading only.
    bool densityScaling = false;

    //- Re-sort particles along a space-filling curve every this many
    //  neighbour-list rebuilds (0: only at initialisation)
    int sortInterval = 20;
};

//- Degrees of freedom a particle keeps fixed (bit mask)
enum Fixity : std::uint8_t
{
    free = 0,
    fixVelocity = 1,   //!< v is held at its current value
    fixSpin = 2,       //!< w is held at its current value
    fixAll = 3
};

} // namespace dem
