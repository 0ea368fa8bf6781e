#include "dem/procedures/LabTest.hpp"
#include "dem/World.hpp"
#include "dem/models/LinearContact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace dem
{

namespace
{
constexpr double pi = 3.14159265358979323846;
const double nan = std::numeric_limits<double>::quiet_NaN();

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Box
{
    Vec3 lo, hi;
    bool walls;     //!< from the sample's box walls
};

//- The sample's box: its first six walls if they are the box of
//  dem::addPacking (xMin xMax yMin yMax zMin zMax, normals inward), else
//  the particles' extent
Box sampleBox(const World& w)
{
    const std::vector<Wall>& W = w.walls();
    bool walls = W.size() >= std::size_t(nBoxWalls);
    for (int k = 0; walls && k < nBoxWalls; ++k)
    {
        walls = norm(W[k].normal - boxWallNormal(BoxWall(k))) < 1e-9;
    }
    Box b;
    b.walls = walls;
    if (walls)
    {
        boxWallBounds(W, b.lo, b.hi);
        if (b.hi.x > b.lo.x && b.hi.y > b.lo.y && b.hi.z > b.lo.z)
        {
            return b;
        }
    }
    b.walls = false;
    const Particles& P = w.particles();
    if (P.size() == 0)
    {
        throw std::invalid_argument
        (
            "dem::labTest: the sample has no particles"
        );
    }
    b.lo = b.hi = P.x[0];
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const double r = P.radius[i];
        for (int a = 0; a < 3; ++a)
        {
            b.lo[a] = std::min(b.lo[a], P.x[i][a] - r);
            b.hi[a] = std::max(b.hi[a], P.x[i][a] + r);
        }
    }
    return b;
}


//- The cross-section of a prism loaded along z (uniaxial compression,
//  direct tension): its widths in x and y and their product
void setPrismSection(LabTestResult& r, const Box& box)
{
    r.width[0] = box.hi.x - box.lo.x;
    r.width[1] = box.hi.y - box.lo.y;
    r.area = r.width[0]*r.width[1];
}


//- 1 for particles with an intact bond
std::vector<char> bondedParticles(const World& w)
{
    std::vector<char> bonded(w.particles().size(), 0);
    for (const models::Bond& b : w.bonds())
    {
        if (b.alive)
        {
            bonded[b.i] = bonded[b.j] = 1;
        }
    }
    return bonded;
}

//- 1 for particles whose centre lies in the box widened by the largest
//  radius: the sample, less particles that a release pushed away
std::vector<char> inBox(const World& w, const Box& box)
{
    const Particles& P = w.particles();
    const double rMax = P.radius.empty()
        ? 0.0 : *std::max_element(P.radius.begin(), P.radius.end());
    std::vector<char> in(P.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        bool inside = true;
        for (int a = 0; a < 3; ++a)
        {
            inside = inside && P.x[i][a] > box.lo[a] - rMax
                && P.x[i][a] < box.hi[a] + rMax;
        }
        in[i] = inside;
    }
    return in;
}

//- Extent [lo, hi] of the particle surfaces along axis a, over mask
void extent
(
    const World& w, const std::vector<char>& mask, int a, double& lo, double& hi
)
{
    const Particles& P = w.particles();
    lo = std::numeric_limits<double>::max();
    hi = -lo;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (mask[i])
        {
            lo = std::min(lo, P.x[i][a] - P.radius[i]);
            hi = std::max(hi, P.x[i][a] + P.radius[i]);
        }
    }
    if (!(hi > lo))
    {
        throw std::invalid_argument
        (
            "dem::labTest: no particle left in the sample box"
        );
    }
}

double maxRadius(const World& w)
{
    const std::vector<double>& r = w.particles().radius;
    return r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
}

//- Integration overrides (an inertia scaled earlier is restored by the
//  world's next rebuild when the test runs without density scaling)
void applyIntegration(World& w, const LabTestParameters& p)
{
    IntegrationParameters ip = w.integration();
    if (p.damping >= 0)
    {
        ip.damping = p.damping;
    }
    if (p.densityScaling >= 0)
    {
        ip.densityScaling = p.densityScaling > 0;
    }
    ip.gravity = Vec3{0, 0, 0};
    w.setIntegration(ip);
    w.freeParticles();
}

