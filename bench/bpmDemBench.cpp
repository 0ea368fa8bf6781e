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
//
// -servo P: bonded, the four lateral walls servo to the confining stress
// P [Pa] (PFC's servo, reduced over the ranks when decomposed) while the
// top platen moves in. -write FILE: the state file at the end (collective
// when decomposed: every rank writes its part with parallel HDF5, or the
// state is gathered and rank 0 writes it), with its size, its time, and
// the memory resident before it and at its peak. Both print the memory
// high-water mark of each process (VmHWM).
//
// -sample FILE: instead of the packing, the bonded sample of a state file
// (e.g. bpmGenerateSample's constant/sample.h5, with its own material),
// loaded as the bonded case (the top wall moving in, -servo on the lateral
// walls); -n and -ratio are then the file's. With -parallel each rank
// reads only its part of the file (dem::io::readStateDecomposed, over the
// boxes decompose() would give the whole sample).
//
// -parallel (built with MPI: mpirun -np P bpmDemBench -parallel ...): the
// same sample decomposed over the P ranks (dem::World::decompose, P boxes
// along x, or -cells NXxNYxNZ; -balance: planes at the particles'
// quantiles instead of equal boxes); the figures are the whole run's, summed
// over the ranks (particle-steps/s: all particles' steps over the slowest
// rank's time), with the communication share (exchanges and reductions,
// waiting included) and the ghosts per rank.
#include "dem/procedures/Packing.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <sys/stat.h>

#include <fstream>
#ifdef BPMFOAM_MPI
#include "dem/parallel/MpiCommunicator.hpp"
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{

//- A line of /proc/self/status in kB (VmHWM, VmRSS), 0 if not there
double procStatus(const char* key)
{
    std::ifstream status("/proc/self/status");
    std::string line;
    const std::size_t n = std::strlen(key);
    while (std::getline(status, line))
    {
        if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
        {
            return std::atof(line.c_str() + n + 1);
        }
    }
    return 0.0;
}

void usage()
{
    std::fprintf
    (
        stderr,
        "Usage: bpmDemBench -case bonded|flatJoint|granular -n N -ratio R"
        " -steps S [-seed K] [-skin S] [-elements NrxNa]"
        " [-servo P] [-write FILE] [-sample FILE]"
        " [-parallel [-cells NXxNYxNZ] [-balance]]\n"
    );
    std::exit(1);
}
}

