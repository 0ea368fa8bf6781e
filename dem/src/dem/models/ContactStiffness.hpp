// ContactStiffness: kn and ks of a contact, the one place where the contact
// model's stiffness mode (SPEC 2, paper Eq 2-5) is applied. The force
// kernels (pair and wall), the time step and the procedures that need a
// contact's stiffness (genesis's force sums, the lab tests' force ratio) all
// ask this object, so the modes cannot drift apart.
//
//   modulus mode: kn = 2 R~ Ec = (RA + RB) Ec,  ks = kn (ks/kn)        [N/m]
//   series mode:  kn = knA knB/(knA + knB),     ks = ksA ksB/(ksA + ksB)
//   wall:         a body like the particle: modulus kn = 2 R Ec, series
//                 kn = knA (the wall is rigid), ks likewise
//   like pair:    the particle against one like itself, the time step's
//                 estimate for a free particle: modulus 2 R Ec, series knA/2
//
// Round-off: in modulus mode ks is kn/(kn/ks) for walls and for the time
// step's estimates, but kn times the reciprocal of kn/ks in the force
// kernel's pair loop (no division in the hot loop): ShearRatio says which.
// The two differ in the last bit for ratios such as 2.5, and the difference
// is kept on purpose: genesis is chaotic, so unifying them changes every
// sample made so far (measured: a 373-particle genesis makes 1066 or 1070
// bonds instead of 1053). Unify them with the next change that moves
// results anyway.
//
// Potyondy & Cundall 2004, doi:10.1016/j.ijrmms.2004.09.011 (section 2.2).
#pragma once

#include "dem/Parameters.hpp"
#include "dem/models/LinearContact.hpp"

#include <cstdint>

namespace dem
{
namespace models
{

//- How ks follows from kn in modulus mode (see Round-off above)
enum class ShearRatio
{
    multiply,   //!< ks = kn*(1/(kn/ks)): the force kernel's pairs
    divide      //!< ks = kn/(kn/ks): walls, the time step
};

//- Normal and shear stiffness of one contact [N/m]
struct Stiffness
{
    double kn, ks;
};

class ContactStiffness
{
public:
    //- radius, kn and ks: the per-particle arrays (kn, ks read in series
    //  mode only); they must outlive this object
    ContactStiffness
    (
        const ContactParameters& contact,
        const double* radius,
        const double* kn,
        const double* ks
    )
    :
        series_(contact.stiffness == ContactParameters::Stiffness::series),
        modulus_(contact.modulus),
        ratio_(contact.stiffnessRatio),
        ksPerKn_(1.0/contact.stiffnessRatio),
        radius_(radius),
        kn_(kn),
        ks_(ks)
    {}

    bool series() const { return series_; }

    //- Ec [Pa] (modulus mode)
    double modulus() const { return modulus_; }

    //- 1/(kn/ks), the factor of the force kernel's pairs (modulus mode)
    double shearPerNormal() const { return ksPerKn_; }

    //- Particle-particle contact of i and j
    template<ShearRatio Ratio = ShearRatio::multiply>
    Stiffness pair(std::int32_t i, std::int32_t j) const
    {
        if (series_)
        {
            return
            {
                seriesStiffness(kn_[i], kn_[j]), seriesStiffness(ks_[i], ks_[j])
            };
        }
        const double kn =
            contactNormalStiffness(radius_[i], radius_[j], modulus_);
        return {kn, Ratio == ShearRatio::multiply ? kn*ksPerKn_ : kn/ratio_};
    }

    //- Contact of particle i with a wall
    Stiffness wall(std::int32_t i) const
    {
        if (series_)
        {
            return {kn_[i], ks_[i]};
        }
        const double kn =
            contactNormalStiffness(radius_[i], radius_[i], modulus_);
        return {kn, kn/ratio_};
    }

    //- Contact of particle i with one like itself
    Stiffness likePair(std::int32_t i) const
    {
        if (series_)
        {
            return {0.5*kn_[i], 0.5*ks_[i]};
        }
        return wall(i);
    }

private:
    bool series_;
    double modulus_;    //!< Ec [Pa]
    double ratio_;      //!< kn/ks [-]
    double ksPerKn_;    //!< 1/(kn/ks) [-]
    const double* radius_;
    const double* kn_;
    const double* ks_;
};

} // namespace models
} // namespace dem