//- Phase 1: cycle the free sample until it is in equilibrium
void release(World& w, const LabTestParameters& p, LabTestResult& r)
{
    const std::size_t nBreaks0 = w.breaks().size();
    w.initialise();
    std::uint64_t steps = 0;
    const std::uint64_t chunk = 50;
    w.run(p.relaxMinSteps);
    steps += p.relaxMinSteps;
    double ratio = labForceRatio(w);
    while (!(ratio < p.relaxForceRatio) && steps < p.relaxMaxSteps)
    {
        const std::uint64_t n = std::min(chunk, p.relaxMaxSteps - steps);
        w.run(n);
        steps += n;
        ratio = labForceRatio(w);
    }
    r.relaxSteps = steps;
    r.relaxForceRatio = ratio;
    r.relaxConverged = ratio < p.relaxForceRatio;
    r.relaxBroken = w.breaks().size() - nBreaks0;
}

//- Reference positions (by id) of the bonded particles when loading begins
class LateralFit
{
public:
    LateralFit(const World& w, double sign)
    :
        sign_(sign)
    {
        if (w.decomposed())
        {
            // Every rank keeps every bonded particle's reference: they
            // move between ranks while loading
            const WorldState s = w.gatherState();
            std::vector<char> bonded(s.particles.size(), 0);
            for (const models::Bond& b : s.bonds)
            {
                if (b.alive)
                {
                    bonded[b.i] = bonded[b.j] = 1;
                }
            }
            reference(s.particles, bonded);
            return;
        }
        reference(w.particles(), bondedParticles(w));
    }

    //- eps_xx = cov(X, u_x)/var(X), eps_yy likewise, times sign
    void strains(const World& w, double eps[2]) const
    {
        const Particles& P = w.particles();
        double n = 0, sX[2] = {0, 0}, sU[2] = {0, 0}, sXX[2] = {0, 0},
               sXU[2] = {0, 0};
        for (std::size_t i = 0; i < w.nOwned(); ++i)
        {
            const auto it = ref_.find(P.id[i]);
            if (it == ref_.end())
            {
                continue;
            }
            const Vec3 u = P.x[i] - it->second;
            const Vec3 X = it->second - centre_;    // centred: no cancellation
            n += 1;
            for (int a = 0; a < 2; ++a)
            {
                sX[a] += X[a];
                sU[a] += u[a];
                sXX[a] += X[a]*X[a];
                sXU[a] += X[a]*u[a];
            }
        }
        // Decomposed: every rank's own particles
        double sums[9] =
        {
            n, sX[0], sX[1], sU[0], sU[1], sXX[0], sXX[1], sXU[0], sXU[1]
        };
        w.sumOverRanks(sums, 9);
        n = sums[0];
        for (int a = 0; a < 2; ++a)
        {
            sX[a] = sums[1 + a];
            sU[a] = sums[3 + a];
            sXX[a] = sums[5 + a];
            sXU[a] = sums[7 + a];
        }
        // (no 0/0 here: OpenFOAM runs with FOAM_SIGFPE trapping)
        for (int a = 0; a < 2; ++a)
        {
            eps[a] = 0.0;
            if (n > 1)
            {
                const double var = sXX[a] - sX[a]*sX[a]/n;
                const double cov = sXU[a] - sX[a]*sU[a]/n;
                eps[a] = var > 0 ? sign_*cov/var : 0.0;
            }
        }
    }

private:
    void reference(const Particles& P, const std::vector<char>& bonded)
    {
        double n = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            if (bonded[i])
            {
                ref_.emplace(P.id[i], P.x[i]);
                centre_ += P.x[i];
                n += 1;
            }
        }
        if (n > 0)
        {
            centre_ *= 1.0/n;
        }
    }

    double sign_;
    Vec3 centre_{0, 0, 0};
    std::unordered_map<std::int64_t, Vec3> ref_;
};

