// Dui: the distribution uniformity index of a point set (paper section 4,
// Eq 16-19; SPEC 4).
//
// The cube [x0, x0 + L)^3 is divided into 8^n sub-cubes of side L/2^n,
// n = 0..nMax. g(n) = number of sub-cubes holding at least one point,
// f(n) = g(n)/8^n, f0(n) = 8^-n (all points in one sub-cube), f1(n) = 1
// (every sub-cube occupied).
//
//   DUI = A(f, f0) / A(f1, f0),  A(a, b) = integral over n in [0, nMax] of
//   (a - b), by the trapezoidal rule on the integer points.
//
// All points in one finest cube give 0; every finest cube occupied gives 1.
//
// Cube membership is half-open, [lo, hi), along each axis, except that the
// cube's upper faces belong to the last sub-cube (a point exactly on
// x0 + L counts in the top layer). Points outside the closed cube are
// ignored and counted.
#pragma once

#include "dem/Vec3.hpp"

#include <cstddef>
#include <vector>

namespace dem
{
namespace analysis
{

struct DuiResult
{
    std::vector<double> f;         //!< f(n), n = 0..nMax
    std::vector<double> f0;        //!< 8^-n (planar: 4^-n)
    std::vector<std::size_t> g;    //!< occupied sub-cubes
    double dui = 0.0;
    std::size_t nPoints = 0;       //!< points used
    std::size_t nOutside = 0;      //!< points ignored
};

//- DUI of points in the cube with corner x0 and side L; nMax in [0, 20]
DuiResult distributionUniformityIndex
(
    const std::vector<Vec3>& points, const Vec3& x0, double L, int nMax = 6
);

//- The planar DUI, for slabs (the fracturing samples: a bore along z
//  through a few particle diameters of rock): the square of corner x0 and
//  side L in the plane normal to axis (0 x, 1 y, 2 z) divided into 4^n
//  sub-squares, i.e. columns through the sample along axis; f0(n) = 4^-n,
//  otherwise as above (the points' coordinate along axis is not looked
//  at). All points in one finest column give 0, every one occupied 1.
DuiResult planarUniformityIndex
(
    const std::vector<Vec3>& points, const Vec3& x0, double L, int axis = 2,
    int nMax = 6
);

//- The smallest cube (corner, side) holding all points (side: the largest
//  extent); for an empty set, side 0
void boundingCube(const std::vector<Vec3>& points, Vec3& x0, double& L);

//- Mirror a point set across planes (point, unit normal), one after the
//  other: k planes give 2^k copies (a quarter model's two symmetry planes
//  give the full sample)
std::vector<Vec3> mirrorPoints
(
    const std::vector<Vec3>& points,
    const std::vector<Vec3>& planePoints,
    const std::vector<Vec3>& planeNormals
);

} // namespace analysis
} // namespace dem
