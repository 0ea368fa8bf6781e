/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm

Description
    Readers for the genesis entries of the \c sample sub-dictionary of
    constant/demProperties (dem::InstallParameters, dem::FloaterParameters,
    dem::BoreholeParameters; dem/src/dem/procedures/Genesis.hpp). The packing entries
    of the same dictionary are read by bpm::readPackingParameters. Every
    value is checked; an impossible one stops with FatalIOError naming the
    file, the keyword and what was expected, before anything is computed.

Usage
    In the \c sample sub-dictionary, all optional:
    \verbatim
    sample
    {
        // ... min, max, rMin, rMax, porosity, density (packing) ...

        installStress    1e5;   // servo all six walls to it, unbonded [Pa]
        installFriction  0;     // particle friction while installing [-]
        installModulus   0;     // contact modulus while installing [Pa];
                                //   0: the contact modulus
        installStiffnessRatio 0; // kn/ks while installing; 0: the contact's
        installTolerance 0.01;  // relative wall-stress error to stop at [-]
        installForceRatio 0.05; // unbalanced/contact force to stop at [-]
        installMaxSpeed  0.5;   // servo speed cap [m/s]
        installMaxSteps  50000; // give up (and warn) after these

        floaters                // floating-particle elimination
        {
            minContacts 3;      // floater: fewer contacts (walls count); 0: off
            growthStep  0.05;   // largest growth per round [-]
            maxGrowth   0.5;    // cap on the relative radius growth [-]
            maxRounds   10;
        }

        borehole                // through the box along one axis
        {
            axis        z;              // x | y | z
            centre      (0.01 0.01);    // the other two coordinates [m]
            radius      2e-3;           // [m]

            refinement          // optional: finer particles about the bore
            {
                width   3e-3;   // the zone: within width of the wall [m]
                factor  0.5;    // radii factor rMin .. factor rMax there
            }
        }
    }
    \endverbatim

    \table
        Property          | Description                    | Required | Default
        installStress     | isotropic stress [Pa], >= 0; 0: walls fixed | no | 0
        installFriction   | friction while installing [-], >= 0 | no | 0
        installModulus    | Ec while installing [Pa], >= 0; 0: contact/modulus | no | 0
        installStiffnessRatio | kn/ks while installing, >= 0; 0: contact/stiffnessRatio | no | 0
        installTolerance  | wall-stress tolerance [-], in (0, 1) | no | 0.01
        installForceRatio | unbalanced/contact force [-], > 0  | no | 0.05
        installMaxSpeed   | servo speed cap [m/s], > 0         | no | 0.5
        installMaxSteps   | step limit of each installation, > 0 | no | 50000
        floaters/minContacts | floater threshold, >= 0; 0: off | no | 3
        floaters/growthStep | growth per round, of r_packed, > 0 | no | 0.05
        floaters/maxGrowth | largest r/r_packed - 1 [-], >= 0   | no | 0.5
        floaters/maxRounds | grow-relax-install rounds, >= 0   | no | 10
        borehole/axis     | x, y or z                          | with borehole |
        borehole/centre   | (a b), the other coordinates [m] | with borehole |
        borehole/radius   | [m], > 0, hole inside the box      | with borehole |
        borehole/refinement/width | zone about the wall [m], > 0 | with refinement |
        borehole/refinement/factor | radius scale in the zone, (0, 1] | with refinement |
    \endtable

    With a refinement, a particle whose centre is drawn within radius + width
    of the axis gets its radius from [factor rMin, factor rMax]: the bore's
    wall is resolved by 1/factor times more particles across, the far field
    keeps the coarse ones. The micro-parameters are the same in both zones
    (the parallel bond's are scale-free: stiffness from a modulus, strength
    a stress). The DEM step follows the smallest particles unless the run
    sets a timeStep with densityScaling.

    The centre gives the two coordinates normal to the axis in x-y-z order:
    (y z) for an x axis, (x z) for y, (x y) for z. The hole must lie
    strictly inside the box's cross-section (centre -+ radius within min
    and max in both coordinates), and needs 'max'.

SourceFiles
    genesisDictionaryReaders.C

\*---------------------------------------------------------------------------*/

#ifndef bpmGenesisDictionaryReaders_H
#define bpmGenesisDictionaryReaders_H

#include "bpmFoamCompat.H"
#include "dictionary.H"

#include "demProperties.H"

#include "dem/procedures/Genesis.hpp"
#include "dem/procedures/Packing.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- Names of dem::Axis: x, y, z
extern const bpmCompat::enumNames<dem::Axis> axisNames;

//- Installation (stress, friction, stopping rule) from the sample dictionary
dem::InstallParameters readInstallParameters(const dictionary& sampleDict);

//- Floating-particle elimination from sample/floaters (optional)
dem::FloaterParameters readFloaterParameters(const dictionary& sampleDict);

//- The borehole from sample/borehole (optional; disabled when absent),
//  checked against the packing's box
dem::BoreholeParameters readBoreholeParameters
(
    const dictionary& sampleDict,
    const dem::PackingParameters& packing
);

//- Everything dem::generateSample needs, from a case's demProperties (the
//  sample, contact, bond and integration entries): what bpmGenerateSample
//  generates and bpmCalibrate regenerates at each iteration
dem::GenesisParameters readGenesisParameters(const demProperties& props);

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
