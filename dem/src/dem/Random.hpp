// Random: a seeded generator whose sequence is fixed by this file alone.
//
// std::uniform_real_distribution is implementation-defined, so the same seed
// could give a different sample with another standard library. SplitMix64 +
// xoshiro256** (Blackman & Vigna 2018, https://prng.di.unimi.it/) with our own
// conversions keeps "same seed, same sample" true everywhere. The four state
// words are the whole state (saved with the DEM state).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace dem
{

class Random
{
public:
    explicit Random(std::uint64_t seed = 1) { reseed(seed); }

    void reseed(std::uint64_t seed)
    {
        std::uint64_t z = seed;
        for (auto& s : s_)
        {
            z += 0x9e3779b97f4a7c15ULL;
            std::uint64_t t = z;
            t = (t ^ (t >> 30))*0xbf58476d1ce4e5b9ULL;
            t = (t ^ (t >> 27))*0x94d049bb133111ebULL;
            s = t ^ (t >> 31);
        }
    }

    //- SplitMix64's output function of z + the golden gamma: a bijection
    //  of 64-bit words whose every output bit depends on every input bit,
    //  for seeds made of several keys (mix(mix(a) ^ b))
    static std::uint64_t mix(std::uint64_t z)
    {
        z += 0x9e3779b97f4a7c15ULL;
        z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    std::uint64_t next()
    {
        const std::uint64_t result = rotl(s_[1]*5, 7)*9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    //- Uniform in [0, 1) with 53 random bits
    double uniform() { return double(next() >> 11)*0x1.0p-53; }

    //- Uniform in [a, b)
    double uniform(double a, double b) { return a + (b - a)*uniform(); }

    //- Standard normal (Box-Muller; one value per call, deterministic)
    double normal()
    {
        double u1 = uniform();
        while (u1 <= 0.0) { u1 = uniform(); }
        const double u2 = uniform();
        return std::sqrt(-2.0*std::log(u1))*std::cos(6.283185307179586*u2);
    }

    const std::array<std::uint64_t, 4>& state() const { return s_; }
    void setState(const std::array<std::uint64_t, 4>& s) { s_ = s; }

private:
    static std::uint64_t rotl(std::uint64_t x, int k)
    {
        return (x << k) | (x >> (64 - k));
    }

    std::array<std::uint64_t, 4> s_{};
};

} // namespace dem
