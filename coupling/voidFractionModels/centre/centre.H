/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::voidFractionModels::centre

Description
    Void fraction of the paper's Eq 11: each particle's whole volume counts
    in the cell that holds its centre,

        n = 1 - (1/V_cell) sum_{i: centre in cell} pi/6 d_i^3

    Exactly conservative (sum over cells of (1 - n) V_cell is the volume of
    the particles whose centres are in the mesh) unless n is clipped at
    minVoidFraction, and noisy when a cell holds few particles: cells should
    be several particle diameters wide (SPEC 5).

    Reference: the paper, Eq 11; Itasca PFC3D's fluid-coupling scheme.

Usage
    \verbatim
    voidFractionModel   centre;
    centreCoeffs
    {
        minVoidFraction     0.05;
    }
    \endverbatim

    \table
        Property        | Description                      | Required | Default
        minVoidFraction | lower clip of n [-], in [0, 1)   | no       | 0.05
    \endtable

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef bpmVoidFractionModelsCentre_H
#define bpmVoidFractionModelsCentre_H

#include "voidFractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{
namespace voidFractionModels
{

/*---------------------------------------------------------------------------*\
                           Class centre Declaration
\*---------------------------------------------------------------------------*/

class centre
:
    public voidFractionModel
{
    // Private Data

        //- Lower clip of the void fraction [-]
        const scalar minVoidFraction_;


public:

    //- Runtime type information
    TypeName("centre");


    // Constructors

        centre(const dictionary& coeffs, const fvMesh& mesh);


    //- Destructor
    virtual ~centre() = default;


    // Member Functions

        virtual void setVoidFraction
        (
            const couplingParticles& particles,
            volScalarField& n
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace voidFractionModels
} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
