// bpmDemBench: throughput of the libdem step loop.
//
//   bpmDemBench -case bonded|flatJoint|granular -n N -ratio R -steps S
//               [-seed K] [-skin S]   (Verlet skin in units of rMin)
//               [-elements NrxNa]     (flatJoint: the face, default 2x4)
//
// Builds a dense box (radius expansion to porosity 0.4, radii uniform in
// [rMax/R, rMax]), then times only the stepping:
//   bonded   every initial contact carries a parallel bond (strong enough
//            not to break), damping 0.7, top platen moving slowly inward;
//   flatJoint the same with flat joints (Nr x Na elements, a tenth
//            gapped) instead of parallel bonds;
//   granular no bonds, no damping, random velocities so that the Verlet list
//            is rebuilt every few tens of steps.
// The last line is `particle-steps/s: <value>`.
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
void usage()
{
    std::fprintf
    (
        stderr,
        "Usage: bpmDemBench -case bonded|flatJoint|granular -n N -ratio R"
        " -steps S [-seed K] [-skin S] [-elements NrxNa]\n"
    );
    std::exit(1);
}
}

int main(int argc, char** argv)
{
    std::string mode = "bonded";
    std::size_t n = 20000;
    double ratio = 2.0;
    long steps = 1000;
    unsigned long seed = 1;
    double skinFactor = 0.0;   // skin in units of rMin; 0: library default
    int nRadial = 2, nAngular = 4;
    for (int a = 1; a < argc; ++a)
    {
        const std::string k = argv[a];
        if (k == "-help" || k == "--help") { usage(); }
        if (a + 1 >= argc) { usage(); }
        const char* val = argv[++a];
        if (k == "-case") { mode = val; }
        else if (k == "-n") { n = std::strtoul(val, nullptr, 10); }
        else if (k == "-ratio") { ratio = std::atof(val); }
        else if (k == "-steps") { steps = std::atol(val); }
        else if (k == "-seed") { seed = std::strtoul(val, nullptr, 10); }
        else if (k == "-skin") { skinFactor = std::atof(val); }
        else if (k == "-elements")
        {
            if (std::sscanf(val, "%dx%d", &nRadial, &nAngular) != 2)
            {
                usage();
            }
        }
        else { usage(); }
    }
    const bool flat = mode == "flatJoint";
    const bool bonded = mode == "bonded" || flat;
    if ((!bonded && mode != "granular") || n < 2 || !(ratio >= 1)
     || steps < 1)
    {
        usage();
    }

    const double rMax = 0.5e-3;
    dem::PackingParameters pp;
    pp.nParticles = n;
    pp.rMax = rMax;
    pp.rMin = rMax/ratio;
    pp.porosity = 0.4;
    pp.modulus = 1e8;
    pp.seed = seed;
    pp.relaxSteps = 300;

    const auto tg0 = std::chrono::steady_clock::now();
    const dem::Packing pk = dem::packBox(pp);
    const double tGen = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - tg0
    ).count();

    dem::ContactParameters cp;
    cp.modulus = 1e8;       // the packing's modulus: its overlaps stay valid
    cp.stiffnessRatio = 2.5;
    cp.friction = 0.5;
    dem::BondParameters bp;
    bp.modulus = 1e8;
    bp.stiffnessRatio = 2.5;
    bp.tensileStrength = 1e12;
    bp.cohesion = 1e12;
    bp.gapTolerance = 0.05*pp.rMin;
    if (flat)
    {
        bp.model = dem::BondParameters::Model::flatJoint;
        bp.flatJoint.radialElements = nRadial;
        bp.flatJoint.angularElements = nAngular;
        bp.flatJoint.gappedFraction = 0.1;
        bp.flatJoint.residualFriction = 0.5;
    }
    dem::IntegrationParameters ip;
    ip.damping = bonded ? 0.7 : 0.0;
    ip.skin = skinFactor*pp.rMin;

    dem::World world(cp, bp, ip, seed);
    dem::addPacking(world, pk, 2600.0, 0.0);
    if (bonded)
    {
        world.bondContacts();
    }
    world.initialise();
    const double dt = world.timeStep();
    const double L = pk.hi.z - pk.lo.z;
    if (bonded)
    {
        dem::Wall& top = world.wall(dem::BoxWall::zMax);
        top.motion = dem::Wall::Motion::velocity;
        top.velocity = {0, 0, -1e-3*L/(double(steps)*dt)};
    }
    else
    {
        dem::Random rng(seed + 7);
        const double vMag = 0.2*pp.rMin/(25.0*dt);
        for (std::size_t i = 0; i < world.particles().size(); ++i)
        {
            const double vx = vMag*rng.uniform(-1, 1);
            const double vy = vMag*rng.uniform(-1, 1);
            const double vz = vMag*rng.uniform(-1, 1);
            world.setVelocity(std::int32_t(i), {vx, vy, vz});
        }
    }
    world.step();

    const double nb0 = world.statistics().neighbourSeconds;
    const auto rb0 = world.statistics().rebuilds;
    const auto t0 = std::chrono::steady_clock::now();
    world.run(std::uint64_t(steps));
    const double t = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
    const auto& st = world.statistics();

    std::printf("case:                  %s\n", mode.c_str());
    if (flat)
    {
        std::printf("face elements:         %d x %d\n", nRadial, nAngular);
    }
    std::printf("particles:             %zu\n", world.particles().size());
    std::printf("radius ratio:          %g\n", ratio);
    std::printf("porosity:              %.3f\n", pk.porosity);
    std::printf("bonds:                 %zu (%.2f per particle)\n",
        world.nBonds(), 2.0*double(world.nBonds())/double(n));
    std::printf("contacts:              %zu\n", world.nContacts());
    std::printf("pairs in Verlet list:  %zu\n", world.pairs().size());
    std::printf("time step:             %.4g s\n", world.timeStep());
    std::printf("generation time:       %.2f s\n", tGen);
    std::printf("steps timed:           %ld in %.3f s\n", steps, t);
    std::printf("list rebuilds:         %llu\n",
        static_cast<unsigned long long>(st.rebuilds - rb0));
    std::printf("memory per particle:   %.0f bytes\n",
        double(st.bytes)/double(n));
    std::printf("neighbour-list share:  %.1f %%\n",
        100.0*(st.neighbourSeconds - nb0)/t);
    std::printf("particle-steps/s: %.4g\n", double(n)*double(steps)/t);
    return 0;
}
