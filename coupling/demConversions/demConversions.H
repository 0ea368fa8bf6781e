/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Namespace
    Foam::bpm

Description
    Conversions between OpenFOAM's vector and libdem's dem::Vec3, and the
    names bpmFoam gives the six walls of a packed box.

\*---------------------------------------------------------------------------*/

#ifndef bpmDemConversions_H
#define bpmDemConversions_H

#include "vector.H"
#include "wordList.H"

#include "dem/Vec3.hpp"
#include "dem/Wall.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bpm
{

//- OpenFOAM vector -> libdem vector
inline dem::Vec3 toDem(const vector& v)
{
    return dem::Vec3{v.x(), v.y(), v.z()};
}

//- libdem vector -> OpenFOAM vector
inline vector toFoam(const dem::Vec3& v)
{
    return vector(v.x, v.y, v.z);
}

//- Names of the walls dem::addPacking creates, in its order
//  (x-, x+, y-, y+, z-, z+; normals point into the sample)
inline const wordList& boxWallNames()
{
    static const wordList names = []()
    {
        wordList n(dem::nBoxWalls);
        forAll(n, k)
        {
            n[k] = dem::boxWallName(dem::BoxWall(k));
        }
        return n;
    }();
    return names;
}

} // End namespace bpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
