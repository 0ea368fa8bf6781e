// boreExposure (coupling/correlations): the exposed area vectors of spheres
// seen from a bore's axis, against closed-form and independent references.
#include "boreExposure.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using namespace bpm::correlations::boreExposure;

namespace
{

const double pi = 3.14159265358979323846;

// A bore along z through (0, 0, 0), e1 x, e2 y
Bore boreZ(const double sMin, const double sMax)
{
    return Bore{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, sMin, sMax};
}

// The exact exposed area of a lone sphere of radius R with its centre at
// the distance D from the axis: in the plane at height dz from its
// centre the section is a circle of radius b = sqrt(R^2 - dz^2), and the
// rays meet it at t(theta) = D cos(theta) - sqrt(b^2 - D^2 sin^2(theta)),
// |theta| <= asin(b/D); A = int dz int t dtheta. Midpoint rule in both
// (4000 x 4000), independent of the ray grid
double loneSphereArea(const double R, const double D)
{
    const int n = 4000;
    double A = 0;
    for (int j = 0; j < n; ++j)
    {
        const double dz = -R + (j + 0.5)*2*R/n;
        const double b = std::sqrt(R*R - dz*dz);
        const double alpha = std::asin(b/D);
        double line = 0;
        for (int k = 0; k < n; ++k)
        {
            const double th = -alpha + (k + 0.5)*2*alpha/n;
            const double sn = D*std::sin(th);
            line += D*std::cos(th) - std::sqrt(std::max(0.0, b*b - sn*sn));
        }
        A += line*2*alpha/n*2*R/n;
    }
    return A;
}

} // End anonymous namespace


TEST_CASE("boreExposure: a lone sphere presents its perspective area", "[unit][correlations]")
{
    // R 1 mm at D 5 mm: the perspective takes 13.4 % off pi R^2 (the near
    // surface is closer to the axis than the centre; to first order
    // pi R/(4 D), 16 %).
    // Rays 0.01 mm apart (200 per diameter): the grid's error is that of a
    // midpoint rule over the sphere's outline, ~ spacing/R = 1 %, with a
    // margin: 1.5 %
    const double R = 1e-3, D = 5e-3;
    const Bore bore = boreZ(-2e-3, 2e-3);
    int nTheta = 0, nAxial = 0;
    rayCounts(bore, D, 1e-5, nTheta, nAxial);
    CHECK(nTheta == 3142);
    CHECK(std::abs(nAxial - 400) <= 1);

    const double c[1][3] = {{D*std::cos(0.3), D*std::sin(0.3), 0.2e-3}};
    const double r[1] = {R};
    double A[1][3];
    std::size_t missed = 0;
    exposedAreas(bore, nTheta, nAxial, 1, c, r, A, &missed);

    const double ref = loneSphereArea(R, D);
    CHECK(ref/(pi*R*R) == Approx(0.8661).margin(1e-3));
    const double magA = std::sqrt(A[0][0]*A[0][0] + A[0][1]*A[0][1] + A[0][2]*A[0][2]);
    CHECK(magA == Approx(ref).epsilon(0.015));
    // Along the centre's direction, normal to the axis
    CHECK(std::abs(A[0][2]) == 0);
    CHECK(std::atan2(A[0][1], A[0][0]) == Approx(0.3).margin(1e-3));
    CHECK(missed > 0);
}

TEST_CASE("boreExposure: a sphere in another's shadow presents nothing", "[unit][correlations]")
{
    // A smaller sphere radially behind a larger one, inside its shadow
    // (the cone from the axis): no ray reaches it. A third one beside the
    // first, in its own rays, is not shadowed
    const Bore bore = boreZ(-3e-3, 3e-3);
    int nTheta = 0, nAxial = 0;
    rayCounts(bore, 3e-3, 2e-5, nTheta, nAxial);
    const double c[3][3] =
    {
        {3e-3, 0, 0}, {5e-3, 0, 0.1e-3}, {0, 4e-3, 0}
    };
    const double r[3] = {1e-3, 0.5e-3, 0.8e-3};
    double A[3][3];
    exposedAreas(bore, nTheta, nAxial, 3, c, r, A);
    CHECK(A[1][0] == 0);
    CHECK(A[1][1] == 0);
    CHECK(A[0][0] > 0);
    CHECK(A[2][1] > 0);
    CHECK(A[2][1] == Approx(loneSphereArea(0.8e-3, 4e-3)).epsilon(0.015));
}

TEST_CASE("boreExposure: a closed wall stops every ray, the frame does not matter", "[unit][correlations]")
{
    // Two layers of spheres about the axis (radius 0.6 mm, 40 around at
    // 3.5 mm: touching, the gaps covered by the second layer, 20 heights):
    // no ray passes, and the sum of the magnitudes is sum t dtheta ds over
    // every ray, between 2 pi L times the nearest and farthest hit
    // distances. The same spheres about an axis along x (rotated frame)
    // give the same areas to round-off
    std::vector<double> r;
    std::vector<std::array<double, 3>> cz, cx;
    const double L = 12e-3;
    for (int layer = 0; layer < 2; ++layer)
    {
        const double rho = 3.5e-3 + layer*0.9e-3;
        for (int j = 0; j < 20; ++j)
        {
            for (int k = 0; k < 40; ++k)
            {
                const double th = 2*pi*(k + 0.5*layer)/40;
                const double z = -L/2 + (j + 0.5)*L/20;
                cz.push_back({rho*std::cos(th), rho*std::sin(th), z});
                // about x: (x, y, z) -> (z, x, y), e1 y, e2 z
                cx.push_back({z, rho*std::cos(th), rho*std::sin(th)});
                r.push_back(0.6e-3);
            }
        }
    }
    const std::size_t n = r.size();
    const Bore bz = boreZ(-L/2 + 0.6e-3, L/2 - 0.6e-3);
    const Bore bx{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, bz.sMin, bz.sMax};
    int nTheta = 0, nAxial = 0;
    rayCounts(bz, 3.5e-3, 0.05e-3, nTheta, nAxial);

    std::vector<std::array<double, 3>> Az(n), Ax(n);
    std::size_t missedZ = 1, missedX = 1;
    exposedAreas
    (
        bz, nTheta, nAxial, n,
        reinterpret_cast<const double (*)[3]>(cz.data()), r.data(),
        reinterpret_cast<double (*)[3]>(Az.data()), &missedZ
    );
    exposedAreas
    (
        bx, nTheta, nAxial, n,
        reinterpret_cast<const double (*)[3]>(cx.data()), r.data(),
        reinterpret_cast<double (*)[3]>(Ax.data()), &missedX
    );
    CHECK(missedZ == 0);
    CHECK(missedX == 0);

    double sum = 0, maxDiff = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        sum += std::hypot(Az[i][0], Az[i][1]);
        CHECK(Az[i][2] == 0);
        // (x, y, z) -> (z, x, y)
        maxDiff = std::max
        (
            maxDiff,
            std::abs(Ax[i][1] - Az[i][0]) + std::abs(Ax[i][2] - Az[i][1])
          + std::abs(Ax[i][0])
        );
    }
    const double H = bz.sMax - bz.sMin;
    CHECK(sum > 2*pi*H*(3.5e-3 - 0.6e-3));
    CHECK(sum < 2*pi*H*(3.5e-3 + 0.3e-3));
    CHECK(maxDiff <= 1e-12*sum/n);
}
