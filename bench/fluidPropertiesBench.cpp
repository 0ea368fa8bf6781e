// fluidPropertiesBench: cost of one fluid-state evaluation, co2::state(T, p)
// and water::state(T, p), the per-cell call of the solver.
//
//   g++ -std=c++17 -O2 -I coupling/correlations \
//       -o fluidPropertiesBench bench/fluidPropertiesBench.cpp
//   ./fluidPropertiesBench [repeats]      (default 5)
//
// Each set is a 101 x 101 grid of (T, p), evaluated 20 times per repeat;
// the fastest repeat is reported (the machine is shared), as microseconds
// per call, with the mean number of phir evaluations of the CO2 density
// solver on that set. One thread.
#include "CO2SpanWagner.hpp"
#include "waterIF97.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace bpm::correlations;

namespace
{

struct Set
{
    const char* name;
    double T0, T1, p0, p1;
};

template<class F>
double microsecondsPerCall(const Set& s, F state, int repeats)
{
    constexpr int n = 100;
    double best = 1e30;
    volatile double sink = 0;
    for (int r = 0; r < repeats; ++r)
    {
        const auto t0 = std::chrono::steady_clock::now();
        double acc = 0;
        for (int k = 0; k < 20; ++k)
        {
            for (int i = 0; i <= n; ++i)
            {
                for (int j = 0; j <= n; ++j)
                {
                    const double T = s.T0 + (s.T1 - s.T0)*i/n;
                    const double p = s.p0 + (s.p1 - s.p0)*j/n;
                    acc += state(T, p).rho;
                }
            }
        }
        const auto t1 = std::chrono::steady_clock::now();
        sink = sink + acc;
        best = std::min
        (
            best,
            std::chrono::duration<double, std::micro>(t1 - t0).count()
           /(20.0*(n + 1)*(n + 1))
        );
    }
    return best;
}

double meanEvaluations(const Set& s)
{
    constexpr int n = 100;
    long total = 0;
    for (int i = 0; i <= n; ++i)
    {
        for (int j = 0; j <= n; ++j)
        {
            const double T = s.T0 + (s.T1 - s.T0)*i/n;
            const double p = s.p0 + (s.p1 - s.p0)*j/n;
            total += co2::spanWagner::solveDensity(T, p).evaluations;
        }
    }
    return double(total)/((n + 1)*(n + 1));
}

} // End anonymous namespace


int main(int argc, char** argv)
{
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;

    const Set co2Sets[] =
    {
        {"CO2 storage: 300-400 K, 8-40 MPa (supercritical/liquid)",
            300, 400, 8e6, 40e6},
        {"CO2 around the critical point: 300-320 K, 5-10 MPa",
            300, 320, 5e6, 10e6},
        {"CO2 gas: 300-600 K, 0.1-3 MPa", 300, 600, 0.1e6, 3e6},
    };
    std::printf("| set | us/call | phir evaluations/call |\n|---|---|---|\n");
    for (const Set& s : co2Sets)
    {
        const double us = microsecondsPerCall
        (
            s, [](double T, double p) { return co2::state(T, p); }, repeats
        );
        std::printf("| %s | %.2f | %.2f |\n", s.name, us, meanEvaluations(s));
    }
    const Set w{"water region 1: 280-600 K, 13-100 MPa", 280, 600, 13e6, 100e6};
    const double us = microsecondsPerCall
    (
        w, [](double T, double p) { return water::state(T, p); }, repeats
    );
    std::printf("| %s | %.2f | - |\n", w.name, us);
    return 0;
}
