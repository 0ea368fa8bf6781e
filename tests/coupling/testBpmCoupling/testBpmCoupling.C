/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    testBpmCoupling

Description
    Catch2 tests of the coupling layer on a real mesh (the foamUT idea: a
    small driver builds Time and the mesh of a case, then runs the Catch2
    session): tests/cases/coupling runs it.

      - couplingParticles: location is incremental (the previous cell, then
        its neighbours, then the search), keyed by libdem's persistent id,
        and particles outside the mesh get cell -1 and no force;
      - couplingParticles::interpolate: cellPoint reproduces a linear field
        to round-off in cells whose points are interior (volPointInterpolation
        is exact for a linear field there on this uniform mesh; at box edges
        it averages the boundary faces and is not), cell gives the cell
        value exactly; an unknown scheme is a FatalIOError naming the
        keyword;
      - divided against a brute-force location of every lattice point
        (mesh search): the same n (1e-14) and the same shares per cell;
      - divided and centre: the drag coefficient and fluid force reach the
        fluid in shares that sum to 1 per coupled particle, so
        sum_c Ksl V = sum_i beta_i, sum_c Ksl Us V = sum_i beta_i v_i and
        sum_c Fp V = sum_i F_i to round-off (1e-12 relative), and divided
        spreads them over more cells than centre.

Usage
    testBpmCoupling -case <dir> [-- <Catch2 options>]

\*---------------------------------------------------------------------------*/

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "fvCFD.H"
#include "zeroGradientFvPatchFields.H"
#include "calculatedFvPatchFields.H"

#include "couplingParticles.H"
#include "fluidProperties.H"
#include "voidFractionModel.H"
#include "forceModel.H"
#include "momentumExchange.H"
#include "permeabilityModel.H"
#include "demConversions.H"

#include <cstdlib>
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

Foam::fvMesh* meshPtr = nullptr;

// The mesh of tests/cases/coupling: (0 0 0)-(10 10 10) mm, 6 x 5 x 4 cells
const Foam::vector L(0.010, 0.010, 0.010);
const Foam::vector h(0.010/6, 0.010/5, 0.010/4);

// Deterministic pseudo-random numbers in [0, 1)
struct Lcg
{
    std::uint64_t s = 12345;
    double operator()()
    {
        s = s*6364136223846793005ULL + 1442695040888963407ULL;
        return double(s >> 11)/double(1ULL << 53);
    }
};

// nIn particles in the interior cells (no boundary point), radius r, and
// three outside the mesh: one overlapping its x- face, two far away
dem::Particles makeParticles(const int nIn, const double r)
{
    dem::Particles P;
    Lcg rnd;
    auto add = [&P](const dem::Vec3& x, const dem::Vec3& v, double radius)
    {
        P.x.push_back(x);
        P.v.push_back(v);
        P.radius.push_back(radius);
        P.id.push_back(std::int64_t(1000 + P.x.size()));
    };
    for (int i = 0; i < nIn; ++i)
    {
        dem::Vec3 x
        {
            h.x()*(1 + 4*rnd()), h.y()*(1 + 3*rnd()), h.z()*(1 + 2*rnd())
        };
        add(x, {rnd() - 0.5, rnd() - 0.5, rnd() - 0.5}, r*(0.8 + 0.4*rnd()));
    }
    add({-0.3*r, 0.5*L.y(), 0.5*L.z()}, {0, 0, 0}, r);
    add({-0.02, 0.5*L.y(), 0.5*L.z()}, {0, 0, 0}, r);
    add({0.5*L.x(), 0.5*L.y(), 0.03}, {0, 0, 0}, r);
    P.fluidForce.resize(P.x.size(), {0, 0, 0});
    return P;
}

// Linear fields: U = a + B x, p = p0 + g.x
const Foam::vector a(0.1, -0.2, 0.05);
const Foam::tensor B(3, 1, -2, 0.5, -1, 4, 2, 0, 1);
const Foam::scalar p0 = 1e5;
const Foam::vector gp(-2e4, 3e3, 1e4);