//- Phase 3, common to the three tests. force(): the mean platen/grip force
//  [N], positive in the loading sense; strain(): the axial strain.
template<class Force, class Strain>
void load
(
    World& w, const LabTestParameters& p, LabTestResult& r,
    const Force& force, const Strain& strain, double lateralSign,
    const LabTestLog& log
)
{
    const auto say = [&](const std::string& s) { if (log) { log(s); } };
    if (p.communicator)
    {
        std::array<int, 3> cells = p.cells;
        if (cells[0] == 0 && cells[1] == 0 && cells[2] == 0)
        {
            cells = {p.communicator->size(), 1, 1};
        }
        w.decompose(p.communicator, cells);
    }
    const LateralFit fit(w, lateralSign);
    r.nBonds = w.nBondsTotal();
    {
        double n = double(w.nOwned());
        w.sumOverRanks(&n, 1);
        r.nParticles = std::size_t(n);
    }

    const double t0 = w.time();
    const std::size_t nBreaks0 = w.breaks().size();
    std::size_t nCounted = nBreaks0;
    std::size_t nTension = 0, nShear = 0;   // this rank's
    const std::uint64_t step0 = w.stepCount();
    const auto c0 = Clock::now();

    auto row = [&]()
    {
        LabTestPoint q;
        q.time = w.time() - t0;
        q.axialStrain = strain();
        fit.strains(w, q.lateralStrain);
        q.force = force();
        q.stress = q.force/r.area;
        q.broken = r.broken;
        q.tension = r.tension;
        q.shear = r.shear;
        r.curve.push_back(q);
    };

    w.initialise();
    r.timeStep = w.timeStep();
    r.nDensityScaled = w.nDensityScaled();
    r.strength = -std::numeric_limits<double>::max();
    double peakTime = 0.0;
    std::size_t peakBroken = 0;
    row();
    double nextRow = p.recordStrain;
    double nextLog = p.progressFraction > 0
        ? p.progressFraction*p.maxStrain : std::numeric_limits<double>::max();

    for (;;)
    {
        w.step();

        const std::vector<BreakEvent>& ev = w.breaks();
        for (; nCounted < ev.size(); ++nCounted)
        {
            const bool tension =
                ev[nCounted].mode == models::BreakMode::tension;
            ++(tension ? nTension : nShear);
        }
        double counts[2] = {double(nTension), double(nShear)};
        w.sumOverRanks(counts, 2);   // decomposed: every rank's
        r.tension = std::size_t(counts[0]);
        r.shear = std::size_t(counts[1]);
        r.broken = r.tension + r.shear;

        const double F = force();
        const double s = F/r.area;
        const double e = strain();
        if (s > r.strength)
        {
            r.strength = s;
            r.peakForce = F;
            r.peakStrain = e;
            peakTime = w.time() - t0;
            peakBroken = r.broken;
        }

        const bool failed =
            r.broken > 0 && r.strength > 0 && s < p.stopFraction*r.strength;
        const bool done = failed || e >= p.maxStrain;
        if (e >= nextRow || done)
        {
            row();
            while (nextRow <= e)
            {
                nextRow += p.recordStrain;
            }
        }
        if (e >= nextLog || done)
        {
            const double sec = secondsSince(c0);
            const double steps = double(w.stepCount() - step0);
            const double rate = sec > 0 ? steps/sec : 0.0;
            const double left = (p.maxStrain - e)/p.strainRate/w.timeStep();
            std::ostringstream os;
            os.precision(4);
            os << "strain " << e << ", stress " << s << " Pa (peak "
               << r.strength << "), bonds broken " << r.broken
               << " (tension " << r.tension << ", shear " << r.shear << "), "
               << std::uint64_t(steps) << " steps, " << rate << " steps/s";
            if (!done && rate > 0)
            {
                os << ", ETA <= " << left/rate << " s";
            }
            say(os.str());
            while (nextLog <= e)
            {
                nextLog += p.progressFraction*p.maxStrain;
            }
        }
        if (done)
        {
            r.stop = failed ? LabTestStop::postPeak : LabTestStop::maxStrain;
            break;
        }
    }
    r.steps = w.stepCount() - step0;
    r.duration = w.time() - t0;

    // Crack initiation: the first row with 1 % of the peak's breaks
    const double ciBreaks = std::max(1.0, std::ceil(0.01*double(peakBroken)));
    r.crackInitiation = nan;
    for (const LabTestPoint& q : r.curve)
    {
        if (q.time > peakTime)
        {
            break;
        }
        if (double(q.broken) >= ciBreaks)
        {
            r.crackInitiation = q.stress;
            break;
        }
    }

    // E (and nu): the pre-peak rows within [fitLow, fitHigh] of the peak
    std::vector<double> eps, sig, lat;
    for (const LabTestPoint& q : r.curve)
    {
        if (q.time > peakTime)
        {
            break;
        }
        if (q.stress >= p.fitLow*r.strength && q.stress <= p.fitHigh*r.strength)
        {
            eps.push_back(q.axialStrain);
            sig.push_back(q.stress);
            lat.push_back(0.5*(q.lateralStrain[0] + q.lateralStrain[1]));
        }
    }
    r.fitPoints = eps.size();
    if (eps.size() >= 3)
    {
        double a, r2;
        r.youngModulus = fitLine(eps, sig, a, r2);
        r.fitR2 = r2;
        r.poissonRatio = -fitLine(eps, lat, a, r2);
    }
    else
    {
        r.youngModulus = r.poissonRatio = r.fitR2 = nan;
    }
}

double platenFriction(const LabTestParameters& p, const LabTestResult& r)
{
    return p.platenFriction >= 0
        ? p.platenFriction
        : (r.test == LabTestType::brazilian ? 0.5 : 0.0);
}

