// Real-fluid properties (coupling/correlations): CO2 (Span-Wagner 1996
// equation of state, Fenghour 1998 viscosity) and compressed liquid water
// (IAPWS-IF97 region 1, IAPWS 2008 viscosity) against the published check
// values, the compressibility against finite differences of the density,
// the density solver near the critical point and at saturation, and the
// range checks. Pure formulas: no OpenFOAM, no libdem.
//
// "To the printed digits": a published value printed with k decimals is
// matched when ours rounds to it, |ours - printed| <= half a unit of its
// last digit (plus 1e-12 relative for the last bit of rounding).
#include "CO2SpanWagner.hpp"
#include "waterIF97.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace bpm::correlations;

namespace
{

//- A value as printed in a table: its number and half a unit of its last
//  digit ("1167.03" -> 0.005, "0.120241800e-2" -> 5e-12, "942" -> 0.5)
struct Printed
{
    double value;
    double halfUnit;
};

Printed printed(const char* text)
{
    const char* dot = std::strchr(text, '.');
    const char* e = std::strpbrk(text, "eE");
    int decimals = 0;
    if (dot)
    {
        decimals = int((e ? e : text + std::strlen(text)) - dot - 1);
    }
    const int exponent = e ? std::atoi(e + 1) : 0;
    return {std::atof(text), 0.5*std::pow(10.0, exponent - decimals)};
}

std::string full(double x)
{
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.15g", x);
    return buf;
}

//- ours (in the table's unit) rounds to the printed value
void checkPrinted(const std::string& what, double ours, const char* text)
{
    const Printed P = printed(text);
    const double err = std::abs(ours - P.value);
    INFO(what << ": ours " << full(ours) << ", printed " << text
         << ", |difference| " << full(err) << ", half unit "
         << full(P.halfUnit));
    CHECK(err <= P.halfUnit + 1e-12*std::abs(P.value));
}

//- Central difference of ln rho in p: (1/rho) drho/dp, relative step h
template<class Density>
double finiteDifferenceCompressibility
(
    Density rhoOf, double T, double p, double h
)
{
    const double dp = h*p;
    return (std::log(rhoOf(T, p + dp)) - std::log(rhoOf(T, p - dp)))
        /(2.0*dp);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * CO2 * * * * * * * * * * * * * * * * * //

TEST_CASE("CO2 Span-Wagner: single-phase table (Table 35)",
          "[unit][correlations]")
{
    // Span & Wagner (1996) Table 35, as reproduced in pychemqt's test of the
    // equation (lib/mEoS/CO2.py): T [K], p [MPa] -> rho [kg/m^3], u, h
    // [kJ/kg], s, cv, cp [kJ/(kg K)], w [m/s]. The 190 K row of that table
    // (below the triple point, an extrapolation) is outside our range.
    struct Row
    {
        double T, p;
        const char *rho, *u, *h, *s, *cv, *cp, *w;
    };
    const Row rows[] =
    {
        {1100, 0.05, "0.24057", "675.87", "883.71", "1.5137", "1.0702",
            "1.2592", "494.54"},
        {280, 0.1, "1.9021", "-68.784", "-16.209", "-0.05256", "0.639",
            "0.8333", "261.03"},
        {300, 0.101325, "1.7966", "-55.76", "0.63726", "0.00307", "0.65935",
            "0.85262", "269.38"},
        {1100, 0.2, "0.96197", "675.75", "883.66", "1.2517", "1.0702",
            "1.2594", "494.75"},
        {500, 0.5, "5.3126", "93.079", "187.19", "0.1757", "0.82672",
            "1.0207", "340.25"},
        {220, 1, "1167.03", "-420.8", "-419.95", "-2.1884", "0.97034",
            "1.9589", "953.55"},
        {300, 2, "39.42", "-69.155", "-18.42", "-0.60581", "0.71116",
            "1.0206", "254.15"},
        {500, 5, "54.826", "81.644", "172.84", "-0.28196", "0.84035",
            "1.084", "337.43"},
        {300, 10, "801.62", "-257.46", "-244.98", "-1.5496", "0.94964",
            "2.9906", "414.28"},
        {1000, 20, "101.27", "553.1", "750.6", "0.24652", "1.0516",
            "1.2727", "501.16"},
        {300, 50, "1028.94", "-310.05", "-261.46", "-1.7458", "0.92303",
            "1.7514", "827.23"},
        {240, 100, "1257.21", "-424.46", "-344.92", "-2.2162", "1.0037",
            "1.6854", "1265.1"},
        {600, 200, "876.69", "8.1703", "236.3", "-0.96106", "1.0016",
            "1.4019", "942"},
        {310, 600, "1444.64", "-386.39", "28.939", "-2.1927", "1.1442",
            "1.5427", "1903"},
        {1100, 800, "1092.77", "545.32", "1277.4", "-0.43587", "1.202",
            "1.4286", "1542.2"},
    };
    for (const Row& r : rows)
    {
        const double p = r.p*1e6;
        const std::string at =
            "T = " + full(r.T) + " K, p = " + full(r.p) + " MPa";
        const double rho = co2::density(r.T, p);
        checkPrinted(at + ", rho", rho, r.rho);

        const co2::Properties P = co2::properties(r.T, rho);
        checkPrinted(at + ", u", P.u/1e3, r.u);
        checkPrinted(at + ", h", P.h/1e3, r.h);
        checkPrinted(at + ", s", P.s/1e3, r.s);
        checkPrinted(at + ", cv", P.cv/1e3, r.cv);
        checkPrinted(at + ", cp", P.cp/1e3, r.cp);
        checkPrinted(at + ", w", P.w, r.w);

        // pressure(T, rho) at the printed density: p within the printed
        // density's rounding, |dp| <= halfUnit(rho) dp/drho
        const Printed rhoP = printed(r.rho);
        const double dpdrho = 1.0/(rhoP.value*co2::compressibility(r.T,
            rhoP.value));
        INFO(at << ": p(T, rho printed) = " << full(co2::pressure(r.T,
            rhoP.value)));
        CHECK(std::abs(co2::pressure(r.T, rhoP.value) - p)
              <= 1.01*rhoP.halfUnit*dpdrho);
    }
}

TEST_CASE("CO2 Span-Wagner: saturation table (Table 34) and the critical"
          " point", "[unit][correlations]")
{
    // Span & Wagner (1996) Table 34 (as reproduced in pychemqt's test):
    // T [K] -> p_sat [MPa], rho', rho'' [kg/m^3], cp', cp'' [kJ/(kg K)],
    // w', w'' [m/s]. The 300 K row is 4 K below T_c, where cp is 9-12 times
    // its gas value and the non-analytic terms matter.
    struct Row
    {
        double T;
        const char *p, *rhoL, *rhoV, *cpL, *cpV, *wL, *wV;
    };
    const Row rows[] =
    {
        {216.592, "0.51796", "1178.46", "13.761", "1.9532", "0.90872",
            "975.85", "222.78"},
        {250, "1.785", "1045.97", "46.644", "2.132", "1.2366", "731.78",
            "221.22"},
        {280, "4.1607", "883.58", "121.74", "2.8141", "2.2769", "471.54",
            "207.72"},
        {300, "6.7131", "679.24", "268.58", "8.6979", "11.921", "245.67",
            "185.33"},
    };
    for (const Row& r : rows)
    {
        const std::string at = "T = " + full(r.T) + " K";
        const auto s = co2::saturation(r.T);
        checkPrinted(at + ", p_sat", s.p/1e6, r.p);
        checkPrinted(at + ", rho'", s.rhoLiquid, r.rhoL);
        checkPrinted(at + ", rho''", s.rhoVapour, r.rhoV);
        const co2::Properties L = co2::properties(r.T, s.rhoLiquid);
        const co2::Properties V = co2::properties(r.T, s.rhoVapour);
        checkPrinted(at + ", cp'", L.cp/1e3, r.cpL);
        checkPrinted(at + ", cp''", V.cp/1e3, r.cpV);
        checkPrinted(at + ", w'", L.w, r.wL);
        checkPrinted(at + ", w''", V.w, r.wV);

        // density() just above (below) p_sat: the liquid (vapour), 1e-7
        // of p away from p_sat moves rho by 1e-7 p c_f, < 1e-6 relative
        // here
        if (r.T > co2::Tt)
        {
            CHECK(co2::density(r.T, s.p*(1 + 1e-7))
                  == Approx(s.rhoLiquid).epsilon(1e-6));
            CHECK(co2::density(r.T, s.p*(1 - 1e-7))
                  == Approx(s.rhoVapour).epsilon(1e-6));
        }
    }

    // The critical point (Table 34's last row): p(T_c, rho_c) = 7.3773 MPa
    checkPrinted("p(T_c, rho_c) [MPa]", co2::pressure(co2::Tc, co2::rhoc)/1e6,
        "7.3773");
}

TEST_CASE("CO2: density and viscosity at the project's check points",
          "[unit][correlations]")
{
    // 40 C, 10 MPa: rho = 628.61 kg/m^3, mu = 47.8 uPa s; 50 C, 20 MPa:
    // rho = 784.29 kg/m^3 (NIST Chemistry WebBook densities, Span-Wagner;
    // the viscosity from Fenghour et al.; values quoted in the task)
    const co2::State s40 = co2::state(313.15, 10e6);
    checkPrinted("rho(40 C, 10 MPa)", s40.rho, "628.61");
    checkPrinted("mu(40 C, 10 MPa) [uPa s]", s40.mu*1e6, "47.8");
    checkPrinted("rho(50 C, 20 MPa)", co2::state(323.15, 20e6).rho, "784.29");

    // state() is density(), compressibility() and viscosity() together
    CHECK(s40.rho == Approx(co2::density(313.15, 10e6)).epsilon(1e-14));
    CHECK(s40.cf
          == Approx(co2::compressibility(313.15, s40.rho)).epsilon(1e-9));
    CHECK(s40.mu == Approx(co2::viscosity(313.15, s40.rho)).epsilon(1e-14));
}

TEST_CASE("CO2 Fenghour viscosity: the paper's check values",
          "[unit][correlations]")
{
    // Fenghour, Wakeham & Vesovic (1998), values for checking computer
    // programs (as listed in CoolProp's transport validation data):
    // T [K], rho [kg/m^3] -> eta [uPa s]
    struct Row
    {
        double T, rho;
        const char* eta;
    };
    const Row rows[] =
    {
        {220, 2.440, "11.06"},
        {300, 1.773, "15.02"},
        {800, 0.662, "35.09"},
        {220, 1194.86, "269.37"},
        {300, 1029.27, "132.55"},
        {800, 407.828, "48.74"},
    };
    for (const Row& r : rows)
    {
        checkPrinted
        (
            "eta(" + full(r.T) + " K, " + full(r.rho) + " kg/m^3) [uPa s]",
            co2::viscosity(r.T, r.rho)*1e6, r.eta
        );
    }

    // 304 K, 254.320 kg/m^3, next to the critical point: 20.99 uPa s in the
    // table, 20.902 here. The law has no critical enhancement (see
    // CO2Fenghour.hpp); the table entry presumably has. 1 % covers it
    // (CoolProp checks this point at 1 % for the same reason).
    const double eta = co2::viscosity(304, 254.320)*1e6;
    std::printf("CO2 Fenghour at 304 K, 254.320 kg/m^3: %.4f uPa s (table"
                " 20.99, %.2f %%)\n", eta, 100*(eta/20.99 - 1));
    CHECK(eta == Approx(20.99).epsilon(0.01));
}

TEST_CASE("CO2: compressibility against a central difference of density",
          "[unit][correlations]")
{
    // c_f = (1/rho)(drho/dp)_T analytic (from phir_deltadelta) against
    // (ln rho(p + dp) - ln rho(p - dp))/(2 dp), dp = h p. The difference is
    // second order: truncation ~ h^2 (measured 3e-9 .. 5e-7 at h = 1e-4
    // away from T_c), rounding ~1e-12/(2 h p c_f) from the density's
    // convergence (< 1e-8): 1e-6. Near the critical point the isotherm
    // bends sharply (p c_f = 30 at 305 K, 7.5 MPa: d ln rho/d ln p): h =
    // 1e-5 there, truncation 2e-6 (305 K) and 5e-9 (310 K): 1e-5.
    struct Point
    {
        double T, p, h, tol;
    };
    const Point points[] =
    {
        {313.15, 10e6, 1e-4, 1e-6},   // dense supercritical
        {300.0, 2e6, 1e-4, 1e-6},     // gas
        {250.0, 10e6, 1e-4, 1e-6},    // compressed liquid
        {600.0, 50e6, 1e-4, 1e-6},
        {1000.0, 100e6, 1e-4, 1e-6},
        {305.0, 7.5e6, 1e-5, 1e-5},   // near critical
        {310.0, 8e6, 1e-5, 1e-5},
    };
    const auto rhoOf = [](double T, double p) { return co2::density(T, p); };
    for (const Point& q : points)
    {
        const double cf = co2::state(q.T, q.p).cf;
        const double fd =
            finiteDifferenceCompressibility(rhoOf, q.T, q.p, q.h);
        INFO("T = " << q.T << " K, p = " << q.p << " Pa: c_f " << full(cf)
             << ", central difference " << full(fd));
        CHECK(cf == Approx(fd).epsilon(q.tol));
    }

    // Second order at 305 K, where the truncation error dominates: ten
    // times the step, a hundred times the error (ratio within 10 %)
    const double cf = co2::state(305.0, 7.5e6).cf;
    const double e4 = std::abs(
        finiteDifferenceCompressibility(rhoOf, 305.0, 7.5e6, 1e-4)/cf - 1);
    const double e5 = std::abs(
        finiteDifferenceCompressibility(rhoOf, 305.0, 7.5e6, 1e-5)/cf - 1);
    INFO("305 K, 7.5 MPa: error at h = 1e-4 " << e4 << ", at 1e-5 " << e5);
    CHECK(e4/e5 == Approx(100.0).epsilon(0.1));
}

TEST_CASE("CO2: the density solver near the critical point",
          "[unit][correlations]")
{
    // Supercritical states next to the critical point: the isotherm is
    // flat, d ln rho/d ln p = p c_f = 30 at 305 K, 7.5 MPa (5.4 at 310 K,
    // 8 MPa; 1.2 at 313 K, 10 MPa), so a relative pressure error eps moves
    // the density by p c_f eps. The solver converges to the Span-Wagner
    // root to |p(rho) - p| <= 1e-13 p, i.e. rho to ~3e-12; the accuracy of
    // rho is then the equation's own there (no independent table at these
    // states was found; see doc/models/fluidProperties.md).
    for (const auto& Tp : {std::pair<double, double>{305.0, 7.5e6},
                           {310.0, 8e6}, {304.2, 7.4e6}, {304.13, 7.378e6}})
    {
        const double T = Tp.first, p = Tp.second;
        const auto r = co2::spanWagner::solveDensity(T, p);
        INFO("T = " << T << " K, p = " << p << " Pa: rho " << full(r.rho)
             << ", " << r.evaluations << " evaluations");
        REQUIRE(r.ok);
        CHECK(co2::pressure(T, r.rho) == Approx(p).epsilon(1e-12));
        CHECK(r.evaluations <= 40);
        std::printf("CO2 near T_c: T = %g K, p = %g MPa: rho = %.6f kg/m^3,"
                    " p c_f = %.4f, %d evaluations\n", T, p/1e6, r.rho,
                    p*co2::compressibility(T, r.rho), r.evaluations);
    }

    // The supercritical root is unique: rho(p) increases along 305 K
    // through the steep part (7.0-8.0 MPa)
    double previous = 0;
    for (double p = 7.0e6; p <= 8.0e6; p += 0.01e6)
    {
        const double rho = co2::density(305.0, p);
        CHECK(rho > previous);
        previous = rho;
    }

    // Subcritical, next to T_c: the side of the saturation pressure decides
    // the phase, 1e-6 of p_sat either way
    for (const double T : {303.0, 304.0, 304.1, 304.128})
    {
        const auto s = co2::saturation(T);
        const double rhoAbove = co2::density(T, s.p*(1 + 1e-6));
        const double rhoBelow = co2::density(T, s.p*(1 - 1e-6));
        INFO("T = " << T << " K, p_sat = " << full(s.p) << " Pa, rho' "
             << full(s.rhoLiquid) << ", rho'' " << full(s.rhoVapour)
             << ": above " << full(rhoAbove) << ", below " << full(rhoBelow));
        CHECK(rhoAbove >= s.rhoLiquid);
        CHECK(rhoBelow <= s.rhoVapour);
    }
}

TEST_CASE("CO2: the stable phase on both sides of saturation",
          "[unit][correlations]")
{
    // At every T from the triple point to T_c the density 1e-6 of p above
    // p_sat (equation of state) is the liquid's (>= rho'), 1e-6 below the
    // vapour's (<= rho''), and both solve p(rho) = p
    for (double T = 217.0; T < co2::Tc; T += 0.5)
    {
        const auto s = co2::saturation(T);
        for (const double f : {1 + 1e-6, 1 - 1e-6, 1.005, 0.995, 1.02, 0.98})
        {
            const double p = s.p*f;
            if (!co2::inRangeEos(T, p))
            {
                continue;
            }
            const double rho = co2::density(T, p);
            INFO("T = " << T << " K, p = " << full(p) << " Pa (p_sat "
                 << full(s.p) << "): rho " << full(rho));
            if (f > 1)
            {
                CHECK(rho >= s.rhoLiquid);
            }
            else
            {
                CHECK(rho <= s.rhoVapour);
            }
            CHECK(co2::pressure(T, rho) == Approx(p).epsilon(1e-9));
        }
    }
}

TEST_CASE("CO2: out-of-range input is reported, not NaN",
          "[unit][correlations]")
{
    std::string why;

    // 200 K: below the triple point (solid)
    CHECK_FALSE(co2::inRange(200.0, 1e6, &why));
    CHECK_THAT(why, Catch::Contains("T = 200 K") && Catch::Contains("p = ")
               && Catch::Contains("triple point"));
    CHECK_THROWS_AS(co2::state(200.0, 1e6), std::domain_error);
    CHECK_THROWS_WITH(co2::state(200.0, 1e6),
                      Catch::Contains("T = 200 K, p = 1000000 Pa"));
    CHECK_THROWS_AS(co2::density(200.0, 1e6), std::domain_error);

    // Above 1100 K, above 800 MPa, p <= 0, not a number
    CHECK_THROWS_WITH(co2::density(1200.0, 1e6), Catch::Contains("1100 K"));
    CHECK_THROWS_WITH(co2::density(400.0, 900e6), Catch::Contains("800 MPa"));
    CHECK_THROWS_AS(co2::density(400.0, -1.0), std::domain_error);
    CHECK_THROWS_AS(co2::state(std::nan(""), 1e6), std::domain_error);
    CHECK_THROWS_AS(co2::state(300.0, std::nan("")), std::domain_error);

    // Solid: 220 K above the melting pressure (16.7 MPa there)
    CHECK_FALSE(co2::inRange(220.0, 20e6, &why));
    CHECK_THAT(why, Catch::Contains("melting"));
    CHECK_THROWS_AS(co2::density(220.0, 20e6), std::domain_error);

    // 400 MPa: inside the equation of state, outside the viscosity's range
    CHECK(co2::inRangeEos(400.0, 400e6));
    CHECK_FALSE(co2::inRange(400.0, 400e6, &why));
    CHECK_THAT(why, Catch::Contains("Fenghour"));
    CHECK(std::isfinite(co2::density(400.0, 400e6)));
    CHECK_THROWS_AS(co2::state(400.0, 400e6), std::domain_error);
    CHECK_THROWS_AS(co2::state(1050.0, 50e6), std::domain_error);  // >30 MPa

    // Viscosity and pressure by themselves
    CHECK_THROWS_AS(co2::viscosity(150.0, 10.0), std::domain_error);
    CHECK_THROWS_AS(co2::viscosity(300.0, -1.0), std::domain_error);
    CHECK_THROWS_AS(co2::pressure(200.0, 10.0), std::domain_error);

    // The range edges themselves are inside
    CHECK(co2::inRange(co2::Tt + 1e-9, 1e5));
    CHECK(co2::inRange(1100.0, 30e6));
    CHECK(co2::inRange(1000.0, 300e6));
}


// * * * * * * * * * * * * * * * * * Water * * * * * * * * * * * * * * * * //

TEST_CASE("IAPWS-IF97 region 1: verification table (Table 5)",
          "[unit][correlations]")
{
    // IF97 Table 5: T [K], p [MPa] -> v [m^3/kg], h, u [kJ/kg], s, cp
    // [kJ/(kg K)], w [m/s], nine significant digits
    struct Row
    {
        double T, p;
        const char *v, *h, *u, *s, *cp, *w;
    };
    const Row rows[] =
    {
        {300, 3, "0.100215168e-2", "0.115331273e3", "0.112324818e3",
            "0.392294792", "0.417301218e1", "0.150773921e4"},
        {300, 80, "0.971180894e-3", "0.184142828e3", "0.106448356e3",
            "0.368563852", "0.401008987e1", "0.163469054e4"},
        {500, 3, "0.120241800e-2", "0.975542239e3", "0.971934985e3",
            "0.258041912e1", "0.465580682e1", "0.124071337e4"},
    };
    for (const Row& r : rows)
    {
        const std::string at =
            "T = " + full(r.T) + " K, p = " + full(r.p) + " MPa";
        const double p = r.p*1e6;
        const water::Properties P = water::properties(r.T, p);
        checkPrinted(at + ", v", P.v, r.v);
        checkPrinted(at + ", h", P.h/1e3, r.h);
        checkPrinted(at + ", u", P.u/1e3, r.u);
        checkPrinted(at + ", s", P.s/1e3, r.s);
        checkPrinted(at + ", cp", P.cp/1e3, r.cp);
        checkPrinted(at + ", w", P.w, r.w);
        checkPrinted(at + ", 1/density", 1.0/water::density(r.T, p), r.v);
        CHECK(water::state(r.T, p).rho
              == Approx(water::density(r.T, p)).epsilon(1e-15));
    }

    // Region 4, IF97 Table 35: p_s(300, 500, 600 K) [MPa]
    checkPrinted("p_s(300 K)", water::saturationPressure(300)/1e6,
        "0.353658941e-2");
    checkPrinted("p_s(500 K)", water::saturationPressure(500)/1e6,
        "0.263889776e1");
    checkPrinted("p_s(600 K)", water::saturationPressure(600)/1e6,
        "0.123443146e2");
}

TEST_CASE("IAPWS 2008 viscosity: verification table (Table 4, mu2 = 1)",
          "[unit][correlations]")
{
    // IAPWS R12-08 Table 4 (computed without the critical enhancement):
    // T [K], rho [kg/m^3] -> mu [uPa s]. The gas and supercritical rows are
    // outside region 1 but inside viscosity(T, rho)'s range.
    struct Row
    {
        double T, rho;
        const char* mu;
    };
    const Row rows[] =
    {
        {298.15, 998, "889.735100"},
        {298.15, 1200, "1437.649467"},
        {373.15, 1000, "307.883622"},
        {433.15, 1, "14.538324"},
        {433.15, 1000, "217.685358"},
        {873.15, 1, "32.619287"},
        {873.15, 100, "35.802262"},
        {873.15, 600, "77.430195"},
        {1173.15, 1, "44.217245"},
        {1173.15, 100, "47.640433"},
        {1173.15, 400, "64.154608"},
    };
    for (const Row& r : rows)
    {
        checkPrinted
        (
            "mu(" + full(r.T) + " K, " + full(r.rho) + " kg/m^3) [uPa s]",
            water::viscosity(r.T, r.rho)*1e6, r.mu
        );
    }

    // state(): mu at the region-1 density
    const water::State s = water::state(298.15, 0.101325e6);
    CHECK(s.mu == Approx(water::viscosity(298.15, s.rho)).epsilon(1e-15));
    // 25 C, 1 atm: the familiar 0.890 mPa s, to those three digits
    CHECK(s.mu*1e3 == Approx(0.890).margin(0.0005));
}

TEST_CASE("water: compressibility against a central difference of density",
          "[unit][correlations]")
{
    // c_f = -(1/p) pi gamma_pipi/gamma_pi against the central difference of
    // ln rho(p), dp = 1e-4 p: truncation ~(dp)^2 (ln rho)''' ~ 1e-12
    // relative for the stiff liquid, rounding ~1e-16/(2e-4 p c_f) ~ 1e-9
    // at 0.1 MPa (p c_f ~ 5e-5): 1e-6
    const auto rhoOf = [](double T, double p)
    {
        return water::density(T, p);
    };
    for (const auto& Tp : {std::pair<double, double>{300.0, 3e6},
                           {300.0, 80e6}, {500.0, 3e6}, {293.15, 0.1e6},
                           {600.0, 20e6}})
    {
        const double cf = water::state(Tp.first, Tp.second).cf;
        const double fd = finiteDifferenceCompressibility(rhoOf, Tp.first,
            Tp.second, 1e-4);
        INFO("T = " << Tp.first << " K, p = " << Tp.second << " Pa: c_f "
             << full(cf) << ", central difference " << full(fd));
        CHECK(cf == Approx(fd).epsilon(1e-6));
    }
}

TEST_CASE("water: out-of-range input is reported, not NaN",
          "[unit][correlations]")
{
    std::string why;

    // 700 K: above region 1
    CHECK_FALSE(water::inRange(700.0, 20e6, &why));
    CHECK_THAT(why, Catch::Contains("T = 700 K") && Catch::Contains("623.15"));
    CHECK_THROWS_AS(water::state(700.0, 20e6), std::domain_error);
    CHECK_THROWS_WITH(water::density(700.0, 20e6),
                      Catch::Contains("T = 700 K, p = 20000000 Pa"));

    // Below the saturation pressure: 100 C at 0.05 MPa (p_s = 0.1014 MPa)
    CHECK_FALSE(water::inRange(373.15, 0.05e6, &why));
    CHECK_THAT(why, Catch::Contains("saturation pressure")
               && Catch::Contains("p = 50000 Pa"));
    CHECK_THROWS_AS(water::state(373.15, 0.05e6), std::domain_error);

    // Below 273.15 K, above 100 MPa, not a number
    CHECK_THROWS_AS(water::state(260.0, 1e6), std::domain_error);
    CHECK_THROWS_AS(water::state(300.0, 150e6), std::domain_error);
    CHECK_THROWS_AS(water::state(std::nan(""), 1e6), std::domain_error);
    CHECK_THROWS_AS(water::state(300.0, std::nan("")), std::domain_error);

    // Viscosity outside its temperature range, non-positive density
    CHECK_THROWS_AS(water::viscosity(1200.0, 100.0), std::domain_error);
    CHECK_THROWS_AS(water::viscosity(300.0, 0.0), std::domain_error);

    // The region's corners are inside
    CHECK(water::inRange(273.15, water::saturationPressure(273.15)));
    CHECK(water::inRange(623.15, 100e6));
    CHECK(water::inRange(623.15, water::saturationPressure(623.15)));
}
