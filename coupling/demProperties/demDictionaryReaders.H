/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm

Description
    Readers that turn the sub-dictionaries of constant/demProperties into
    libdem's plain parameter structs (dem/src/dem/Parameters.hpp, Wall.hpp,
    Packing.hpp). Every value is checked; an impossible one stops with
    OpenFOAM's FatalIOError naming the file, the lines, the keyword and what
    was expected, before anything is written.

    SI units throughout (m, kg, s, N, Pa); angles in degrees.

Usage
    Sub-dictionary \c contact (linear contact model, SPEC 2; paper Eq 2-5):
    \verbatim
    contact
    {
        stiffness       modulus;    // modulus | series
        modulus         10e9;       // Ec [Pa]: kn = 2 R~ Ec
        stiffnessRatio  2.5;        // kn/ks [-]
        friction        0.5;        // mu [-]
        wallFriction    0;          // particle-wall mu [-]
        rollingFriction 0;          // mu_r [-], unbonded contacts

        // stiffness series only: per-particle values, combined in series
        // normalStiffness 1e7;     // [N/m]
        // shearStiffness  4e6;     // [N/m]
    }
    \endverbatim

    \table
        Property        | Description                   | Required | Default
        stiffness       | modulus or series             | no  | modulus
        modulus         | contact modulus Ec [Pa], > 0  | modulus mode |
        stiffnessRatio  | kn/ks [-], > 0                | modulus mode |
        friction        | Coulomb coefficient [-], >= 0 | yes |
        wallFriction    | particle-wall coefficient, >= 0 | no | 0
        rollingFriction | rolling resistance mu_r [-], >= 0 | no | 0
        normalStiffness | particle kn [N/m], > 0        | series mode |
        shearStiffness  | particle ks [N/m], > 0        | series mode |
    \endtable

    Sub-dictionary \c bond (parallel bond, Potyondy & Cundall 2004,
    doi:10.1016/j.ijrmms.2004.09.011; paper Eq 6-9):
    \verbatim
    bond
    {
        modulus             10e9;   // Eb [Pa]: kn_b = Eb/(2 R~)
        stiffnessRatio      2.5;    // kn_b/ks_b [-]
        radiusMultiplier    1;      // lambda [-]
        tensileStrength     20e6;   // sigma_c mean [Pa]
        tensileStrengthStd  0;      // [Pa]
        cohesion            20e6;   // c mean [Pa]
        cohesionStd         0;      // [Pa]
        frictionAngle       0;      // phi [deg]: tau_c = c + sigma tan(phi)
        gapTolerance        0;      // bond pairs with gap <= this [m]
        strengthDistribution normal; // normal | weibull (same mean, std)
        momentFactor        1;      // beta: sigma = -Fn/A + beta|Ms|Rb/I
        strengthGroups      1;      // size classes of the group reduction
        groupReduction      0;      // group g: strengths x (1 - r g/(N-1))
    }
    \endverbatim

    \table
        Property           | Description                 | Required | Default
        modulus            | Eb [Pa], > 0                | yes |
        stiffnessRatio     | kn_b/ks_b [-], > 0          | yes |
        radiusMultiplier   | lambda [-], > 0             | no  | 1
        tensileStrength    | sigma_c mean [Pa], > 0      | yes |
        tensileStrengthStd | sigma_c std [Pa], >= 0      | no  | 0
        cohesion           | c mean [Pa], > 0            | yes |
        cohesionStd        | c std [Pa], >= 0            | no  | 0
        frictionAngle      | phi [deg], in [0, 90)       | no  | 0
        gapTolerance       | bonding gap [m], >= 0       | no  | 0
        strengthDistribution | normal or weibull         | no  | normal
        momentFactor       | beta [-], in [0, 1]         | no  | 1
        strengthGroups     | N [-], integer >= 1         | no  | 1
        groupReduction     | r [-], in [0, 1)            | no  | 0
    \endtable
    (doc/models/bondStrength.md)

    Sub-dictionary \c integration (leapfrog, local non-viscous damping):
    \table
        Property     | Description                        | Required | Default
        damping      | alpha [-], in [0, 1)               | no | 0.7
        safety       | fraction of critical dt, in (0, 1] | no | 0.8
        timeStep     | fixed dt [s]; 0: automatic, >= 0   | no | 0
        skin         | Verlet skin [m]; 0: libdem default, >= 0 | no | 0
        gravity      | body acceleration [m/s^2]          | no | (0 0 0)
        sortInterval | re-sort every n rebuilds, >= 0     | no | 20
    \endtable

    Sub-dictionary \c sample (dem::packBox, radius expansion):
    \verbatim
    sample
    {
        min             (0 0 0);        // box corner [m]
        max             (0.02 0.02 0.02); // opposite corner [m]
        nParticles      0;              // 0: fill the box to the porosity
        rMin            0.5e-3;         // [m]
        rMax            1.0e-3;         // [m]
        porosity        0.4;            // target [-]
        density         2600;           // particle density [kg/m^3]
        packingModulus  1e8;            // contact modulus while packing [Pa]
        relaxSteps      400;            // steps per growth stage
    }
    \endverbatim

    \table
        Property       | Description                     | Required | Default
        min            | box corner [m]                  | yes |
        max            | opposite corner [m], > min      | unless nParticles |
        nParticles     | particle count; 0: from porosity, >= 0 | no | 0
        rMin           | smallest radius [m], > 0        | yes |
        rMax           | largest radius [m], >= rMin     | yes |
        porosity       | target porosity [-], in (0, 1)  | no  | 0.4
        density        | particle density [kg/m^3], > 0  | yes |
        packingModulus | packing contact modulus [Pa], > 0 | no | 1e8
        relaxSteps     | relaxation steps per stage, > 0 | no  | 400
    \endtable

    A wall dictionary (see demStages):
    \table
        Property     | Description                        | Required | Default
        motion       | fixed, velocity or servo           | yes |
        velocity     | wall velocity [m/s]                | velocity mode |
        targetStress | compressive stress wanted [Pa], >= 0 | servo mode |
        gain         | G [m/(s Pa)]; <= 0: automatic      | no | 0
        maxSpeed     | cap on the servo speed [m/s], > 0  | no | 1
        friction     | particle-wall coefficient [-], >= 0 | no | unchanged
    \endtable

