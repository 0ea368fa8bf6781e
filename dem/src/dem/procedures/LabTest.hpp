// LabTest: numerical laboratory tests on a bonded sample (SPEC 3, Lab
// tests): uniaxial compression (UCS, E, nu), direct tension (T), the
// Brazilian test (sigma_t = 2F/(pi D t)), the triaxial test (peak axial
// stress under a confining stress, with the Mohr-Coulomb and Hoek-Brown
// fits over confinements) and the loading-rate check.
// Procedures after Potyondy & Cundall 2004 (doi:10.1016/j.ijrmms.2004.09.011,
// sections 3.2-3.3) and the ISRM suggested methods (Brazilian: Bieniawski &
// Hawkes 1978, doi:10.1016/0148-9062(78)91677-7).
//
// Every test works on a copy of the sample (a World from dem::generateSample
// or io::readState whose first six walls are the box xMin xMax yMin yMax zMin
// zMax, normals inward; without them the particles' extent is the box) and
// runs in three phases:
//
//   1 release   uniaxial: the lateral walls are moved out of reach, the
//               zMin/zMax walls stay, fixed, as the platens (PFC's
//               procedure; the walls keep their indices and contacts);
//               direct tension: every wall moved away; Brazilian: the disc
//               (centres inside the cylinder, held by a bond to it) is cut
//               out into a new World without walls. The sample is cycled
//               until mean |unbalanced force| / mean |contact and bond
//               force| < relaxForceRatio: the locked-in stress of the
//               genesis is released (uniaxial: laterally; the axial part
//               the platens hold stays, a few % of the UCS);
//   2 seat      Brazilian: two platens (walls normal to z) at the disc's
//               extreme particle surfaces; direct tension: the grips, the
//               bonded particles whose centres lie within gripDepth of the
//               top and bottom surfaces (velocity and spin fixed);
//   3 load      platens or grips move together/apart symmetrically, each at
//               half of strainRate*L0, with no servo; a curve row every
//               recordStrain of axial strain. L0: the platen gap or, in
//               direct tension, the free length between the grips, z
//               extent - 2 gripDepth (the grips are rigid).
//
// Definitions (sign convention: positive in the loading sense, compression
// for uniaxial and Brazilian, extension for direct tension, for stresses and
// all strains):
//   axial strain     relative platen/grip displacement / L0
//   lateral strains  least-squares fit of the bonded particles' displacement
//                    since loading began against their position then:
//                    eps_xx = cov(x, u_x)/var(x) (eps_yy likewise), sign
//                    flipped in compression tests
//   axial stress     mean of the two platen (grip) forces / A, A the box
//                    cross-section (xMax - xMin)(yMax - yMin) of the sample
//   Brazilian        sigma = 2F/(pi D t), F the mean platen force, D and t
//                    the nominal cut (disc axis along y, loaded along z)
//   strength         the peak stress (UCS, T, sigma_t), tracked every step
//   crack initiation the stress at the first curve row where the breaks
//                    since loading began reach 1 % of those at the peak
//                    (at least one): sigma_ci, reported as sigma_ci/UCS
//   triaxial         release as uniaxial, then all six box walls servo to
//                    the confining stress sigma_3 (phase 1b, until every
//                    wall is within confiningTolerance of it and the force
//                    ratio below relaxForceRatio); then the zMin/zMax walls
//                    load as platens while the four lateral walls hold
//                    sigma_3 by servo. The curve's stress is the deviator
//                    q = sigma_1 - sigma_3, sigma_1 the mean platen force
//                    over the present cross-section between the lateral
//                    walls; strength = sigma_3 + peak q, E and nu from q
//   E                slope of the least-squares line stress vs axial strain
//                    through the curve rows before the peak whose stress is
//                    within [fitLow, fitHigh] of the peak (default 10-50 %:
//                    above the seating toe, below the crack damage onset)
//   nu               -slope of mean lateral strain vs axial strain through
//                    the same rows (tangent Poisson ratio; the slope is
//                    insensitive to the strain at the first row)
//   stop             the stress has fallen below stopFraction of the peak
//                    after bonds broke, or the axial strain reached
//                    maxStrain
#pragma once

#include "dem/Vec3.hpp"

