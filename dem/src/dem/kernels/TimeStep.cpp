#include "dem/kernels/TimeStep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{
namespace kernels
{

double timeStep
(
    Particles& p,
    const models::ContactStiffness& stiffness,
    const std::vector<Pair>& pairs,
    const std::vector<models::Bond>& bonds,
    const std::vector<WallPair>& wallPairs,
    const ContactParameters& contact,
    const IntegrationParameters& integration,
    std::size_t& nScaled,
    const TimeStepDecomposition* decomposition
)
{
    const bool scaling = integration.densityScaling;
    if (integration.timeStep > 0 && !scaling)
    {
        return integration.timeStep;
    }
    const std::size_t nAll = p.size();
    const std::size_t n = decomposition ? decomposition->nOwned : nAll;
    std::vector<double> kt(nAll, 0.0), kr(nAll, 0.0);
    for (const Pair& c : pairs)
    {
        const double Ri = p.radius[c.i], Rj = p.radius[c.j];
        const auto [kn, ks] =
            stiffness.pair<models::ShearRatio::divide>(c.i, c.j);
        double ti = kn, tj = kn;
        double ri = ks*Ri*Ri, rj = ks*Rj*Rj;
        if (contact.rollingFriction > 0)
        {
            const double rBar = Ri*Rj/(Ri + Rj);
            ri += ks*rBar*rBar;
            rj += ks*rBar*rBar;
        }
        if (c.bond >= 0)
        {
            const models::Bond& b = bonds[c.bond];
            ti += b.knA + b.ksA;
            tj += b.knA + b.ksA;
            ri += b.ksA*Ri*Ri + b.knI + b.ksJ;
            rj += b.ksA*Rj*Rj + b.knI + b.ksJ;
        }
        kt[c.i] += ti;
        kt[c.j] += tj;
        kr[c.i] += ri;
        kr[c.j] += rj;
    }
    for (const WallPair& c : wallPairs)
    {
        const double R = p.radius[c.p];
        const auto [kn, ks] = stiffness.wall(c.p);
        kt[c.p] += kn;
        kr[c.p] += ks*R*R;
    }
    if (decomposition)
    {
        decomposition->addGhostStiffness(kt, kr);
    }
    double dtMin = std::numeric_limits<double>::max();
    double dtMax = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double R = p.radius[i];
        // A free particle may meet a neighbour next step: assume one contact
        const auto [kSelf, ksSelf] = stiffness.likePair(std::int32_t(i));
        kt[i] = std::max(kt[i], kSelf);
        kr[i] = std::max(kr[i], ksSelf*R*R);
        const double I = 0.4*p.mass[i]*R*R;
        if (!(p.fixity[i] & Fixity::fixVelocity))
        {
            const double t = std::sqrt(p.mass[i]/kt[i]);
            dtMin = std::min(dtMin, t);
            dtMax = std::max(dtMax, t);
        }
        if (!(p.fixity[i] & Fixity::fixSpin))
        {
            const double t = std::sqrt(I/kr[i]);
            dtMin = std::min(dtMin, t);
            dtMax = std::max(dtMax, t);
        }
    }
    if (decomposition)
    {
        decomposition->reduce(dtMin, dtMax);
    }
    if (dtMin == std::numeric_limits<double>::max())
    {
        dtMin = dtMax = 1.0;   // nothing moves freely
    }
    if (!scaling)
    {
        if (nScaled > 0)
        {
            // Scaling was switched off: back to the true inertia
            for (std::size_t i = 0; i < n; ++i)
            {
                p.setTrueInertia(i);
            }
            nScaled = 0;
        }
        return integration.safety*dtMin;
    }

    // Density scaling: inertia raised to m' = k (dt/safety)^2 where needed
    const double dt = integration.timeStep > 0
        ? integration.timeStep : integration.safety*dtMax;
    const double c2 = (dt/integration.safety)*(dt/integration.safety);
    nScaled = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double R = p.radius[i];
        const double m = std::max(p.mass[i], kt[i]*c2);
        const double I = std::max(0.4*p.mass[i]*R*R, kr[i]*c2);
        nScaled += (m > p.mass[i] || I > 0.4*p.mass[i]*R*R);
        p.invMass[i] = 1.0/m;
        p.invInertia[i] = 1.0/I;
    }
    return dt;
}

} // namespace kernels
} // namespace dem