SourceFiles
    demDictionaryReaders.C

\*---------------------------------------------------------------------------*/

#ifndef bpmDemDictionaryReaders_H
#define bpmDemDictionaryReaders_H

#include "bpmFoamCompat.H"
#include "dictionary.H"

#include "dem/procedures/Packing.hpp"
#include "dem/Parameters.hpp"
#include "dem/Wall.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- Per-particle stiffnesses of the series contact mode (paper Eq 4, 5)
struct particleStiffnessParameters
{
    //- Normal stiffness kn [N/m]; 0 when unused
    scalar normal = 0;

    //- Shear stiffness ks [N/m]; 0 when unused
    scalar shear = 0;
};


// * * * * * * * * * * * * * * * Enumerations  * * * * * * * * * * * * * * * //

//- Names of dem::ContactParameters::Stiffness: modulus, series
extern const bpmCompat::enumNames<dem::ContactParameters::Stiffness>
    contactStiffnessNames;

//- Names of dem::BondParameters::Distribution: normal, weibull
extern const bpmCompat::enumNames<dem::BondParameters::Distribution>
    bondStrengthDistributionNames;

//- Names of dem::BondParameters::Model: parallel, flatJoint
extern const bpmCompat::enumNames<dem::BondParameters::Model>
    bondModelNames;

//- Names of dem::Wall::Motion: fixed, velocity, servo
extern const bpmCompat::enumNames<dem::Wall::Motion> wallMotionNames;


// * * * * * * * * * * * * * * * * Readers * * * * * * * * * * * * * * * * * //

//- Linear contact model from the \c contact dictionary
dem::ContactParameters readContactParameters(const dictionary& dict);

//- Per-particle stiffnesses (series mode) from the \c contact dictionary;
//  zeros in modulus mode
particleStiffnessParameters readParticleStiffness(const dictionary& dict);

//- Bond parameters from the \c bond dictionary: model parallel (the
//  default) or flatJoint, the latter with its \c flatJoint sub-dictionary
//  (radialElements, angularElements; gappedFraction, installationGap,
//  residualFriction optional, 0 by default). Flat-joint entries with
//  model parallel are an error.
dem::BondParameters readBondParameters(const dictionary& dict);

//- Integration parameters from the \c integration dictionary
//  (every entry optional)
dem::IntegrationParameters readIntegrationParameters(const dictionary& dict);

//- Box packing parameters from the \c sample dictionary
dem::PackingParameters readPackingParameters
(
    const dictionary& dict,
    const label seed
);

//- Apply a wall dictionary to a wall: motion and its settings; entries
//  not given keep the wall's current values
void readWall(const dictionary& dict, dem::Wall& wall);


// * * * * * * * * * * * * * * Checked look-ups  * * * * * * * * * * * * * * //

//- The largest magnitude of any checked entry (1e20): above it a product
//  of two parameters may overflow (a modulus of 1e300 Pa stopped the DEM
//  with a floating-point exception), and no rock-mechanics quantity in SI
//  units comes near it (moduli ~1e11 Pa, lengths ~1e-3 m)
constexpr scalar maxMagnitude = 1e20;

//- expected + " and |value| <= 1e20"
string boundedExpectation(const char* expected);

//- A mandatory scalar that must satisfy valid(value) and |value| <=
//  maxMagnitude; FatalIOError with the file, keyword and expected range
//  otherwise
template<class Predicate>
scalar getChecked
(
    const dictionary& dict,
    const word& keyword,
    const Predicate& valid,
    const char* expected
);

//- As getChecked, with a default when the keyword is absent
template<class Predicate>
scalar getCheckedOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const Predicate& valid,
    const char* expected
);

//- Stop with FatalIOError: the entry keyword = value is not what was
//  expected
void invalidEntry
(
    const dictionary& dict,
    const word& keyword,
    const scalar value,
    const string& expected
);

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "demDictionaryReadersTemplates.H"

#endif

// ************************************************************************* //
