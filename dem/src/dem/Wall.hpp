// Wall: an infinite rigid plane with the linear contact model (SPEC 2,
// Boundaries). Fixed, moved at a set velocity (loading platens), or
// servo-controlled to a normal stress.
//
// Servo law (PFC's): the wall moves along its normal with
//   u = G (sigma_target - sigma_measured),   |u| <= maxSpeed
// towards the sample when under-loaded. G [m/(s Pa)] is given, or with
// gain <= 0 chosen each step as G = 0.5 A/(k_wall dt) from the current wall
// contact stiffness k_wall, which is stable for any stiffness.
#pragma once

#include "dem/Vec3.hpp"

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace dem
{

struct Wall
{
    enum class Motion { fixed, velocity, servo };

    Vec3 point{0, 0, 0};        //!< a point on the plane [m]
    Vec3 normal{0, 0, 1};       //!< unit normal pointing into the sample
    Motion motion = Motion::fixed;
    Vec3 velocity{0, 0, 0};     //!< set velocity (velocity mode) [m/s]

    double friction = 0.0;      //!< particle-wall Coulomb friction [-]

    // Servo control
    double targetStress = 0.0;  //!< compressive normal stress wanted [Pa]
    double gain = 0.0;          //!< G [m/(s Pa)]; <= 0: automatic
    double maxSpeed = 1.0;      //!< cap on |u| [m/s]
    double area = 1.0;          //!< loaded area [m^2] (see spanWalls)

    //- With all four set, the area is the product of the distances between
    //  walls spanA[0], spanA[1] and between spanB[0], spanB[1] (a box whose
    //  lateral walls move); -1: use `area` as given.
    int spanA[2] = {-1, -1};
    int spanB[2] = {-1, -1};

    // Results of the last force evaluation
    Vec3 force{0, 0, 0};        //!< total force of the particles on the wall [N]
    double normalForce = 0.0;   //!< compressive normal force [N]
    double stiffness = 0.0;     //!< sum of contact kn [N/m]
    double stress = 0.0;        //!< normalForce/area [Pa]
};

//- The six walls of a box sample, in the order dem::addPacking adds them
//  (the first six walls of a generated sample): wall k's normal is along
//  axis k/2, into the sample, from the lower side for even k
enum class BoxWall : int { xMin = 0, xMax, yMin, yMax, zMin, zMax };

constexpr int nBoxWalls = 6;

//- Index of a box wall in World::walls() (the box's own walls first)
constexpr std::size_t wallIndex(BoxWall w) { return std::size_t(w); }

//- The lower (upper) box wall across axis 0, 1, 2
constexpr BoxWall lowerWall(int axis) { return BoxWall(2*axis); }
constexpr BoxWall upperWall(int axis) { return BoxWall(2*axis + 1); }

inline const char* boxWallName(BoxWall w)
{
    static const char* const names[nBoxWalls] =
    {
        "xMin", "xMax", "yMin", "yMax", "zMin", "zMax"
    };
    return names[int(w)];
}

//- The inward unit normal of a box wall
inline Vec3 boxWallNormal(BoxWall w)
{
    Vec3 n{0, 0, 0};
    const double s = int(w) % 2 == 0 ? 1.0 : -1.0;
    switch (int(w)/2)
    {
        case 0: n.x = s; break;
        case 1: n.y = s; break;
        default: n.z = s; break;
    }
    return n;
}

//- The box [lo, hi] that the first six walls bound (the points of xMin,
//  yMin, zMin and of xMax, yMax, zMax); throws with fewer than six walls
inline void boxWallBounds(const std::vector<Wall>& walls, Vec3& lo, Vec3& hi)
{
    if (walls.size() < std::size_t(nBoxWalls))
    {
        throw std::invalid_argument("dem: fewer than six walls, no box");
    }
    const auto point = [&](BoxWall w) { return walls[wallIndex(w)].point; };
    lo = Vec3{point(BoxWall::xMin).x, point(BoxWall::yMin).y, point(BoxWall::zMin).z};
    hi = Vec3{point(BoxWall::xMax).x, point(BoxWall::yMax).y, point(BoxWall::zMax).z};
}

//- A symmetry plane: particles that touch it keep zero velocity along its
//  normal and zero spin about in-plane axes (mirror symmetry of a particle
//  centred on the plane).
struct SymmetryPlane
{
    Vec3 point{0, 0, 0};
    Vec3 normal{1, 0, 0};
};

} // namespace dem