//- Two fixed platens normal to z at the extreme surfaces of the particles
//  in the box; returns the index of the bottom one (the top one follows)
int addPlatens(World& w, const Box& box)
{
    double zLo, zHi;
    extent(w, inBox(w, box), 2, zLo, zHi);
    Wall bottom;
    bottom.point = Vec3{0, 0, zLo};
    bottom.normal = Vec3{0, 0, 1};
    Wall top = bottom;
    top.point = Vec3{0, 0, zHi};
    top.normal = Vec3{0, 0, -1};
    const int k = w.addWall(bottom);
    w.addWall(top);
    return k;
}

//- Set the platens bottom, bottom + 1 moving towards each other at half
//  strainRate*L0 each, L0 their distance
void startPlatens
(
    World& w, int bottom, const LabTestParameters& p, LabTestResult& r
)
{
    Wall& B = w.wall(std::size_t(bottom));
    Wall& T = w.wall(std::size_t(bottom + 1));
    r.length = T.point.z - B.point.z;
    r.strainRate = p.strainRate;
    r.platenSpeed = 0.5*p.strainRate*r.length;
    r.platenFriction = platenFriction(p, r);
    for (Wall* W : {&B, &T})
    {
        W->motion = Wall::Motion::velocity;
        W->velocity = r.platenSpeed*W->normal;
        W->friction = r.platenFriction;
        W->area = r.area;
        W->spanA[0] = W->spanA[1] = W->spanB[0] = W->spanB[1] = -1;
    }
}

std::string releaseLine(const LabTestResult& r)
{
    std::ostringstream os;
    os.precision(4);
    os << "release: " << r.relaxSteps << " steps, force ratio "
       << r.relaxForceRatio << (r.relaxConverged ? "" : " (NOT converged)")
       << ", " << r.relaxBroken << " bonds broken";
    return os.str();
}

std::string startLine(const LabTestResult& r, World& w)
{
    std::ostringstream os;
    os.precision(5);
    os << labTestName(r.test) << ": " << w.particles().size()
       << " particles, " << w.nBonds() << " bonds, L0 " << r.length
       << " m, area " << r.area << " m^2, strain rate " << r.strainRate
       << " 1/s (" << r.platenSpeed << " m/s each end), dt "
       << w.timeStep() << " s";
    if (w.integration().densityScaling)
    {
        os << ", density scaling on (" << w.nDensityScaled() << " scaled)";
    }
    return os.str();
}

} // namespace


const char* labTestName(LabTestType test)
{
    switch (test)
    {
        case LabTestType::uniaxialCompression: return "uniaxialCompression";
        case LabTestType::directTension: return "directTension";
        case LabTestType::brazilian: return "brazilian";
        case LabTestType::triaxial: return "triaxial";
    }
    return "unknown";
}


void checkLabTestParameters(const LabTestParameters& p)
{
    auto require = [](bool ok, const char* what)
    {
        if (!ok)
        {
            throw std::invalid_argument(std::string("dem::labTest: ") + what);
        }
    };
    require(p.strainRate > 0, "strainRate must be > 0");
    require(p.maxStrain > 0 && p.maxStrain < 1, "maxStrain must be in (0, 1)");
    require(p.stopFraction > 0 && p.stopFraction < 1,
            "stopFraction must be in (0, 1)");
    require(p.recordStrain > 0 && p.recordStrain < p.maxStrain,
            "recordStrain must be in (0, maxStrain)");
    require(p.relaxForceRatio > 0, "relaxForceRatio must be > 0");
    require(p.relaxMaxSteps >= p.relaxMinSteps,
            "relaxMaxSteps must be >= relaxMinSteps");
    require(p.damping < 1, "damping must be < 1");
    require(p.fitLow >= 0 && p.fitLow < p.fitHigh && p.fitHigh <= 1,
            "the fit range must satisfy 0 <= fitLow < fitHigh <= 1");
    require(p.gripDepth >= 0, "gripDepth must be >= 0");
    require(p.discDiameter >= 0, "discDiameter must be >= 0");
    require(p.discThickness >= 0, "discThickness must be >= 0");
    require(p.progressFraction >= 0, "progressFraction must be >= 0");
    require(p.confiningStress >= 0, "confiningStress must be >= 0");
    require(p.confiningTolerance > 0 && p.confiningTolerance < 1,
            "confiningTolerance must be in (0, 1)");
}


bool labTestBox(const World& sample, Vec3& lo, Vec3& hi)
{
    const Box b = sampleBox(sample);
    lo = b.lo;
    hi = b.hi;
    return b.walls;
}


