/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::boreholeTraction

Description
    The pressure of the fluid in a borehole (a mesh patch, a cylinder) as a
    traction on the bore wall's particles (doc/models/boreholeTraction.md).

    Without it, the cells next to the patch resolve the jump from the bore's
    pressure p_b to the rock's pore pressure by one gradient over a cell,
    and the pressure-gradient force and the Darcy drag load the particles
    by where their centres lie in that cell, not by the wall they present.
    A bore-wall cell is thinner than its particles, so the load falls on
    the particles whose centres happen to be in it, exposed or not, and
    pulls the wall's layers apart. With it:
      - the forces take the gradient of the load pressure pLoad: p with
        the patch's value replaced by its cells' (the pore pressure beyond
        the wall only);
      - each particle that the bore's fluid reaches, seen from the axis,
        gets (p_b - p_c) A_i, with p_b the patch's mean pressure, p_c the
        pressure of the cell holding its centre and A_i its exposed area
        vector (boreExposure.hpp: rays from the axis, raysPerDiameter per
        smallest particle diameter within three largest diameters of the
        wall).
    The limits hold: an impermeable wall (p_c = 0) takes p_b on its exposed
    surface, as in Kirsch's problem and Eq 13; a wall whose pores are at
    p_b takes no traction and the rock the gradient. The axis, centre,
    radius and axial range are fitted to the patch's faces once (normals;
    a circle through the face centres). A particle whose centre is inside
    the bore (loose in it) stops no ray.

Usage
    constant/couplingProperties:
    \verbatim
    boreholeTraction
    {
        patch           borehole;
        raysPerDiameter 16;
    }
    \endverbatim

    \table
        Property        | Description                     | Required | Default
        patch           | the borehole patch (a cylinder) | yes      |
        raysPerDiameter | rays per smallest diameter near the wall | no | 16
    \endtable

SourceFiles
    boreholeTraction.C

\*---------------------------------------------------------------------------*/

#ifndef bpmBoreholeTraction_H
#define bpmBoreholeTraction_H

#include "fvMesh.H"
#include "volFields.H"
#include "autoPtr.H"

#include "couplingParticles.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                       Class boreholeTraction Declaration
\*---------------------------------------------------------------------------*/

class boreholeTraction
{
    // Private Data

        const fvMesh& mesh_;

        //- The borehole patch's index
        label patchi_;

        //- Rays per smallest particle diameter near the wall
        scalar raysPerDiameter_;

        //- The bore's axis (unit), a point on it, two unit vectors
        //  normal to it (e2 = axis x e1), fitted to the patch
        vector axis_;
        point origin_;
        vector e1_;
        vector e2_;

        //- The patch's axial range from origin_ [m]
        scalar sMin_;
        scalar sMax_;

        //- The bore's radius, fitted to the patch's face centres [m]
        scalar boreRadius_;

        //- The load pressure (registered as <p>Load, not written)
        autoPtr<volScalarField> pLoad_;


    // Private Member Functions

        //- Fit the axis, centre, radius and axial range to the patch
        void fitBore(const dictionary& dict);


public:

    // Constructors

        //- From the boreholeTraction sub-dictionary
        boreholeTraction(const dictionary& dict, const fvMesh& mesh);

        //- No copy construct
        boreholeTraction(const boreholeTraction&) = delete;


    // Selectors

        //- couplingDict's boreholeTraction, or null when it has none
        static autoPtr<boreholeTraction> New
        (
            const dictionary& couplingDict,
            const fvMesh& mesh
        );


    // Member Functions

        //- The rock's pore pressure (updated now), whose gradient the
        //  forces take: p, except in the bore's cells (open cells, pumping
        //  > 1/2 or no permeability model, within a largest diameter of
        //  the wall, reached from the patch through such cells of this
        //  process's mesh), which take
        //  the pore pressure of the rock beside them, and on the patch,
        //  which takes its cells'
        const volScalarField& loadPressure
        (
            const volScalarField& p,
            const volScalarField* pumping,
            const couplingParticles& particles
        );

        //- Add (p_b - p_c) A_i to each particle the bore's fluid reaches
        //  (those inside this process's mesh)
        void addForce
        (
            const couplingParticles& particles,
            const volScalarField& p,
            vectorField& force
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