int main(int argc, char** argv)
{
    bool parallel = false, balance = false;
    std::array<int, 3> cells{0, 0, 0};
    for (int a = 1; a < argc; ++a)
    {
        parallel = parallel || std::string(argv[a]) == "-parallel";
        balance = balance || std::string(argv[a]) == "-balance";
    }
#ifdef BPMFOAM_MPI
    std::shared_ptr<dem::MpiCommunicator> comm;
    if (parallel)
    {
        MPI_Init(&argc, &argv);
        comm = std::make_shared<dem::MpiCommunicator>();
    }
    const bool master = !comm || comm->rank() == 0;
#else
    if (parallel)
    {
        std::fprintf(stderr, "bpmDemBench: -parallel needs a build with MPI\n");
        return 1;
    }
    const bool master = true;
#endif
    std::string mode = "bonded";
    std::size_t n = 20000;
    double ratio = 2.0;
    long steps = 1000;
    unsigned long seed = 1;
    double skinFactor = 0.0;   // skin in units of rMin; 0: library default
    int nRadial = 2, nAngular = 4;
    double servo = 0.0;
    std::string writePath, samplePath;
    for (int a = 1; a < argc; ++a)
    {
        const std::string k = argv[a];
        if (k == "-help" || k == "--help") { usage(); }
        if (k == "-parallel" || k == "-balance") { continue; }
        if (a + 1 >= argc) { usage(); }
        const char* val = argv[++a];
        if (k == "-case") { mode = val; }
        else if (k == "-n") { n = std::strtoul(val, nullptr, 10); }
        else if (k == "-ratio") { ratio = std::atof(val); }
        else if (k == "-steps") { steps = std::atol(val); }
        else if (k == "-seed") { seed = std::strtoul(val, nullptr, 10); }
        else if (k == "-skin") { skinFactor = std::atof(val); }
        else if (k == "-servo") { servo = std::atof(val); }
        else if (k == "-write") { writePath = val; }
        else if (k == "-sample") { samplePath = val; }
        else if (k == "-cells")
        {
            if (std::sscanf(val, "%dx%dx%d", &cells[0], &cells[1], &cells[2]) != 3)
            {
                usage();
            }
        }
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
    dem::Packing pk;
    pk.porosity = 0.0;
    if (samplePath.empty())
    {
        pk = dem::packBox(pp);
    }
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
    double L = 0.0;
    if (samplePath.empty())
    {
        dem::addPacking(world, pk, 2600.0, 0.0);
        if (bonded)
        {
            world.bondContacts();
        }
        L = pk.hi.z - pk.lo.z;
    }
    else
    {
        if (!bonded)
        {
            usage();
        }
        const auto tr0 = std::chrono::steady_clock::now();
#ifdef BPMFOAM_MPI
        if (comm)
        {
            // Each rank reads its own particles and what touches them,
            // over the boxes decompose() would give the whole sample
            if (cells[0] == 0)
            {
                cells = {comm->size(), 1, 1};
            }
            dem::io::readStateDecomposed
            (
                world, samplePath, comm,
                dem::io::fileDecomposition(samplePath, cells, balance)
            );
            std::uint64_t own = world.nOwned();
            comm->sum(&own, 1);
            n = std::size_t(own);
        }
        else
#endif
        {
            dem::io::readState(world, samplePath);
            n = world.particles().size();
        }
        L = world.wall(dem::BoxWall::zMax).point.z
          - world.wall(dem::BoxWall::zMin).point.z;
        const double tRead = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - tr0
        ).count();
        if (master)
        {
            std::printf("sample:                %s (%zu particles, read in"
                " %.2f s)\n", samplePath.c_str(), n, tRead);
        }
    }
    world.initialise();
    const double dt = world.timeStep();
    if (bonded)
    {
        dem::Wall& top = world.wall(dem::BoxWall::zMax);
        top.motion = dem::Wall::Motion::velocity;
        top.velocity = {0, 0, -1e-3*L/(double(steps)*dt)};
        if (servo > 0)
        {
            for (const dem::BoxWall k :
                 {dem::BoxWall::xMin, dem::BoxWall::xMax,
                  dem::BoxWall::yMin, dem::BoxWall::yMax})
            {
                dem::Wall& w = world.wall(k);
                w.motion = dem::Wall::Motion::servo;
                w.targetStress = servo;
                w.maxSpeed = 0.1*L/(double(steps)*dt);
            }
        }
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
#ifdef BPMFOAM_MPI
    if (comm && !world.decomposed())
    {
        if (cells[0] == 0)
        {
            cells = {comm->size(), 1, 1};
        }
        world.decompose(comm, cells, 0.0, balance);
    }
#endif
    world.step();

    const double nb0 = world.statistics().neighbourSeconds;
    const double cm0 = world.statistics().communicationSeconds;
    const auto rb0 = world.statistics().rebuilds;
    const auto t0 = std::chrono::steady_clock::now();
    world.run(std::uint64_t(steps));
    double t = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
    const auto& st = world.statistics();
    // Whole-run figures: sums over the ranks, the slowest rank's time
    double sums[5] =
    {
        double(world.nBonds()), double(world.nContacts()),
        double(world.pairs().size()), double(st.bytes),
        double(world.particles().size() - world.nOwned())
    };
    double shares[2] =
    {
        (st.neighbourSeconds - nb0)/t, (st.communicationSeconds - cm0)/t
    };
    int nRanks = 1;
#ifdef BPMFOAM_MPI
    if (comm)
    {
        comm->sum(sums, 5);
        comm->sum(shares, 2);
        comm->max(&t, 1);
        nRanks = comm->size();
        shares[0] /= nRanks;
        shares[1] /= nRanks;
    }
#endif
    double writeSeconds = 0.0, fileBytes = 0.0;
    // Before and during the write, the largest over ranks [kB]: resident
    // memory, and its peak (VmHWM, reset just before: clear_refs 5)
    double before = 0.0, during = 0.0, hwmSoFar = 0.0;
    if (!writePath.empty())
    {
        hwmSoFar = procStatus("VmHWM");
        before = procStatus("VmRSS");
        {
            std::ofstream reset("/proc/self/clear_refs");
            reset << "5";
        }
        const auto w0 = std::chrono::steady_clock::now();
        dem::io::writeState(world, writePath);
        writeSeconds = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - w0
        ).count();
        during = procStatus("VmHWM");
#ifdef BPMFOAM_MPI
        if (comm)
        {
            comm->max(&before, 1);
            comm->max(&during, 1);
        }
#endif
        if (master)
        {
            struct stat info;
            if (::stat(writePath.c_str(), &info) == 0)
            {
                fileBytes = double(info.st_size);
            }
        }
    }
    // Memory high-water mark of this process [kB], the largest over ranks
    double hwm = std::max(hwmSoFar, procStatus("VmHWM"));
#ifdef BPMFOAM_MPI
    if (comm)
    {
        comm->max(&hwm, 1);
    }
#endif
    if (!master)
    {
#ifdef BPMFOAM_MPI
        comm.reset();
        MPI_Finalize();
#endif
        return 0;
    }

    std::printf("case:                  %s\n", mode.c_str());
    if (flat)
    {
        std::printf("face elements:         %d x %d\n", nRadial, nAngular);
    }
    if (nRanks > 1)
    {
        std::printf("ranks:                 %d (%d x %d x %d boxes)\n",
            nRanks, cells[0], cells[1], cells[2]);
        std::printf("ghosts per rank:       %.0f\n", sums[4]/nRanks);
    }
    std::printf("particles:             %zu\n", n);
    std::printf("radius ratio:          %g\n", ratio);
    if (samplePath.empty())
    {
        std::printf("porosity:              %.3f\n", pk.porosity);
    }
    std::printf("bonds:                 %.0f (%.2f per particle)\n",
        sums[0], 2.0*sums[0]/double(n));
    std::printf("contacts:              %.0f\n", sums[1]);
    std::printf("pairs in Verlet list:  %.0f\n", sums[2]);
    std::printf("time step:             %.4g s\n", world.timeStep());
    std::printf("generation time:       %.2f s\n", tGen);
    std::printf("steps timed:           %ld in %.3f s\n", steps, t);
    std::printf("list rebuilds:         %llu\n",
        static_cast<unsigned long long>(st.rebuilds - rb0));
    std::printf("memory per particle:   %.0f bytes\n", sums[3]/double(n));
    std::printf("neighbour-list share:  %.1f %%\n", 100.0*shares[0]);
    if (nRanks > 1)
    {
        std::printf("communication share:   %.1f %%\n", 100.0*shares[1]);
    }
    if (servo > 0)
    {
        std::printf("lateral wall stress:   %.4g Pa (target %.4g)\n",
            world.walls()[0].stress, servo);
    }
    std::printf("time per step:         %.4g s\n", t/double(steps));
    std::printf("memory high-water:     %.0f MiB per process\n", hwm/1024.0);
    if (!writePath.empty())
    {
        std::printf("state file:            %s, %.1f MiB in %.2f s\n",
            writePath.c_str(), fileBytes/1048576.0, writeSeconds);
        std::printf("memory during write:   %.0f MiB peak per process,"
            " %.0f MiB resident before\n", during/1024.0, before/1024.0);
    }
    std::printf("particle-steps/s: %.4g\n", double(n)*double(steps)/t);
#ifdef BPMFOAM_MPI
    if (comm)
    {
        comm.reset();
        MPI_Finalize();
    }
#endif
    return 0;
}