double fitLine
(
    const std::vector<double>& x, const std::vector<double>& y,
    double& intercept, double& r2
)
{
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 2)
    {
        intercept = r2 = nan;
        return nan;
    }
    double mx = 0, my = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        mx += x[k];
        my += y[k];
    }
    mx /= double(n);
    my /= double(n);
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        sxx += (x[k] - mx)*(x[k] - mx);
        sxy += (x[k] - mx)*(y[k] - my);
        syy += (y[k] - my)*(y[k] - my);
    }
    const double b = sxx > 0 ? sxy/sxx : nan;
    intercept = my - b*mx;
    r2 = sxx > 0 && syy > 0 ? sxy*sxy/(sxx*syy) : 1.0;
    return b;
}


double labForceRatio(const World& w)
{
    const Particles& P = w.particles();
    const models::ContactStiffness stiffness = w.contactStiffness();
    const std::vector<models::Bond>& bonds = w.bonds();
    const bool flat = w.bondStore().flatJoint();
    double fSum = 0.0;
    std::size_t nc = 0;
    for (const Pair& c : w.pairs())
    {
        const double gap =
            norm(P.x[c.j] - P.x[c.i]) - P.radius[c.i] - P.radius[c.j];
        double f = 0.0;
        bool carries = false;
        if (gap < 0.0)
        {
            f -= stiffness.pair(c.i, c.j).kn*gap;
            carries = true;
        }
        if (c.bond >= 0 && flat)
        {
            // a flat joint's face (bonded or not) replaces the contact
            f = std::abs(bonds[c.bond].fn) + norm(bonds[c.bond].fs);
            carries = true;
        }
        else if (c.bond >= 0 && bonds[c.bond].alive)
        {
            f = std::abs(f - bonds[c.bond].fn) + norm(bonds[c.bond].fs);
            carries = true;
        }
        if (carries)
        {
            fSum += std::abs(f);
            ++nc;
        }
    }
    double fu = 0.0;
    std::size_t nf = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        if (!(P.fixity[i] & Fixity::fixVelocity))
        {
            fu += norm(P.f[i]);
            ++nf;
        }
    }
    if (nf == 0 || fu == 0.0)
    {
        return 0.0;
    }
    if (nc == 0 || !(fSum > 0))
    {
        return std::numeric_limits<double>::infinity();
    }
    return (fu/double(nf))/(fSum/double(nc));
}


World extractParticles(const World& source, const std::vector<char>& keep)
{
    if (keep.size() != source.particles().size())
    {
        throw std::invalid_argument
        (
            "dem::extractParticles: mask size differs from the particle"
            " count"
        );
    }
    // The one way to cut a World: removeParticles, on a copy
    World out(source);
    std::vector<std::int32_t> drop;
    for (std::size_t i = 0; i < keep.size(); ++i)
    {
        if (!keep[i])
        {
            drop.push_back(std::int32_t(i));
        }
    }
    out.removeParticles(drop);
    out.clearLoading();
    return out;
}


// ---- the tests --------------------------------------------------------------

LabTestResult uniaxialCompression
(
    const World& sample, const LabTestParameters& p, const LabTestLog& log
)
{
    checkLabTestParameters(p);
    const auto c0 = Clock::now();
    const auto say = [&](const std::string& s) { if (log) { log(s); } };
    LabTestResult r;
    r.test = LabTestType::uniaxialCompression;

    World w(sample);
    const Box box = sampleBox(w);
    setPrismSection(r, box);
    applyIntegration(w, p);
    int bottom = 4;
    if (box.walls)
    {
        // PFC's procedure: the box's zMin and zMax walls are the platens,
        // in contact from the genesis; the other walls are moved out of
        // reach (removing them would renumber the wall contacts)
        const double far = 10.0*norm(box.hi - box.lo);
        for (std::size_t k = 0; k < w.walls().size(); ++k)
        {
            Wall& W = w.wall(k);
            W.motion = Wall::Motion::fixed;
            W.velocity = Vec3{0, 0, 0};
            if (k != 4 && k != 5)
            {
                W.point -= far*W.normal;
            }
            else
            {
                W.friction = platenFriction(p, r);
            }
        }
        release(w, p, r);
    }
    else
    {
        w.removeWalls();
        release(w, p, r);
        bottom = addPlatens(w, box);
    }
    say(releaseLine(r));

    startPlatens(w, bottom, p, r);
    w.initialise();
    say(startLine(r, w));
    const Wall& B = w.walls()[bottom];
    const Wall& T = w.walls()[bottom + 1];
    const double L0 = r.length;
    load
    (
        w, p, r,
        [&]() { return 0.5*(B.normalForce + T.normalForce); },
        [&]() { return (L0 - (T.point.z - B.point.z))/L0; },
        -1.0, log
    );
    r.seconds = secondsSince(c0);
    return r;
}


