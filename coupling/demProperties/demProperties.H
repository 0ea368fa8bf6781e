/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::demProperties

Description
    The DEM's input, constant/demProperties, read once at construction into
    libdem's plain structs: dem::ContactParameters, dem::BondParameters,
    dem::IntegrationParameters, dem::PackingParameters (the sample box) and
    the loading programme of the walls (bpm::demStages). Every value is
    checked (bpm::readContactParameters etc.); a bad entry stops with
    OpenFOAM's FatalIOError naming the file, the keyword and what was
    expected, before anything is computed or written.

Usage
    constant/demProperties:
    \verbatim
    seed            1;      // packing and bond-strength RNG

    sample      { min (0 0 0); max (0.02 0.02 0.02); rMin 0.5e-3;
                  rMax 1e-3; porosity 0.4; density 2600; }
    contact     { modulus 1e9; stiffnessRatio 2.5; friction 0.5; }
    bond        { modulus 1e9; stiffnessRatio 2.5; tensileStrength 5e6;
                  cohesion 5e6; }
    integration { damping 0.7; }

    walls       { ".*" { motion fixed; } }
    stages      { ... }     // see demStages
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        seed        | random seed, >= 0                    | no  | 1
        sample      | the box packing (readPackingParameters) | yes |
        contact     | linear contact (readContactParameters) | yes |
        bond        | parallel bond or flat joint (readBondParameters) | yes |
        integration | time integration                     | no  | defaults
        bondAtStart | bond the packed sample at t = 0      | no  | yes
        walls       | wall settings from the start         | no  | fixed
        stages      | loading stages (demStages)          | no  | none
    \endtable

SourceFiles
    demProperties.C

\*---------------------------------------------------------------------------*/

#ifndef bpmDemProperties_H
#define bpmDemProperties_H

#include "IOdictionary.H"
#include "Time.H"

#include "demDictionaryReaders.H"
#include "demStages.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                        Class demProperties Declaration
\*---------------------------------------------------------------------------*/

class demProperties
:
    public IOdictionary
{
    // Private Data

        //- Seed of the packing and of the bond-strength draws
        label seed_;

        //- Linear contact model
        dem::ContactParameters contact_;

        //- Per-particle stiffnesses (series contact mode)
        particleStiffnessParameters particleStiffness_;

        //- Particle-wall friction of the box walls [-]
        scalar wallFriction_;

        //- Parallel bond
        dem::BondParameters bond_;

        //- Time integration
        dem::IntegrationParameters integration_;

        //- The sample box
        dem::PackingParameters packing_;

        //- Loading programme of the walls
        demStages stages_;


public:

    //- Runtime type information
    TypeName("demProperties");


    // Constructors

        //- Read constant/demProperties of the case
        explicit demProperties(const Time& runTime);

        //- No copy construct
        demProperties(const demProperties&) = delete;

        //- No copy assignment
        void operator=(const demProperties&) = delete;


    //- Destructor
    virtual ~demProperties() = default;


    // Member Functions

        //- Random seed
        label seed() const
        {
            return seed_;
        }

        //- Linear contact model
        const dem::ContactParameters& contact() const
        {
            return contact_;
        }

        //- Per-particle stiffnesses (series mode; zeros otherwise)
        const particleStiffnessParameters& particleStiffness() const
        {
            return particleStiffness_;
        }

        //- Particle-wall friction of the box walls [-]
        scalar wallFriction() const
        {
            return wallFriction_;
        }

        //- Parallel bond
        const dem::BondParameters& bond() const
        {
            return bond_;
        }

        //- Time integration
        const dem::IntegrationParameters& integration() const
        {
            return integration_;
        }

        //- The sample box packing
        const dem::PackingParameters& packing() const
        {
            return packing_;
        }

        //- Loading programme of the walls
        demStages& stages()
        {
            return stages_;
        }

        //- Loading programme of the walls
        const demStages& stages() const
        {
            return stages_;
        }

        //- Print a summary of the parameters
        void report(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