Foam::vector Ulin(const Foam::point& x) { return a + (B & x); }
Foam::scalar plin(const Foam::point& x) { return p0 + (gp & x); }

template<class Type, class Fn>
void setLinear
(
    Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>& f,
    Fn fn
)
{
    const Foam::fvMesh& mesh = f.mesh();
    forAll(mesh.C(), celli)
    {
        f.primitiveFieldRef()[celli] = fn(mesh.C()[celli]);
    }
    forAll(f.boundaryField(), patchi)
    {
        auto& pf = f.boundaryFieldRef()[patchi];
        const auto& Cf = mesh.boundary()[patchi].Cf();
        forAll(pf, facei)
        {
            pf[facei] = fn(Cf[facei]);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * //

TEST_CASE("couplingParticles: incremental location, outside", "[unit]")
{
    using namespace Foam;
    const fvMesh& mesh = *meshPtr;

    dem::Particles P = makeParticles(40, 0.4e-3);
    const label n = label(P.size());
    const label nOut = 3;

    bpm::couplingParticles cp(mesh);
    cp.update(dem::couplingView(P));

    REQUIRE(cp.size() == n);
    CHECK(cp.nInside() == n - nOut);
    CHECK(cp.nSearch() == n);
    CHECK(cp.nOutside() == nOut);
    for (label i = 0; i < n; ++i)
    {
        CHECK(cp.cell()[i] == mesh.findCell(cp.x()[i]));
    }
    for (label i = n - nOut; i < n; ++i)
    {
        CHECK(cp.cell()[i] == -1);
    }

    // Same positions, libdem's order reversed (a Morton re-sort): every
    // particle inside found in its previous cell, by id
    dem::Particles Q = P;
    std::reverse(Q.x.begin(), Q.x.end());
    std::reverse(Q.v.begin(), Q.v.end());
    std::reverse(Q.radius.begin(), Q.radius.end());
    std::reverse(Q.id.begin(), Q.id.end());
    cp.update(dem::couplingView(Q));
    CHECK(cp.nHint() == n - nOut);
    CHECK(cp.nNeighbour() == 0);
    CHECK(cp.nSearch() == n + nOut);       // the outside ones again
    CHECK(cp.nOutside() == 2*nOut);

    // Particle 0 moves one cell in +x: found in a neighbour; particle 1
    // leaves the mesh: cell -1, searched, no force
    P.x[0].x += h.x();
    P.x[1] = {0.5*L.x(), -0.004, 0.5*L.z()};
    cp.update(dem::couplingView(P));
    CHECK(cp.nNeighbour() == 1);
    CHECK(cp.nHint() == 2*(n - nOut) - 2);
    CHECK(cp.cell()[0] == mesh.findCell(cp.x()[0]));
    CHECK(cp.cell()[1] == -1);
    CHECK(cp.nOutside() == 3*nOut + 1);

    vectorField F(n, vector(1, 2, 3));
    cp.writeForces(F, dem::couplingView(P));
    CHECK(P.fluidForce[1].x == 0);
    CHECK(P.fluidForce[n - 1].z == 0);
    CHECK(P.fluidForce[0].y == 2);

    // Back inside: found again by the search (no previous cell)
    P.x[1] = {0.5*L.x(), 0.5*L.y(), 0.5*L.z()};
    const label nSearch0 = cp.nSearch();
    cp.update(dem::couplingView(P));
    CHECK(cp.cell()[1] == mesh.findCell(cp.x()[1]));
    CHECK(cp.nSearch() == nSearch0 + nOut + 1);
}


TEST_CASE("couplingParticles::interpolate: cell and cellPoint", "[unit]")
{
    using namespace Foam;
    const fvMesh& mesh = *meshPtr;

    dem::Particles P = makeParticles(60, 0.4e-3);
    bpm::couplingParticles cp(mesh);
    cp.update(dem::couplingView(P));

    volVectorField U
    (
        IOobject("Ulin", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        calculatedFvPatchVectorField::typeName
    );
    setLinear(U, Ulin);
    volScalarField p
    (
        IOobject("plin", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    );
    setLinear(p, plin);

    const vectorField Uc(cp.interpolate(U, "cell"));
    const vectorField Up(cp.interpolate(U, "cellPoint"));
    const scalarField pp(cp.interpolate(p, "cellPoint"));

    // |U| ~ 0.1 m/s, p ~ 1e5 Pa: round-off of sums of a few tet terms
    const scalar tolU = 1e-14;
    const scalar tolP = 1e-9;

    forAll(cp.cell(), i)
    {
        const label c = cp.cell()[i];
        if (c < 0)
        {
            CHECK(mag(Up[i]) == 0);
            continue;
        }
        INFO
        (
            "particle " << i << " at (" << cp.x()[i].x() << ' '
         << cp.x()[i].y() << ' ' << cp.x()[i].z() << ')'
        );
        CHECK(mag(Uc[i] - U[c]) == 0);
        CHECK(mag(Up[i] - Ulin(cp.x()[i])) <= tolU);
        CHECK(mag(pp[i] - plin(cp.x()[i])) <= tolP);
    }

    // And cellPoint is not the cell value (the test is not trivial)
    scalar maxDiff = 0;
    forAll(cp.cell(), i)
    {
        maxDiff = max(maxDiff, mag(Up[i] - Uc[i]));
    }
    CHECK(maxDiff > 1e-3);

    // Valid and invalid keywords
    dictionary dict;
    CHECK(bpm::couplingParticles::interpolationScheme(dict) == "cell");
    dict.add("interpolation", word("cellPoint"));
    CHECK(bpm::couplingParticles::interpolationScheme(dict) == "cellPoint");
    dict.set("interpolation", word("cellPatchConstrained"));
    FatalIOError.throwExceptions();
    bool threw = false;
    try
    {
        bpm::couplingParticles::interpolationScheme(dict);
    }
    catch (const IOerror& err)
    {
        threw = true;
        CHECK(std::string(err.message()).find("interpolation")
           != std::string::npos);
    }
    FatalIOError.dontThrowExceptions();
    CHECK(threw);
}


namespace
{

// One exchange with the models of the dictionary; returns the number of
// cells with a drag coefficient
Foam::label exchangeAndCheck
(
    const Foam::word& voidFraction,
    const Foam::word& interpolation
)
{
    using namespace Foam;
    fvMesh& mesh = *meshPtr;

    dem::Particles P = makeParticles(80, 0.6e-3);
    bpm::couplingParticles cp(mesh);
    cp.update(dem::couplingView(P));

    dictionary dict;
    dict.add("voidFractionModel", voidFraction);
    dict.add("forceModels", wordList({"ErgunWenYu", "pressureGradient"}));
    dict.add("interpolation", interpolation);

    bpm::fluidProperties fluid(mesh);

    volScalarField& n = mesh.lookupObjectRef<volScalarField>("n");
    volVectorField& U = mesh.lookupObjectRef<volVectorField>("U");
    volScalarField& p = mesh.lookupObjectRef<volScalarField>("p");
    setLinear(U, Ulin);
    setLinear(p, plin);

    autoPtr<bpm::voidFractionModel> vf
    (
        bpm::voidFractionModel::New(dict, mesh)
    );
    vf->setVoidFraction(cp, n);

    PtrList<bpm::forceModel> models
    (
        bpm::forceModel::NewList(dict, mesh, fluid)
    );

    vectorField F(cp.size(), Zero);
    scalarField beta(cp.size(), Zero);
    forAll(models, m)
    {
        models[m].addForce(cp, F, beta);
    }

    bpm::momentumExchange exchange(mesh);
    const bpm::particleCellWeights& w = vf->weights();
    exchange.update(cp, w, F, beta);

    // Shares: 1 per coupled particle, none for the others
    REQUIRE(w.size() == cp.size());
    forAll(cp.cell(), i)
    {
        scalar sum = 0;
        for (label k = w.begin(i); k < w.end(i); ++k)
        {
            CHECK(w.weight(k) > 0);
            sum += w.weight(k);
        }
        if (cp.cell()[i] >= 0)
        {
            CHECK(std::abs(sum - 1) <= 1e-14);
        }
        else
        {
            CHECK(w.begin(i) == w.end(i));
            CHECK(mag(F[i]) == 0);
        }
    }

    const scalarField& V = mesh.V();
    const scalar sumKV = gSum(exchange.Ksl().primitiveField()*V);
    const vector sumKUsV =
        gSum(exchange.Ksl().primitiveField()*exchange.Us().primitiveField()*V);
    const vector sumFpV = gSum(exchange.Fp().primitiveField()*V);

    const scalar sumBeta = sum(beta);
    const vector sumBetaV = sum(beta*cp.v());
    const vector sumF = sum(F);

    INFO
    (
        voidFraction << ' ' << interpolation << ": sum Ksl V " << sumKV
     << " sum beta " << sumBeta << "; |sum Fp V - sum F| "
     << mag(sumFpV - sumF)
    );
    CHECK(sumBeta > 0);
    CHECK(mag(sumKV - sumBeta) <= 1e-12*sumBeta);
    CHECK(mag(sumKUsV - sumBetaV) <= 1e-12*sum(beta*mag(cp.v())));
    CHECK(mag(sumFpV - sumF) <= 1e-12*sum(mag(F)));

    Info<< "    " << voidFraction << ", " << interpolation
        << ": sum_c Ksl V - sum_i beta = " << sumKV - sumBeta
        << " (of " << sumBeta << "), |sum_c Fp V - sum_i F| = "
        << mag(sumFpV - sumF) << " (of " << sum(mag(F)) << ")" << endl;

    label nCells = 0;
    for (const scalar K : exchange.Ksl().primitiveField())
    {
        nCells += (K > 0);
    }
    return nCells;
}

} // End anonymous namespace


TEST_CASE("divided and centre: momentum exchange conserves", "[unit]")
{
    using namespace Foam;
    fvMesh& mesh = *meshPtr;

    volScalarField n
    (
        IOobject("n", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    );
    volVectorField U
    (
        IOobject("U", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        calculatedFvPatchVectorField::typeName
    );
    volScalarField p
    (
        IOobject("p", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimPressure, Zero),
        calculatedFvPatchScalarField::typeName
    );

    const label nCentre = exchangeAndCheck("centre", "cell");
    const label nDivided = exchangeAndCheck("divided", "cell");
    exchangeAndCheck("divided", "cellPoint");

    Info<< "    cells with drag: centre " << nCentre << ", divided "
        << nDivided << endl;
    CHECK(nDivided > nCentre);
}


TEST_CASE("divided: n and shares equal a brute-force point assignment", "[unit]")
{
    // The model's shortcuts (a sphere clear of its cell's face planes goes
    // whole to the cell; points by face planes from the previous point's
    // cell) against locating every lattice point with the mesh search
    using namespace Foam;
    fvMesh& mesh = *meshPtr;

    dem::Particles P = makeParticles(80, 0.6e-3);
    bpm::couplingParticles cp(mesh);
    cp.update(dem::couplingView(P));

    volScalarField n
    (
        IOobject("nBrute", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        zeroGradientFvPatchScalarField::typeName
    );

    dictionary dict;
    dict.add("voidFractionModel", word("divided"));
    dictionary coeffs;
    coeffs.add("minVoidFraction", 0.0);
    dict.add("dividedCoeffs", coeffs);
    autoPtr<bpm::voidFractionModel> vf(bpm::voidFractionModel::New(dict, mesh));
    vf->setVoidFraction(cp, n);
    const bpm::particleCellWeights& w = vf->weights();

    // The lattice of the model: k = 4 points per diameter, cell centres of
    // the lattice inside the unit sphere
    const label k = 4;
    DynamicList<vector> offsets;
    for (label i = 0; i < k; ++i)
    {
        for (label j = 0; j < k; ++j)
        {
            for (label l = 0; l < k; ++l)
            {
                const vector c
                (
                    -1 + scalar(2*i + 1)/k,
                    -1 + scalar(2*j + 1)/k,
                    -1 + scalar(2*l + 1)/k
                );
                if (magSqr(c) <= 1)
                {
                    offsets.append(c);
                }
            }
        }
    }
    REQUIRE(offsets.size() == 32);

    scalarField solid(mesh.nCells(), Zero);
    label nShared = 0;
    forAll(cp.cell(), i)
    {
        const scalar r = 0.5*cp.d()[i];
        Map<label> counts;
        label nIn = 0;
        for (const vector& c : offsets)
        {
            const label celli = mesh.findCell(cp.x()[i] + r*c);
            if (celli >= 0)
            {
                solid[celli] += cp.V()[i]/offsets.size();
                ++counts(celli);
                ++nIn;
            }
        }

        if (cp.cell()[i] < 0)
        {
            CHECK(w.begin(i) == w.end(i));
            continue;
        }
        CHECK(w.end(i) - w.begin(i) == counts.size());
        nShared += (counts.size() > 1);
        for (label e = w.begin(i); e < w.end(i); ++e)
        {
            const auto iter = counts.cfind(w.cell(e));
            REQUIRE(iter.found());
            CHECK(std::abs(w.weight(e) - scalar(*iter)/nIn) <= 1e-15);
        }
    }

    scalar worst = 0;
    forAll(solid, celli)
    {
        worst = max
        (
            worst,
            mag((1 - solid[celli]/mesh.V()[celli]) - n[celli])
        );
    }
    Info<< "    divided vs brute force: " << nShared << " of "
        << cp.nInside() << " particles shared between cells, max |n - n_brute| "
        << worst << endl;
    CHECK(nShared > 10);
    // Round-off of the one-term whole-sphere shortcut against 32 terms
    CHECK(worst <= 1e-14);
}


namespace
{

// A permeability model with the same K in every cell, given by its axes
// (rows) and eigenvalues, and a skeleton velocity: for the tests of
// permeabilityModel::rTU and rTUdot
class fixedPermeability
:
    public Foam::bpm::permeabilityModel
{
public:

    fixedPermeability
    (
        const Foam::fvMesh& mesh,
        const Foam::tensor& axes,
        const Foam::vector& kappa,
        const Foam::vector& Us
    )
    :
        permeabilityModel(Foam::dictionary(), mesh)
    {
        using namespace Foam;
        symmTensor K(Zero);
        for (direction i = 0; i < 3; ++i)
        {
            K += kappa.component(i)*sqr(vector(axes.row(i)));
        }
        forAll(KAxes_, c)
        {
            KAxes_[c] = axes;
            KValues_[c] = kappa;
            K_[c] = K;
            Us_[c] = Us;
        }
    }

    void update
    (
        const Foam::bpm::couplingParticles&,
        const Foam::bpm::particleCellWeights&,
        const Foam::bpm::bondNetwork&,
        const Foam::volScalarField&,
        const Foam::volVectorField&,
        const Foam::volScalarField&,
        const Foam::volScalarField&
    ) override
    {}
};

} // End anonymous namespace


TEST_CASE("permeabilityModel: rTU and rTUdot across an oblique crack", "[unit]")
{
    // A crack plane tilted about two axes (normal e0), with the rock's
    // K across it (kappa 1e19 kg/(m^3 s): k_m 1e-25 m^2 at S 1e4, mu 0.1)
    // and the crack's along it (1e3 and 3e3): eigenvalues spanning 1e16.
    // With b = A Us (a skeleton moving at Us, fluid at rest relative to it,
    // no pressure gradient) rTUdot returns Us: the fluid moves with the
    // skeleton, to round-off (the solver's HbyA; its field form
    // rTU & tmp(H + K Us/rho) aliased in OpenFOAM's field product and gave
    // 3e9 m/s: bpmReconstruct.H)
    using namespace Foam;
    const fvMesh& mesh = *meshPtr;

    const scalar c1 = std::cos(0.4), s1 = std::sin(0.4);
    const scalar c2 = std::cos(0.9), s2 = std::sin(0.9);
    const tensor Rz(c1, -s1, 0, s1, c1, 0, 0, 0, 1);
    const tensor Rx(1, 0, 0, 0, c2, -s2, 0, s2, c2);
    const tensor axes = (Rz & Rx).T();      // rows: orthonormal axes
    const vector kappa(1e19, 1e3, 3e3);
    const vector Us(0.01, -0.02, 0.005);
    const scalar A = 2.5, rho = 1000;

    const fixedPermeability model(mesh, axes, kappa, Us);

    const label c = 0;
    const tensor rTU = model.rTU(c, A, rho);

    SECTION("rTU inverts A I + K/rho along the crack and across it")
    {
        // rTU a_i = a_i/lambda_i, to round-off of rTU's largest eigenvalue
        // 1/lambda_min (a stored tensor resolves its eigenvalue 1e-16 only
        // to that: which is why HbyA is formed by rTUdot)
        const scalar lambdaMin = A + cmptMin(kappa)/rho;
        for (direction i = 0; i < 3; ++i)
        {
            const vector ai(axes.row(i));
            const scalar lambda = A + kappa.component(i)/rho;
            CHECK(mag((rTU & ai) - ai/lambda) <= 1e-14/lambdaMin);
        }
    }

    SECTION("rTUdot of a moving skeleton is the skeleton's velocity")
    {
        const vector u = model.rTUdot(c, A, rho, A*Us);
        CHECK(mag(u - Us) <= 1e-12*mag(Us));

        // A relative velocity along the crack, driven by b = lambda_1 w a_1
        // (w m/s along the second axis) on top of the skeleton's
        const vector a1(axes.row(1));
        const scalar lambda1 = A + kappa.component(1)/rho;
        const vector u1 = model.rTUdot(c, A, rho, A*Us + lambda1*0.3*a1);
        CHECK(mag(u1 - Us - 0.3*a1) <= 1e-12);
    }
}


// * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // OpenFOAM's arguments before "--", Catch2's after
    int nFoam = argc;
    for (int i = 1; i < argc; ++i)
    {
        if (std::string(argv[i]) == "--")
        {
            nFoam = i;
            break;
        }
    }

    Foam::argList::noParallel();
    Foam::argList args(nFoam, argv);
    Foam::Time runTime(Foam::Time::controlDictName, args);
    Foam::fvMesh mesh
    (
        Foam::IOobject
        (
            Foam::fvMesh::defaultRegion,
            runTime.timeName(),
            runTime,
            Foam::IOobject::MUST_READ
        )
    );
    meshPtr = &mesh;

    std::vector<char*> catchArgs{argv[0]};
    for (int i = nFoam + 1; i < argc; ++i)
    {
        catchArgs.push_back(argv[i]);
    }

    // End with Catch2's count of failures by std::_Exit, before the
    // OpenFOAM objects are destroyed: argList's ParRunControl calls
    // UPstream::exit(0) on destruction, so a return from main reported
    // success whatever failed
    const int rc =
        Catch::Session().run(int(catchArgs.size()), catchArgs.data());
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(rc);
}


// ************************************************************************* //