LabTestResult directTension
(
    const World& sample, const LabTestParameters& p, const LabTestLog& log
)
{
    checkLabTestParameters(p);
    const auto c0 = Clock::now();
    const auto say = [&](const std::string& s) { if (log) { log(s); } };
    LabTestResult r;
    r.test = LabTestType::directTension;

    World w(sample);
    const Box box = sampleBox(w);
    setPrismSection(r, box);
    w.removeWalls();
    applyIntegration(w, p);
    release(w, p, r);
    say(releaseLine(r));

    // Grips: bonded particles with centres within gripDepth of the faces
    const std::vector<char> bonded = bondedParticles(w);
    double zLo, zHi;
    extent(w, inBox(w, box), 2, zLo, zHi);
    r.gripDepth = p.gripDepth > 0 ? p.gripDepth : 2.0*maxRadius(w);
    if (!(zHi - zLo > 2.0*r.gripDepth + 2.0*maxRadius(w)))
    {
        std::ostringstream os;
        os << "dem::directTension: grips of depth " << r.gripDepth
           << " m leave no free length in a sample of length " << zHi - zLo
           << " m";
        throw std::invalid_argument(os.str());
    }
    // The grips are rigid: strain and rate refer to the free length
    // between them (the planes of the innermost grip centres)
    r.length = zHi - zLo - 2.0*r.gripDepth;
    r.strainRate = p.strainRate;
    r.platenSpeed = 0.5*p.strainRate*r.length;
    const double zMid = 0.5*(zLo + zHi);
    const Particles& P = w.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const double z = P.x[i].z;
        const int grip =
            z < zLo + r.gripDepth ? 0 : (z > zHi - r.gripDepth ? 1 : -1);
        if (bonded[i] && grip >= 0)
        {
            const auto k = std::int32_t(i);
            w.setFixity(k, Fixity::fixAll);
            w.setVelocity(k, Vec3{0, 0, grip ? r.platenSpeed : -r.platenSpeed});
            w.setSpin(k, Vec3{0, 0, 0});
            ++r.nGrip[grip];
        }
    }
    if (r.nGrip[0] == 0 || r.nGrip[1] == 0)
    {
        throw std::invalid_argument
        (
            "dem::directTension: a grip holds no bonded particle"
        );
    }
    w.initialise();
    say(startLine(r, w));

    // Force on each grip: the sum of its particles' contact and bond forces
    // (forces between grip particles cancel); tension positive
    const double t0 = w.time();
    const double rate = p.strainRate;
    load
    (
        w, p, r,
        [&]()
        {
            // (decomposed: each rank's own grip particles, summed)
            const Particles& Q = w.particles();
            double grips[2] = {0.0, 0.0};    // top, bottom
            for (std::size_t i = 0; i < w.nOwned(); ++i)
            {
                if (Q.fixity[i] & Fixity::fixVelocity)
                {
                    grips[Q.x[i].z > zMid ? 0 : 1] += Q.f[i].z;
                }
            }
            w.sumOverRanks(grips, 2);
            return 0.5*(grips[1] - grips[0]);
        },
        [&]() { return rate*(w.time() - t0); },
        1.0, log
    );
    r.seconds = secondsSince(c0);
    return r;
}