#include "dem/parallel/Communicator.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dem
{

class World;

enum class LabTestType
{
    uniaxialCompression, directTension, brazilian, triaxial
};

//- "uniaxialCompression", "directTension", "brazilian", "triaxial"
const char* labTestName(LabTestType test);

//- Inputs of a lab test; entries a test does not use are ignored
struct LabTestParameters
{
    // ---- loading ----
    double strainRate = 0.5;      //!< closing/opening speed / L0 [1/s]
    double maxStrain = 0.02;      //!< stop at this axial strain [-]
    double stopFraction = 0.7;    //!< stop below this * peak after it [-]
    double recordStrain = 2e-5;   //!< curve row every this strain [-]
    //- Platen-particle friction [-]; < 0: the test's default, 0 for
    //  uniaxial compression (no end constraint) and 0.5 for the Brazilian
    //  test (a disc between frictionless platens rolls off its contacts,
    //  and local damping does not damp that rigid rotation)
    double platenFriction = -1.0;

    // ---- release (phase 1) ----
    double relaxForceRatio = 1e-3;        //!< released when below [-]
    std::uint64_t relaxMinSteps = 200;
    std::uint64_t relaxMaxSteps = 50000;  //!< give up (reported) after

    // ---- integration overrides of the sample's settings ----
    double damping = -1.0;        //!< local damping; < 0: the sample's
    int densityScaling = -1;      //!< 0 off, 1 on, < 0: the sample's

    // ---- E and nu ----
    double fitLow = 0.1;          //!< fit range, fraction of the peak [-]
    double fitHigh = 0.5;

    // ---- direct tension ----
    double gripDepth = 0.0;       //!< [m]; 0: 2 max radius

    // ---- Brazilian ----
    double discDiameter = 0.0;    //!< D [m]; 0: min(Lx, Lz) of the box
    double discThickness = 0.0;   //!< t [m]; 0: min(Ly, D/2)
    // ---- triaxial ----
    double confiningStress = 0.0;     //!< sigma_3 [Pa], >= 0
    double confiningTolerance = 0.01; //!< walls within this of sigma_3 [-]

    //- Progress lines at every this fraction of maxStrain (0: none)
    double progressFraction = 0.1;

    // ---- decomposed loading (World::decompose) ----
    //- Given: the loading phase runs decomposed over its ranks (the
    //  release and the set-up before it run whole on every rank, which
    //  all call the test alike); every rank gets the same result
    std::shared_ptr<Communicator> communicator;
    //- Boxes nx x ny x nz; 0 0 0: as many as ranks along x
    std::array<int, 3> cells{0, 0, 0};
};

//- One curve row
struct LabTestPoint
{
    double time;              //!< since loading began [s]
    double axialStrain;       //!< [-]
    double lateralStrain[2];  //!< x, y [-]
    double force;             //!< mean platen/grip force [N]
    double stress;            //!< [Pa]
    std::size_t broken;       //!< bonds broken since loading began
    std::size_t tension;      //!< of which in tension
    std::size_t shear;        //!< of which in shear
};

enum class LabTestStop { postPeak, maxStrain };

struct LabTestResult
{
    LabTestType test = LabTestType::uniaxialCompression;
    std::vector<LabTestPoint> curve;

    // ---- results ----
    double strength = 0.0;        //!< peak stress: UCS, T, sigma_t, sigma_1 [Pa]
    double crackInitiation = 0.0; //!< sigma_ci (triaxial: of q) [Pa]; NaN
                                  //!  without a break before the peak
    double confiningStress = 0.0; //!< sigma_3 (triaxial) [Pa]
    double deviatorStrength = 0.0;//!< peak q = sigma_1 - sigma_3 (triaxial)
    std::uint64_t confineSteps = 0;   //!< phase 1b steps (triaxial)
    bool confineConverged = true;     //!< walls at sigma_3 before loading
    double peakForce = 0.0;       //!< [N]
    double peakStrain = 0.0;      //!< axial strain at the peak [-]
    double youngModulus = 0.0;    //!< [Pa]; NaN if too few fit rows
    double poissonRatio = 0.0;    //!< [-]; NaN if too few fit rows
    double fitR2 = 0.0;           //!< of the E line [-]
    std::size_t fitPoints = 0;    //!< curve rows in the fit
    LabTestStop stop = LabTestStop::maxStrain;

    // ---- geometry ----
    double length = 0.0;          //!< L0: platen gap; between grips [m]
    double area = 0.0;            //!< A [m^2] (Brazilian: pi D t/2)
    double width[2] = {0, 0};     //!< box extents in x, y [m]
    double discDiameter = 0.0;    //!< D [m] (Brazilian)
    double discThickness = 0.0;   //!< t [m] (Brazilian)
    double gripDepth = 0.0;       //!< [m] (direct tension)
    std::size_t nGrip[2] = {0, 0};    //!< bottom, top grip particles

    // ---- the specimen ----
    std::size_t nParticles = 0;   //!< in the tested world
    std::size_t nBonds = 0;       //!< intact at the start of loading
    std::size_t nDropped = 0;     //!< Brazilian: cut particles without bonds
    std::size_t broken = 0;       //!< during loading
    std::size_t tension = 0;
    std::size_t shear = 0;

    // ---- release ----
    std::uint64_t relaxSteps = 0;
    double relaxForceRatio = 0.0; //!< reached [-]
    bool relaxConverged = false;
    std::size_t relaxBroken = 0;  //!< bonds broken by the release

    // ---- run ----
    double strainRate = 0.0;      //!< [1/s]
    double platenSpeed = 0.0;     //!< of each platen/grip [m/s]
    double platenFriction = 0.0;  //!< [-]
    double timeStep = 0.0;        //!< [s]
    std::uint64_t steps = 0;      //!< loading steps
    double duration = 0.0;        //!< loading time [s]
    double seconds = 0.0;         //!< wall clock, all phases [s]
    std::size_t nDensityScaled = 0;
};

//- Progress lines (the utility prints them OpenFOAM-style)
using LabTestLog = std::function<void(const std::string&)>;

//- Throws std::invalid_argument naming the parameter
void checkLabTestParameters(const LabTestParameters& p);

LabTestResult uniaxialCompression
(
    const World& sample, const LabTestParameters& p,
    const LabTestLog& log = LabTestLog()
);

LabTestResult directTension
(
    const World& sample, const LabTestParameters& p,
    const LabTestLog& log = LabTestLog()
);

LabTestResult brazilian
(
    const World& sample, const LabTestParameters& p,
    const LabTestLog& log = LabTestLog()
);

//- Triaxial compression at p.confiningStress (the header's procedure); the
//  sample needs its box walls
LabTestResult triaxialCompression
(
    const World& sample, const LabTestParameters& p,
    const LabTestLog& log = LabTestLog()
);

//- Strength envelopes through (sigma_3, sigma_1) peaks [Pa]:
//  Mohr-Coulomb, the least-squares line sigma_1 = a + b sigma_3 with
//  b = (1 + sin phi)/(1 - sin phi), a = 2 c cos phi/(1 - sin phi);
//  Hoek-Brown for intact rock (s = 1, a = 1/2), sigma_1 = sigma_3 +
//  sigma_ci sqrt(m_i sigma_3/sigma_ci + 1), as the least-squares line
//  (sigma_1 - sigma_3)^2 = sigma_ci^2 + m_i sigma_ci sigma_3. NaN where
//  fewer than 2 distinct confinements are given or the fit has no meaning
//  (b <= 1, a negative intercept).
struct StrengthEnvelope
{
    double cohesion = 0.0;        //!< c [Pa]
    double frictionAngle = 0.0;   //!< phi [rad]
    double r2MohrCoulomb = 0.0;   //!< R^2 of the line
    double sigmaCi = 0.0;         //!< Hoek-Brown sigma_ci [Pa]
    double mi = 0.0;              //!< Hoek-Brown m_i [-]
    double r2HoekBrown = 0.0;     //!< R^2 of its line
};

StrengthEnvelope fitStrengthEnvelope
(
    const std::vector<double>& sigma3, const std::vector<double>& sigma1
);

//- One of the four by type
LabTestResult runLabTest
(
    LabTestType test, const World& sample, const LabTestParameters& p,
    const LabTestLog& log = LabTestLog()
);

//- The loading-rate check (SPEC 3): the test at strainRate and at half of it
struct RateCheckResult
{
    LabTestResult rate;           //!< at p.strainRate
    LabTestResult halfRate;       //!< at p.strainRate/2
    double strengthChange = 0.0;  //!< |s(r/2) - s(r)| / s(r/2) [-]
    double modulusChange = 0.0;   //!< the same for E (NaN if no E) [-]

    //- SPEC 3: slow enough when the strength changes by less than this
    static constexpr double tolerance = 0.02;
    bool slowEnough() const { return strengthChange < tolerance; }
};

RateCheckResult loadingRateCheck
(
    LabTestType test, const World& sample, const LabTestParameters& p,
    const LabTestLog& log = LabTestLog()
);

// ---- pieces (also used by the tests and the utility) ------------------------

//- The sample's box: its first six walls when they are genesis's box
//  (xMin xMax yMin yMax zMin zMax, normals inward), else the extent of the
//  particle surfaces. Returns true for the walls.
bool labTestBox(const World& sample, Vec3& lo, Vec3& hi);

//- Least-squares line y = a + b x; returns b, sets a and R^2 (NaN if n < 2)
double fitLine
(
    const std::vector<double>& x, const std::vector<double>& y,
    double& intercept, double& r2
);

//- A new world holding the particles with keep[i] != 0 (index order kept)
//  and the intact bonds between them with their loads and strengths; no
//  walls, no fixities, contacts without shear history, time 0, new ids:
//  a copy, World::removeParticles, World::clearLoading
World extractParticles(const World& source, const std::vector<char>& keep);

//- Mean |unbalanced force| / mean |contact and bond normal force| [-];
//  infinity without contacts. The world must be initialised.
double labForceRatio(const World& world);

} // namespace dem
