// rockPermeability (coupling/correlations): the formulas of the bondedRock
// permeability model, by hand and in their limits. Pure formulas.
#include "rockPermeability.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cfenv>
#include <cmath>

using namespace bpm::correlations;

TEST_CASE("rockPermeability: Darcy resistance and its inverse", "[unit][correlations]")
{
    // K = n^2 mu/k: n 0.4, mu 1e-3, k 1e-18 -> 1.6e14 (rounding only)
    CHECK(rockPermeability::resistance(0.4, 1e-3, 1e-18)
          == Approx(1.6e14).epsilon(1e-14));
}

TEST_CASE("rockPermeability: matrix interpolation", "[unit][correlations]")
{
    const double Krock = 1e15, Kpack = 1e5, fc = 0.5;
    // Intact, and down to f_c: the rock's
    CHECK(rockPermeability::matrixResistance(1.0, fc, Krock, Kpack) == Krock);
    CHECK(rockPermeability::matrixResistance(0.5, fc, Krock, Kpack) == Krock);
    // No bond left: the pack's
    CHECK(rockPermeability::matrixResistance(0.0, fc, Krock, Kpack) == Kpack);
    // Halfway below f_c: linear in K (a series average of k)
    CHECK(rockPermeability::matrixResistance(0.25, fc, Krock, Kpack)
          == Approx(Kpack + 0.5*(Krock - Kpack)).epsilon(1e-15));
    // f_c = 1: linear over the whole range
    CHECK(rockPermeability::matrixResistance(0.75, 1.0, Krock, Kpack)
          == Approx(Kpack + 0.75*(Krock - Kpack)).epsilon(1e-15));
}

TEST_CASE("rockPermeability: aperture opens and closes", "[unit][correlations]")
{
    const double R = 0.5e-3, wr = 1e-6;
    // Open: the surface separation plus w_r
    CHECK(rockPermeability::aperture(2*R + 20e-6, R, R, wr)
          == Approx(21e-6).epsilon(1e-9));
    // Touching, and pressed back (overlap): the residual aperture
    CHECK(rockPermeability::aperture(2*R, R, R, wr) == Approx(wr).epsilon(1e-12));
    CHECK(rockPermeability::aperture(2*R - 5e-6, R, R, wr) == wr);
    CHECK(rockPermeability::aperture(2*R - 5e-6, R, R, 0.0) == 0.0);
}

TEST_CASE("rockPermeability: a lattice plane's facets make the cubic law", "[unit][correlations]")
{
    // A simple-cubic lattice of spheres R cut by a plane through a cell of
    // width s across the plane and cross-section X: (X/(2R)^2) broken
    // bonds, each a = (2R)^2, sum a = X; with the cell volume X s the
    // permeability along the plane is sum a w^3/(12 X s) = w^3/(12 s),
    // the parallel-plate value. To rounding.
    const double R = 0.5e-3, w = 30e-6, s = 2e-3, X = 4e-6;
    const double a = rockPermeability::facetArea(R, R);
    CHECK(a == Approx(1e-6).epsilon(1e-14));
    const int nFacets = int(X/a + 0.5);
    double k = 0;
    for (int i = 0; i < nFacets; ++i)
    {
        k += rockPermeability::facetPermeability(a, w, X*s);
    }
    CHECK(k == Approx(w*w*w/(12*s)).epsilon(1e-12));
}

namespace
{
// Largest |sum_k value_k axis_k,i axis_k,j - t_ij| over the six entries
double rebuildError(const rockPermeability::SymmEigen& r, const double t[6])
{
    const int ij[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    double worst = 0;
    for (int m = 0; m < 6; ++m)
    {
        const int i = ij[m][0], j = ij[m][1];
        double rebuilt = 0;
        for (int k = 0; k < 3; ++k)
        {
            rebuilt += r.value[k]*r.axis[k][i]*r.axis[k][j];
        }
        worst = std::max(worst, std::abs(rebuilt - t[m]));
    }
    return worst;
}
}

TEST_CASE("rockPermeability: eigen-decomposition of a crack cell's k", "[unit][correlations]")
{
    // k = k_m I + w (I - e e): a crack of conductivity 1e-10 m^2 along a
    // plane of oblique normal e over a matrix of 1e-22 m^2. The across
    // eigenvalue (1e-22) is 1e-12 of the along ones: recovered to 1e-4 of
    // itself (the rotations keep each eigenvalue to ~1e-16 of the largest,
    // 1e-26 m^2), the axes orthonormal, the tensor rebuilt to 1e-13 of its
    // largest entry
    const double km = 1e-22, kf = 1e-10;
    const double e[3] = {0.48, 0.6, 0.64};   // unit: 0.2304 + 0.36 + 0.4096
    double t[6];
    const int ij[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (int m = 0; m < 6; ++m)
    {
        const int i = ij[m][0], j = ij[m][1];
        t[m] = (i == j ? km + kf : 0.0) - kf*e[i]*e[j];
    }
    const auto r = rockPermeability::symmEigen(t);
    int across = 0;
    for (int i = 1; i < 3; ++i)
    {
        if (r.value[i] < r.value[across]) across = i;
    }
    CHECK(r.value[across] == Approx(km).epsilon(1e-4));
    for (int i = 0; i < 3; ++i)
    {
        if (i != across) CHECK(r.value[i] == Approx(km + kf).epsilon(1e-14));
        for (int j = 0; j < 3; ++j)
        {
            double dot = 0;
            for (int k = 0; k < 3; ++k) dot += r.axis[i][k]*r.axis[j][k];
            CHECK(dot == Approx(i == j ? 1.0 : 0.0).margin(1e-14));
        }
    }
    const double worst = rebuildError(r, t);
    INFO("worst " << worst);
    CHECK(worst < 1e-13*kf);   // measured 1.1e-14: ~50 ulps of the largest entry
    // The across axis is e (either sign)
    double along = 0;
    for (int k = 0; k < 3; ++k) along += r.axis[across][k]*e[k];
    CHECK(std::abs(along) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("rockPermeability: eigen-decomposition with a vanishing entry", "[unit][correlations]")
{
    // xz = 1e-200 against diagonal entries of 1e-10 to 1e-22: after the
    // first rotation the angle's theta for (x, z) is ~1e190 and theta^2
    // would overflow; with xz = 1e-310 (denormal) the quotient for theta
    // itself would. With the floating-point traps on, as OpenFOAM sets
    // them (FOAM_SIGFPE), an overflow stops the test with SIGFPE (it did
    // in bpmFoam). Checked: the trace, and the tensor rebuilt from the
    // decomposition, to 1e-13 of the largest entry
    for (const double small : {1e-200, 1e-310})
    {
    const double t[6] = {1e-10, 1e-13, small, 3e-12, 0, 1e-22};
    feclearexcept(FE_ALL_EXCEPT);
    const int traps = feenableexcept(FE_OVERFLOW | FE_DIVBYZERO | FE_INVALID);
    const auto r = rockPermeability::symmEigen(t);
    fedisableexcept(FE_ALL_EXCEPT);
    if (traps > 0) feenableexcept(traps);
    CHECK(r.value[0] + r.value[1] + r.value[2]
          == Approx(1e-10 + 3e-12 + 1e-22).epsilon(1e-14));
    const double worst = rebuildError(r, t);
    CHECK(worst < 1e-13*1e-10);
    }
}
