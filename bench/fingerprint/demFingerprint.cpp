// demFingerprint: every result of a set of libdem runs, as hex doubles and
// hashes of the whole state, for checking that a change of layout keeps
// results bit for bit (doc/libdem.md). Not built by CMake: build it against
// two libdem builds and diff the outputs, e.g.
//
//   g++ -O2 -std=c++17 -I<src>/dem/src demFingerprint.cpp \
//       -L<build>/lib -ldem -Wl,-rpath,<build>/lib -o fingerprint
//   ./fingerprint > before.txt    (and after.txt with the other build)
//   diff before.txt after.txt     (empty: bit-identical)
//
// Runs (about 7 s; "quick" about 3 s): genesis in modulus mode (kn/ks 2.5),
// with rolling resistance and a borehole (kn/ks 2.61), and in series mode;
// UCS, Brazilian and direct tension; microcracks; a loaded run with outward
// forces, particle removal and a state-file round trip and restart.
#include "dem/procedures/Genesis.hpp"
#include "dem/procedures/LabTest.hpp"
#include "dem/procedures/Microcracks.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"
#include <cstdio>
#include <cstring>
#include <cstdint>
using namespace dem;

static std::uint64_t h = 1469598103934665603ull;
static void mix(const void* p, std::size_t n)
{ const unsigned char* c = (const unsigned char*)p; for (std::size_t k = 0; k < n; ++k) { h ^= c[k]; h *= 1099511628211ull; } }
template<class T> static void mixv(const std::vector<T>& v) { if (!v.empty()) mix(v.data(), v.size()*sizeof(T)); }
static std::uint64_t hashWorld(const World& w)
{
    h = 1469598103934665603ull;
    const Particles& P = w.particles();
    mixv(P.x); mixv(P.v); mixv(P.w); mixv(P.f); mixv(P.m); mixv(P.id); mixv(P.invMass); mixv(P.invInertia);
    for (const auto& b : w.bonds()) { mix(&b.fn, sizeof b.fn); mix(&b.fs, sizeof b.fs); mix(&b.ms, sizeof b.ms); mix(&b.alive, 1);}
    for (const auto& c : w.pairs()) { mix(&c.fs, sizeof c.fs); mix(&c.i, 4); mix(&c.j, 4);}
    for (const auto& e : w.breaks()) { mix(&e.time, 8); mix(&e.centre, 24); mix(&e.idA, 8); }
    for (const auto& W : w.walls()) { mix(&W.point, 24); mix(&W.force, 24); }
    double t = w.time(), dt = w.timeStep(); mix(&t, 8); mix(&dt, 8);
    return h;
}
static void pr(const char* what, const LabTestResult& r)
{
    std::printf("%s: S %a E %a nu %a broken %zu tension %zu steps %llu relax %llu\n", what,
        r.strength, r.youngModulus, r.poissonRatio, r.broken, r.tension,
        (unsigned long long)r.steps, (unsigned long long)r.relaxSteps);
}

static World sample(bool series, double ratio, double rolling, bool hole)
{
    GenesisParameters gp;
    gp.packing.lo = Vec3{0, 0, 0};
    gp.packing.hi = Vec3{0.009, 0.009, 0.011};
    gp.packing.rMin = 0.45e-3; gp.packing.rMax = 0.9e-3;
    gp.packing.porosity = 0.4; gp.packing.modulus = 1e8;
    gp.packing.relaxSteps = 200; gp.packing.seed = 3; gp.seed = 5;
    gp.contact.modulus = 1e8; gp.contact.stiffnessRatio = ratio; gp.contact.friction = 0.5;
    gp.contact.rollingFriction = rolling;
    if (series) { gp.contact.stiffness = ContactParameters::Stiffness::series; gp.particleKn = 1.1e5; gp.particleKs = 1.1e5/ratio; }
    gp.bond.modulus = 1.3e8; gp.bond.stiffnessRatio = ratio; gp.bond.tensileStrength = 4e5;
    gp.bond.tensileStrengthStd = 1e5; gp.bond.cohesion = 6e5; gp.bond.cohesionStd = 1e5;
    gp.bond.gapTolerance = 0.05e-3; gp.bond.strengthGroups = 3; gp.bond.groupReduction = 0.3;
    gp.install.stress = 1e5; gp.install.friction = 0.5;
    if (hole) { gp.borehole.enabled = true; gp.borehole.radius = 1.5e-3; gp.borehole.centre[0] = 0.0045; gp.borehole.centre[1] = 0.0045; }
    GenesisReport rep;
    World w = generateSample(gp, rep);
    std::printf("genesis %d %g %g %d: n %zu bonds %zu porosity %a stress %a hash %016llx\n", series, ratio, rolling, hole,
        rep.nParticles, rep.nBonds, rep.porosity, rep.meanWallStress, (unsigned long long)hashWorld(w));
    return w;
}

int main(int argc, char** argv)
{
    const bool quick = argc > 1 && std::strcmp(argv[1], "quick") == 0;
    struct Case { bool series; double ratio, rolling; bool hole; };
    const Case cases[] = {{false, 2.5, 0.0, false}, {false, 2.6102177151291559, 0.1, true}, {true, 2.5, 0.0, false}};
    for (const Case& c : cases)
    {
        World w = sample(c.series, c.ratio, c.rolling, c.hole);
        LabTestParameters p; p.strainRate = 0.5; p.maxStrain = 6e-3; p.recordStrain = 1e-4;
        if (!c.hole)
        {
            pr("ucs", uniaxialCompression(w, p));
            if (!quick) { pr("brazilian", brazilian(w, p)); pr("tension", directTension(w, p)); }
        }
        // microcracks, then a loaded run: outward forces on every particle
        World m(w);
        MicrocrackParameters mp; mp.targetBonds = 20; mp.lo = Vec3{0.002,0.002,0.002}; mp.hi = Vec3{0.007,0.007,0.009};
        mp.aMax = 1e-3; mp.seed = 4;
        MicrocrackReport mr = placeMicrocracks(m, mp);
        std::printf("microcracks: deleted %zu drawn %zu bonds %zu\n", mr.deleted, mr.drawn, m.nBonds());
        IntegrationParameters mip = m.integration();
        mip.damping = 0.1;
        m.setIntegration(mip);
        m.initialise();
        const CouplingView P = m.couplingView();
        for (std::size_t i = 0; i < P.size; ++i)
        {
            const Vec3 d = P.x[i] - Vec3{0.0045, 0.0045, 0.0055};
            P.fluidForce[i] = 2.0*d;   // N per m from the centre
        }
        m.run(quick ? 1000 : 3000);
        std::printf("loaded: t %a dt %a bonds %zu breaks %zu hash %016llx\n", m.time(), m.timeStep(), m.nBonds(), m.breaks().size(), (unsigned long long)hashWorld(m));
        std::vector<std::int32_t> rm; for (std::int32_t i = 0; i < std::int32_t(P.size); i += 7) rm.push_back(i);
        m.removeParticles(rm);
        m.run(500);
        std::printf("removed: n %zu bonds %zu breaks %zu hash %016llx\n", m.particles().size(), m.nBonds(), m.breaks().size(), (unsigned long long)hashWorld(m));
        io::writeState(m, "/tmp/bitcheck.h5");
        World r(m.contactParameters(), m.bondParameters(), m.integration());
        io::readState(r, "/tmp/bitcheck.h5");
        std::printf("roundtrip equal %d\n", hashWorld(r) == hashWorld(m));
        r.run(300); m.run(300);
        std::printf("after restart: %016llx %016llx\n", (unsigned long long)hashWorld(m), (unsigned long long)hashWorld(r));
    }
}
