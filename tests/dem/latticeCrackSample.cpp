// latticeCrackSample: a bonded simple-cubic lattice of equal spheres with
// one planar crack of known aperture, written as a libdem state file that
// bpmFoam reads as its sampleFile (tests/cases/parallelPlate).
//
//   latticeCrackSample <out.h5> <R> <nx> <ny> <nz> <axis> <layer> <opening>
//
// The spheres (radius R [m]) touch: centres at (i + 1/2) 2R. Every
// touching pair is bonded. With opening > 0 the bonds between lattice
// layers layer-1 and layer along axis (0 x, 1 y, 2 z) are broken as break
// events (World::breakBond, tension) and the layers from `layer` on are
// moved by `opening` [m] along the axis: two bonded blocks, a planar crack
// whose surface separation is exactly `opening`. opening 0: intact.
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
    if (argc != 9)
    {
        std::fprintf
        (
            stderr,
            "usage: %s <out.h5> <R> <nx> <ny> <nz> <axis> <layer> <opening>\n",
            argv[0]
        );
        return 1;
    }
    const std::string out = argv[1];
    const double R = std::atof(argv[2]);
    const int n[3] = {std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5])};
    const int axis = std::atoi(argv[6]);
    const int layer = std::atoi(argv[7]);
    const double opening = std::atof(argv[8]);

    if (!(R > 0) || n[0] < 1 || n[1] < 1 || n[2] < 1 || axis < 0 || axis > 2
     || layer < 1 || layer >= n[axis] || opening < 0)
    {
        std::fprintf(stderr, "latticeCrackSample: bad arguments\n");
        return 1;
    }

    dem::ContactParameters contact;
    dem::BondParameters bond;
    bond.gapTolerance = 1e-6*R;
    dem::IntegrationParameters integration;

    dem::World world(contact, bond, integration, 1);

    // The lattice and the six box walls bpmFoam's loading stages expect
    // (fixed, touching the outer spheres; the far wall beyond the opening)
    dem::Packing lattice;
    for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
    for (int k = 0; k < n[2]; ++k)
    {
        lattice.x.push_back
        (
            dem::Vec3{(i + 0.5)*2*R, (j + 0.5)*2*R, (k + 0.5)*2*R}
        );
        lattice.radius.push_back(R);
    }
    lattice.lo = dem::Vec3{0, 0, 0};
    lattice.hi = dem::Vec3{n[0]*2*R, n[1]*2*R, n[2]*2*R};
    (axis == 0 ? lattice.hi.x : axis == 1 ? lattice.hi.y : lattice.hi.z)
        += opening;
    dem::addPacking(world, lattice, 2600, 0);

    const std::size_t nBonds = world.bondContacts();

    const auto coord = [&](const dem::Vec3& x)
    {
        return axis == 0 ? x.x : axis == 1 ? x.y : x.z;
    };
    const double plane = layer*2*R;

    std::size_t nBroken = 0;
    if (opening > 0)
    {
        const auto& p = world.particles();
        for (std::size_t b = 0; b < world.bonds().size(); ++b)
        {
            const auto& bd = world.bonds()[b];
            if (!bd.alive)
            {
                continue;
            }
            const double a = coord(p.x[bd.i]) - plane;
            const double c = coord(p.x[bd.j]) - plane;
            if (a*c < 0)
            {
                world.breakBond(b, dem::models::BreakMode::tension);
                ++nBroken;
            }
        }
        const auto& q = world.particles();
        for (std::size_t i = 0; i < q.size(); ++i)
        {
            if (coord(q.x[i]) > plane)
            {
                dem::Vec3 x = q.x[i];
                (axis == 0 ? x.x : axis == 1 ? x.y : x.z) += opening;
                world.setPosition(std::int32_t(i), x);
            }
        }
    }

    dem::io::writeState(world, out);

    std::printf
    (
        "latticeCrackSample: %zu particles, %zu bonds, %zu broken across the"
        " plane %g m (axis %d), opening %g m -> %s\n",
        world.particles().size(), nBonds, nBroken, plane, axis, opening,
        out.c_str()
    );
    return 0;
}
