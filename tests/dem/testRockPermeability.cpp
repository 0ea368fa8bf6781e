// rockPermeability (coupling/correlations): the formulas of the bondedRock
// permeability model, by hand and in their limits. Pure formulas.
#include "rockPermeability.hpp"

#include <catch2/catch.hpp>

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