LabTestResult brazilian
(
    const World& sample, const LabTestParameters& p, const LabTestLog& log
)
{
    checkLabTestParameters(p);
    const auto c0 = Clock::now();
    const auto say = [&](const std::string& s) { if (log) { log(s); } };
    LabTestResult r;
    r.test = LabTestType::brazilian;

    World src(sample);
    const Box box = sampleBox(src);
    const Vec3 L = box.hi - box.lo;
    const double D = p.discDiameter > 0 ? p.discDiameter : std::min(L.x, L.z);
    const double t =
        p.discThickness > 0 ? p.discThickness : std::min(L.y, 0.5*D);
    if (D > std::min(L.x, L.z)*(1 + 1e-9) || t > L.y*(1 + 1e-9))
    {
        std::ostringstream os;
        os << "dem::brazilian: a disc of diameter " << D << " m and thickness "
           << t << " m does not fit the sample (" << L.x << " x " << L.y
           << " x " << L.z << " m; disc axis y, loaded along z)";
        throw std::invalid_argument(os.str());
    }
    r.discDiameter = D;
    r.discThickness = t;
    r.width[0] = L.x;
    r.width[1] = L.y;
    r.area = 0.5*pi*D*t;   // sigma = F/area = 2F/(pi D t)

    // The disc: centres inside the cylinder, held to it by a bond with
    // another particle of the disc (a particle held only by contacts would
    // drift off the cut surface)
    const Vec3 c = 0.5*(box.lo + box.hi);
    const Particles& P = src.particles();
    std::vector<char> keep(P.size(), 0);
    std::size_t nInside = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const Vec3 d = P.x[i] - c;
        keep[i] = d.x*d.x + d.z*d.z <= 0.25*D*D && std::abs(d.y) <= 0.5*t;
        nInside += keep[i];
    }
    std::vector<char> held(P.size(), 0);
    for (const models::Bond& b : src.bonds())
    {
        if (b.alive && keep[b.i] && keep[b.j])
        {
            held[b.i] = held[b.j] = 1;
        }
    }
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        keep[i] = keep[i] && held[i];
    }
    const std::size_t nKept =
        std::size_t(std::count(keep.begin(), keep.end(), char(1)));
    r.nDropped = nInside - nKept;
    if (nKept < 2)
    {
        throw std::invalid_argument
        (
            "dem::brazilian: the disc holds fewer than 2 particles"
        );
    }

    World w = extractParticles(src, keep);
    applyIntegration(w, p);
    release(w, p, r);
    say(releaseLine(r));

    const int bottom = addPlatens(w, box);
    startPlatens(w, bottom, p, r);
    w.initialise();
    say(startLine(r, w));
    const Wall& B = w.walls()[bottom];
    const Wall& T = w.walls()[bottom + 1];
    const double L0 = r.length;
    load
    (
        w, p, r,
        [&]() { return 0.5*(B.normalForce + T.normalForce); },
        [&]() { return (L0 - (T.point.z - B.point.z))/L0; },
        -1.0, log
    );
    r.youngModulus = r.poissonRatio = r.fitR2 = nan;
    r.fitPoints = 0;
    r.seconds = secondsSince(c0);
    return r;
}


LabTestResult runLabTest
(
    LabTestType test, const World& sample, const LabTestParameters& p,
    const LabTestLog& log
)
{
    switch (test)
    {
        case LabTestType::uniaxialCompression:
            return uniaxialCompression(sample, p, log);
        case LabTestType::directTension:
            return directTension(sample, p, log);
        case LabTestType::brazilian:
            return brazilian(sample, p, log);
        case LabTestType::triaxial:
            return triaxialCompression(sample, p, log);
    }
    throw std::invalid_argument("dem::runLabTest: unknown test");
}


