// Particles: the per-particle arrays of a World, structure of arrays, and
// the one list of them (forEachArray) that re-sorting, removal and the state
// file walk, so that an array added here is carried by all of them.
#pragma once

#include "dem/Vec3.hpp"

#include <cstdint>
#include <vector>

namespace dem
{

//- Particle data, structure of arrays. Index order may change (Morton
//  re-sort); `id` is the persistent identity.
struct Particles
{
    std::vector<Vec3> x, v, w;          //!< position, velocity, spin
    std::vector<Vec3> f, m;             //!< contact force, moment (last step)
    std::vector<Vec3> fluidForce;       //!< external force held constant [N]
    std::vector<Vec3> fluidMoment;      //!< external moment [N m]
    std::vector<double> radius, mass, invMass, invInertia;
    std::vector<double> kn, ks;         //!< per-particle stiffness (series)
    std::vector<std::uint8_t> fixity;   //!< Fixity bits
    std::vector<std::uint8_t> symmetry; //!< bit k: touches symmetry plane k
    std::vector<std::int64_t> id;

    std::size_t size() const { return x.size(); }

    //- Inverse mass and inertia of particle i from its true mass (no
    //  density scaling), I = 0.4 m R^2
    void setTrueInertia(std::size_t i)
    {
        invMass[i] = 1.0/mass[i];
        invInertia[i] = 1.0/(0.4*mass[i]*radius[i]*radius[i]);
    }

    //- Call f(name, array) for every per-particle array above, in this
    //  order: the one list that re-sorting, removal and the state file use,
    //  so that an array added here is carried by all of them
    template<class F>
    void forEachArray(F&& f)
    {
        forEach(*this, f);
    }
    template<class F>
    void forEachArray(F&& f) const
    {
        forEach(*this, f);
    }

private:
    template<class P, class F>
    static void forEach(P& p, F& f)
    {
        f("id", p.id);
        f("x", p.x);
        f("v", p.v);
        f("w", p.w);
        f("f", p.f);
        f("m", p.m);
        f("fluidForce", p.fluidForce);
        f("fluidMoment", p.fluidMoment);
        f("radius", p.radius);
        f("mass", p.mass);
        f("invMass", p.invMass);
        f("invInertia", p.invInertia);
        f("kn", p.kn);
        f("ks", p.ks);
        f("fixity", p.fixity);
        f("symmetry", p.symmetry);
    }
};

} // namespace dem
