/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::calibrationProperties

Description
    constant/calibrationProperties of bpmCalibrate: the target
    macro-properties with their tolerances, the test that gives the tensile
    strength, the start values of the micro-parameters, the ratio knob, the
    iteration limit and the lab tests' coefficients. Every value is checked
    when read; a missing keyword, a negative target or tolerance, an unknown
    test or knob stops with FatalIOError naming the file and the keyword.

Usage
    \verbatim
    tensileTest     directTension;      // | brazilian: which test gives T
    strengthTarget  UCS;                // | tensileStrength: the strength
                                        // matched if UCS/T cannot be
    maxIterations   10;
    ratioKnob       cohesionRatio;      // moves UCS/T: tau_c/sigma_c

    targets                             // the paper's Table 1
    {
        youngModulus    { value 25e9;   tolerance 0.05; }  // relative
        poissonRatio    { value 0.27;   tolerance 0.03; }  // absolute
        UCS             { value 70e6;   tolerance 0.05; }  // relative
        tensileStrength { value 3.2e6;  tolerance 0.10; }  // relative
        density         { value 2600;   tolerance 0.01; }  // bulk, relative
    }

    start                               // optional: demProperties' values
    {
        contactModulus  30e9;           // Ec [Pa]
        bondModulus     30e9;           // Eb [Pa]
        stiffnessRatio  2.5;            // contact kn/ks [-]
        tensileStrength 30e6;           // mean sigma_c [Pa]
        ratio           1;              // start value of the ratio knob
        density         4300;           // particle density [kg/m3]
    }

    ratioMin 0.25;  ratioMax 8;         // bounds of the ratio knob
    stiffnessRatioMin 1; stiffnessRatioMax 10;

    uniaxialCompressionCoeffs { strainRate 2; }   // as labTestProperties
    directTensionCoeffs       { strainRate 2; }

    microcracks                         // optional: calibrate the sample
    {                                   // with these natural microcracks
        targetFraction  0.1;            // bpmMicrocracks' entries
        aMax            2e-3;           // (microcrackProperties)
        aspect          0.2;
        clustering      0.98;
        clusterSpread   1.5e-3;
        seed            5;
        nMax            3;              // DUI levels of the report
    }
    \endverbatim

    \table
        Property          | Description                         | Required | Default
        targets/youngModulus, poissonRatio, UCS, tensileStrength | value > 0, tolerance > 0 | yes |
        targets/density   | bulk density rho_p (1 - n) [kg/m3] | no | not calibrated
        tensileTest       | directTension or brazilian          | no | directTension
        strengthTarget    | UCS or tensileStrength: which strength the strengths' scale follows (both when the ratio is reached) | no | UCS
        maxIterations     | >= 1                                | no | 10
        ratioKnob         | cohesionRatio (c/sigma_c = tau_c/sigma_c at phi 0), momentFactor (beta), strengthCoV (std/mean of the strengths), or none | no | cohesionRatio
        start entries     | > 0                                 | no | demProperties
        ratioMin, ratioMax | 0 < min < max                      | no | knob's: 0.1-10, 0.01-1, 0.02-1
        stiffnessRatioMin, stiffnessRatioMax | 0 < min < max    | no | 1, 10
        <test>Coeffs      | bpmLabTest's coefficients           | no | bpmLabTest's
        microcracks       | bpmMicrocracks' entries, placed in every iteration's sample | no | none
    \endtable

    With \c microcracks every iteration's sample gets them after genesis
    (dem::placeMicrocracks, as bpmMicrocracks does to constant/sample.h5),
    before its lab tests: the micro-parameters are calibrated for the
    microcracked rock, as the paper adjusts its 12 samples "to eliminate
    this impact". A case that includes calibratedProperties and runs
    bpmGenerateSample, bpmMicrocracks with the same entries and bpmLabTest
    reproduces the last iteration.

SourceFiles
    calibrationProperties.C

\*---------------------------------------------------------------------------*/

#ifndef bpmCalibrationProperties_H
#define bpmCalibrationProperties_H

#include "IOdictionary.H"
#include "bpmFoamCompat.H"
#include "microcrackDictionaryReaders.H"

#include "dem/procedures/LabTest.hpp"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- The ratio knobs that move UCS/T
enum class ratioKnob
{
    none,           //!< UCS/T not calibrated (T reported only)
    cohesionRatio,  //!< c = q sigma_c (tau_c/sigma_c at frictionAngle 0)
    momentFactor,   //!< bond/momentFactor beta = q (PFC's pb_mcf)
    strengthCoV     //!< std/mean of sigma_c and of c = q
};

extern const bpmCompat::enumNames<ratioKnob> ratioKnobNames;

//- A target: value and tolerance (relative, nu: absolute)
struct calibrationTarget
{
    scalar value = 0;
    scalar tolerance = 0;
    bool active = false;
};


class calibrationProperties
:
    public IOdictionary
{
public:

    // Public Data

        calibrationTarget youngModulus;
        calibrationTarget poissonRatio;
        calibrationTarget UCS;
        calibrationTarget tensileStrength;
        calibrationTarget density;

        dem::LabTestType tensileTest = dem::LabTestType::directTension;

        //- The strengths' scale follows T (strengthTarget tensileStrength)
        //  instead of UCS
        bool strengthFromT = false;
        label maxIterations = 10;
        ratioKnob knob = ratioKnob::cohesionRatio;

        scalar ratioMin = 0.1;
        scalar ratioMax = 10;

        //- d ln(UCS/T)/d ln q and d ln(UCS/s)/d ln q: defaults and bounds of
        //  the secants, signed by how the knob moves UCS/T and UCS
        scalar bDefault = 0.3, bMin = 0.02, bMax = 3;
        scalar dDefault = 0.3, dMin = -0.5, dMax = 1;
        scalar stiffnessRatioMin = 1;
        scalar stiffnessRatioMax = 10;

        //- start/<keyword> if present (value > 0), else deflt
        scalar start(const word& keyword, const scalar deflt) const;

        //- The lab test coefficients (<test>Coeffs, bpmLabTest's readers)
        dem::LabTestParameters uniaxial;
        dem::LabTestParameters tension;

        //- The microcracks of every iteration's sample (if active)
        bool microcracksActive = false;
        microcrackSettings microcracks;


    // Constructors

        //- Read and check constant/calibrationProperties
        explicit calibrationProperties(const Time& runTime);

        calibrationProperties(const calibrationProperties&) = delete;
        void operator=(const calibrationProperties&) = delete;
};

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