LabTestResult triaxialCompression
(
    const World& sample, const LabTestParameters& p, const LabTestLog& log
)
{
    checkLabTestParameters(p);
    if (!(p.confiningStress > 0))
    {
        throw std::invalid_argument
        (
            "dem::triaxialCompression: confiningStress must be > 0 (at 0:"
            " uniaxialCompression)"
        );
    }
    const auto c0 = Clock::now();
    const auto say = [&](const std::string& s) { if (log) { log(s); } };
    LabTestResult r;
    r.test = LabTestType::triaxial;
    r.confiningStress = p.confiningStress;

    World w(sample);
    const Box box = sampleBox(w);
    if (!box.walls)
    {
        throw std::invalid_argument
        (
            "dem::triaxialCompression: the sample has no box walls (a"
            " sample of bpmGenerateSample has them)"
        );
    }
    setPrismSection(r, box);
    applyIntegration(w, p);
    r.platenFriction = platenFriction(p, r);

    // Phase 1b: every wall servo to sigma_3 (the locked-in stress of the
    // genesis is replaced by the confinement), the walls' areas from the
    // distances between the others (genesis's spans); the servo speed
    // capped at the loading speed
    const double sigma3 = p.confiningStress;
    const double cap = p.strainRate*(box.hi.z - box.lo.z);
    for (int k = 0; k < nBoxWalls; ++k)
    {
        Wall& W = w.wall(std::size_t(k));
        W.motion = Wall::Motion::servo;
        W.targetStress = sigma3;
        W.gain = 0.0;
        W.maxSpeed = cap;
        W.velocity = Vec3{0, 0, 0};
        W.friction = r.platenFriction;
    }
    const std::size_t nBreaks0 = w.breaks().size();
    w.initialise();
    const auto walls3 = [&]()
    {
        double worst = 0.0;
        for (int k = 0; k < nBoxWalls; ++k)
        {
            worst = std::max
            (
                worst, std::abs(w.walls()[std::size_t(k)].stress - sigma3)
            );
        }
        return worst/sigma3;
    };
    std::uint64_t steps = 0;
    w.run(p.relaxMinSteps);
    steps += p.relaxMinSteps;
    double ratio = labForceRatio(w);
    while
    (
        !(ratio < p.relaxForceRatio && walls3() <= p.confiningTolerance)
     && steps < p.relaxMaxSteps
    )
    {
        const std::uint64_t n = std::min<std::uint64_t>(50, p.relaxMaxSteps - steps);
        w.run(n);
        steps += n;
        ratio = labForceRatio(w);
    }
    r.relaxSteps = r.confineSteps = steps;
    r.relaxForceRatio = ratio;
    r.relaxConverged = ratio < p.relaxForceRatio;
    r.confineConverged = walls3() <= p.confiningTolerance;
    r.relaxBroken = w.breaks().size() - nBreaks0;
    {
        std::ostringstream os;
        os.precision(4);
        os << "confinement: sigma_3 " << sigma3 << " Pa on the six walls, "
           << steps << " steps, walls within " << 100*walls3() << " %"
           << (r.confineConverged ? "" : " (NOT within confiningTolerance)")
           << ", force ratio " << ratio
           << (r.relaxConverged ? "" : " (NOT converged)") << ", "
           << r.relaxBroken << " bonds broken";
        say(os.str());
    }

    // Phase 3: the zMin/zMax walls load; the lateral walls hold sigma_3
    startPlatens(w, 4, p, r);
    w.initialise();
    say(startLine(r, w));
    const Wall& B = w.walls()[wallIndex(BoxWall::zMin)];
    const Wall& T = w.walls()[wallIndex(BoxWall::zMax)];
    const auto section = [&]()
    {
        const auto at = [&](BoxWall k) { return w.walls()[wallIndex(k)].point; };
        return (at(BoxWall::xMax).x - at(BoxWall::xMin).x)
              *(at(BoxWall::yMax).y - at(BoxWall::yMin).y);
    };
    const double L0 = r.length;
    const double A0 = r.area;
    load
    (
        w, p, r,
        [&]()
        {
            const double sigma1 = 0.5*(B.normalForce + T.normalForce)/section();
            return (sigma1 - sigma3)*A0;
        },
        [&]() { return (L0 - (T.point.z - B.point.z))/L0; },
        -1.0, log
    );
    r.deviatorStrength = r.strength;
    r.strength += sigma3;
    r.seconds = secondsSince(c0);
    return r;
}


StrengthEnvelope fitStrengthEnvelope
(
    const std::vector<double>& sigma3, const std::vector<double>& sigma1
)
{
    if (sigma3.size() != sigma1.size())
    {
        throw std::invalid_argument
        (
            "dem::fitStrengthEnvelope: sigma_3 and sigma_1 differ in length"
        );
    }
    StrengthEnvelope e;
    e.cohesion = e.frictionAngle = e.r2MohrCoulomb = nan;
    e.sigmaCi = e.mi = e.r2HoekBrown = nan;
    std::vector<double> distinct(sigma3);
    std::sort(distinct.begin(), distinct.end());
    if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 2)
    {
        return e;
    }
    double a, r2;
    const double b = fitLine(sigma3, sigma1, a, r2);
    if (b > 1 && a > 0)
    {
        const double s = (b - 1)/(b + 1);
        e.frictionAngle = std::asin(s);
        e.cohesion = a*(1 - s)/(2*std::cos(e.frictionAngle));
        e.r2MohrCoulomb = r2;
    }
    std::vector<double> q2(sigma3.size());
    for (std::size_t k = 0; k < q2.size(); ++k)
    {
        q2[k] = (sigma1[k] - sigma3[k])*(sigma1[k] - sigma3[k]);
    }
    double c0, r2h;
    const double slope = fitLine(sigma3, q2, c0, r2h);
    if (c0 > 0)
    {
        e.sigmaCi = std::sqrt(c0);
        e.mi = slope/e.sigmaCi;
        e.r2HoekBrown = r2h;
    }
    return e;
}


RateCheckResult loadingRateCheck
(
    LabTestType test, const World& sample, const LabTestParameters& p,
    const LabTestLog& log
)
{
    RateCheckResult rc;
    rc.rate = runLabTest(test, sample, p, log);
    LabTestParameters half = p;
    half.strainRate = 0.5*p.strainRate;
    rc.halfRate = runLabTest(test, sample, half, log);
    rc.strengthChange =
        std::abs(rc.halfRate.strength - rc.rate.strength)
       /std::abs(rc.halfRate.strength);
    rc.modulusChange =
        std::abs(rc.halfRate.youngModulus - rc.rate.youngModulus)
       /std::abs(rc.halfRate.youngModulus);
    return rc;
}

} // namespace dem
