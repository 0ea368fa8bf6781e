/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Class
    Foam::bpm::particleCellWeights

Description
    For each coupled particle, the cells its volume went to and the share
    of each (compressed rows: particle i owns the entries start[i] to
    start[i+1]-1). The void-fraction model fills it; bpm::momentumExchange
    spreads each particle's drag coefficient and fluid force over the same
    cells with the same shares, so the fluid's source is the particles'
    force cell by cell as well as in total.

    The shares of a particle that gets a fluid force (centre in the mesh)
    sum to 1; a particle centred outside the mesh has no entries.

\*---------------------------------------------------------------------------*/

#ifndef bpmParticleCellWeights_H
#define bpmParticleCellWeights_H

#include "DynamicList.H"
#include "labelList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

/*---------------------------------------------------------------------------*\
                     Class particleCellWeights Declaration
\*---------------------------------------------------------------------------*/

class particleCellWeights
{
    // Private Data

        //- Row starts, one more than particles
        DynamicList<label> start_;

        DynamicList<label> cell_;

        DynamicList<scalar> weight_;


public:

    // Constructors

        particleCellWeights()
        :
            start_(1, 0)
        {}


    // Member Functions

        //- Forget every row
        void clear()
        {
            start_.clear();
            start_.append(0);
            cell_.clear();
            weight_.clear();
        }

        //- Add an entry to the row being built
        void append(const label celli, const scalar w)
        {
            cell_.append(celli);
            weight_.append(w);
        }

        //- Close the row of the next particle
        void endParticle()
        {
            start_.append(cell_.size());
        }

        //- Particles with a row
        label size() const { return start_.size() - 1; }

        label begin(const label i) const { return start_[i]; }
        label end(const label i) const { return start_[i + 1]; }
        label cell(const label k) const { return cell_[k]; }
        scalar weight(const label k) const { return weight_[k]; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
