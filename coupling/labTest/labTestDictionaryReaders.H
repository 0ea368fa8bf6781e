/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm

Description
    Readers for constant/labTestProperties of bpmLabTest: the test's
    coefficients, the \c <test>Coeffs sub-dictionary, into
    dem::LabTestParameters (dem/src/dem/procedures/LabTest.hpp). Every value is
    checked; an impossible one stops with FatalIOError naming the file, the
    keyword and what was expected, before the sample is loaded.

Usage
    Every entry is optional:
    \verbatim
    uniaxialCompressionCoeffs       // or directTensionCoeffs, brazilianCoeffs
    {
        strainRate      0.5;        // platen closing speed / L0 [1/s]
        maxStrain       0.02;       // stop at this axial strain [-]
        stopFraction    0.7;        // stop below this fraction of the peak
        recordStrain    2e-5;       // a curve row every this strain [-]
        fitLow          0.1;        // E and nu from the pre-peak rows with
        fitHigh         0.5;        // stress in [fitLow, fitHigh] x peak
        platenFriction  0;          // default 0; 0.5 for brazilian
        relaxForceRatio 1e-3;       // release: unbalanced/contact force
        relaxMaxSteps   50000;
        damping         0.7;        // default: the sample's
        densityScaling  no;         // default: the sample's
        gripDepth       0;          // directTension [m]; 0: 2 rMax
        discDiameter    0;          // brazilian D [m]; 0: min(Lx, Lz)
        discThickness   0;          // brazilian t [m]; 0: min(Ly, D/2)
    }
    \endverbatim

    \table
        Property        | Description                     | Required | Default
        strainRate      | [1/s], > 0                      | no | 0.5
        maxStrain       | [-], in (0, 1)                  | no | 0.02
        stopFraction    | [-], in (0, 1)                  | no | 0.7
        recordStrain    | [-], in (0, maxStrain)          | no | 2e-5
        fitLow          | [-], in [0, fitHigh)            | no | 0.1
        fitHigh         | [-], in (fitLow, 1]             | no | 0.5
        platenFriction  | [-], >= 0; Brazilian default 0.5 | no | 0
        relaxForceRatio | [-], > 0                        | no | 1e-3
        relaxMinSteps   | >= 0                            | no | 200
        relaxMaxSteps   | >= relaxMinSteps                | no | 50000
        damping         | local damping [-], in [0, 1)    | no | the sample's
        densityScaling  | yes/no                          | no | the sample's
        progressFraction| log line per this x maxStrain | no | 0.1
        gripDepth       | [m], >= 0; 0: 2 rMax            | no | 0
        discDiameter    | [m], <= min(Lx, Lz); 0: that    | no | 0
        discThickness   | [m], <= Ly; 0: min(Ly, D/2)     | no | 0
    \endtable

SourceFiles
    labTestDictionaryReaders.C

\*---------------------------------------------------------------------------*/

#ifndef bpmLabTestDictionaryReaders_H
#define bpmLabTestDictionaryReaders_H

#include "bpmFoamCompat.H"
#include "dictionary.H"

#include "dem/procedures/LabTest.hpp"
#include "dem/World.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- Names of dem::LabTestType: uniaxialCompression, directTension, brazilian
extern const bpmCompat::enumNames<dem::LabTestType> labTestTypeNames;

//- A yes/no (on/off, true/false) entry with a default; FatalIOError
//  naming the file and the keyword for anything else
bool getSwitchOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const bool deflt
);

//- The coefficients of a test from its \c <test>Coeffs dictionary
dem::LabTestParameters readLabTestParameters(const dictionary& coeffs);

//- The checks that need the sample: the Brazilian disc fits the sample's
//  box, the direct-tension grips leave a free length; FatalIOError naming
//  the keyword otherwise
void checkLabTestGeometry
(
    const dictionary& coeffs,
    const dem::LabTestType test,
    const dem::LabTestParameters& params,
    const dem::World& sample
);

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
