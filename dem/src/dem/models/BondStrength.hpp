// BondStrength: how each parallel bond's strengths sigma_c and c are drawn.
//
// Distributions (mean mu, standard deviation s, CoV v = s/mu) [Pa]:
//   normal    mu + s N(0, 1), non-positive draws redrawn (truncated normal;
//             for v <= 0.3 the truncation moves the mean by < 1e-6 mu)
//   weibull   lambda (-ln(1 - U))^(1/k), U uniform in [0, 1):
//             shape k from v^2 = Gamma(1 + 2/k)/Gamma(1 + 1/k)^2 - 1,
//             scale lambda = mu/Gamma(1 + 1/k), so the mean and std are
//             exactly mu and s (Weibull 1951, J Appl Mech 18:293-297):
//             never negative (no truncation), the weakest-link law of
//             brittle strength.
//
// Group-wise strength reduction (the paper, section 2.2: the bonds made by
// each generation of smaller particles have their own, lower strengths):
// with nGroups size classes of equal width over [rMin, rMax] by the smaller
// radius r of the pair, group g = floor(nGroups (rMax - r)/(rMax - rMin)),
// clipped to nGroups - 1 (group 0: the largest particles), the drawn
// strengths are multiplied by
//   f_g = 1 - reduction g/(nGroups - 1),   0 <= reduction < 1.
#pragma once

#include "dem/Parameters.hpp"
#include "dem/Random.hpp"

#include <cmath>
#include <stdexcept>

namespace dem
{
namespace models
{

//- Weibull shape k whose coefficient of variation is cov (> 0), by bisection
//  on ln k; CoV(k) falls monotonically with k. Relative accuracy 1e-12.
inline double weibullShape(double cov)
{
    if (!(cov > 0.0))
    {
        throw std::invalid_argument("dem::weibullShape: CoV must be > 0");
    }
    const auto cov2 = [](double k)
    {
        return std::exp(std::lgamma(1 + 2/k) - 2*std::lgamma(1 + 1/k)) - 1;
    };
    double lo = std::log(0.02), hi = std::log(1e6);
    if (cov2(std::exp(lo)) < cov*cov || cov2(std::exp(hi)) > cov*cov)
    {
        throw std::invalid_argument
        (
            "dem::weibullShape: CoV outside the range of k in [0.02, 1e6]"
        );
    }
    for (int it = 0; it < 200 && hi - lo > 1e-13; ++it)
    {
        const double mid = 0.5*(lo + hi);
        if (cov2(std::exp(mid)) > cov*cov)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return std::exp(0.5*(lo + hi));
}

//- Draws one strength per call from (mean, std, distribution); the shape
//  and scale are computed once, so a draw costs one or two uniforms.
class StrengthSampler
{
public:
    StrengthSampler
    (
        double mean, double sd, BondParameters::Distribution dist
    )
    :
        mean_(mean),
        sd_(sd),
        weibull_(dist == BondParameters::Distribution::weibull && sd > 0)
    {
        if (weibull_)
        {
            shape_ = weibullShape(sd/mean);
            invShape_ = 1.0/shape_;
            scale_ = mean/std::tgamma(1 + invShape_);
        }
    }

    double draw(Random& rng) const
    {
        if (!(sd_ > 0.0))
        {
            return mean_;
        }
        for (;;)
        {
            const double s = weibull_
                ? scale_*std::pow(-std::log1p(-rng.uniform()), invShape_)
                : mean_ + sd_*rng.normal();
            if (s > 0.0)
            {
                return s;
            }
        }
    }

    double shape() const { return shape_; }
    double scale() const { return scale_; }

private:
    double mean_, sd_;
    bool weibull_;
    double shape_ = 0.0, invShape_ = 0.0, scale_ = 0.0;
};

//- Group index of a bond whose smaller particle radius is r
inline int strengthGroup(double r, double rMin, double rMax, int nGroups)
{
    if (nGroups <= 1 || !(rMax > rMin))
    {
        return 0;
    }
    const int g = int(std::floor(nGroups*(rMax - r)/(rMax - rMin)));
    return g < 0 ? 0 : (g >= nGroups ? nGroups - 1 : g);
}

//- Strength factor f_g of group g
inline double groupStrengthFactor(int g, int nGroups, double reduction)
{
    return nGroups <= 1 ? 1.0 : 1.0 - reduction*double(g)/double(nGroups - 1);
}

} // namespace models
} // namespace dem
