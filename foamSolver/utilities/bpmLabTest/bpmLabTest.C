/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmLabTest

Group
    grpPostProcessingUtilities

Description
    Runs a numerical laboratory test (SPEC 3, Lab tests) on the bonded
    sample of constant/sample.h5 (written by bpmGenerateSample):

    - uniaxialCompression: the sample's zMin/zMax walls are the platens,
      the lateral walls are moved away; UCS, Young modulus E, Poisson
      ratio nu;
    - directTension: grips of the bonded particles near the top and bottom
      faces pulled apart; tensile strength T;
    - brazilian: a disc (axis y) cut from the sample, loaded across a
      diameter between two platens; sigma_t = 2F/(pi D t);
    - triaxial: for each confining stress sigma_3 of confiningStresses, the
      six box walls servo to sigma_3, then the zMin/zMax walls load while
      the lateral walls hold it; peak sigma_1, E and nu from the deviator,
      and over the series the Mohr-Coulomb (c, phi) and Hoek-Brown (m_i)
      fits (sigma_3 = 0: uniaxial compression).
    Uniaxial and triaxial also give the crack initiation stress sigma_ci
    (the stress when the breaks reach 1 % of those at the peak).

    Servo-free: platens and grips move at a set strain rate. With
    rateCheck the test is repeated at half the rate and the relative change
    of the strength (and of E) is reported: SPEC 3 calls a rate slow enough
    when the strength changes by less than 2 %.

    Procedures and definitions: dem/src/dem/procedures/LabTest.hpp and
    doc/utilities/bpmLabTest.md.

    Output, postProcessing/labTest/<test>/:
    - curve.dat: time, axial strain, lateral strains, force, stress,
      bonds broken (tension, shear), a row every recordStrain;
    - results.dat: strength, E, nu, peak strain, geometry, run figures and,
      with rateCheck, the half-rate results and the changes;
    - curveHalfRate.dat with rateCheck;
    triaxial: the same in triaxial/sigma3_<MPa>MPa/ for each confinement,
    and triaxial/envelope.dat (sigma_3, sigma_1, q, E, nu, sigma_ci/q per
    confinement; c, phi, sigma_ci and m_i of the fits).
    plotLabTest (beside this source) draws them into curve.png.

    A bad entry stops with FATAL IO ERROR naming the file and the keyword;
    a missing or unreadable sample with FATAL ERROR naming the file; in
    both cases before anything is written.

Usage
    \b bpmLabTest [OPTION]

    Options:
      - \par -case \<dir\>
        The case directory
      - \par -test \<name\>
        uniaxialCompression, directTension or brazilian (overrides the
        \c test entry of constant/labTestProperties)
      - \par -rateCheck
        Also run at half the strain rate (overrides \c rateCheck)

    constant/labTestProperties (optional with -test):
    \verbatim
    test            uniaxialCompression;  // | directTension | brazilian
                                          // | triaxial
    sample          "constant/sample.h5"; // relative to the case
    rateCheck       yes;                  // also at strainRate/2

    uniaxialCompressionCoeffs
    {
        strainRate      0.5;            // [1/s]
        maxStrain       0.02;
    }
    \endverbatim
    The coefficients: labTestDictionaryReaders.H.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

#include "demDictionaryReaders.H"
#include "labTestDictionaryReaders.H"

#include "dem/procedures/LabTest.hpp"
#include "dem/World.hpp"
#include "dem/io/StateFile.hpp"

#include <cmath>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- One row of the results table: name, value, unit, description
struct resultRow
{
    std::string name;
    scalar value;
    const char* unit;
    std::string description;
};


const char* signConvention(const dem::LabTestType test)
{
    return test == dem::LabTestType::directTension
        ? "extension positive (strains and stress)"
        : "compression positive (strains and stress)";
}


void writeCurve
(
    const fileName& file,
    const fileName& caseDir,
    const dem::LabTestResult& r
)
{
    OFstream os(file);
    os.precision(10);

    os  << "# bpmLabTest " << dem::labTestName(r.test) << " curve, strain"
        << " rate " << r.strainRate << " 1/s" << nl
        << "# case " << caseDir << nl
        << "# " << signConvention(r.test) << "; lateral strains: least-"
        << "squares fit of the bonded particles' displacement" << nl
        << "# stress = force/" << r.area << " m^2"
        << (r.test == dem::LabTestType::brazilian ? " = 2F/(pi D t)" : "")
        << "; broken: bonds since loading began" << nl
        << "# units: s - - - N Pa - - -" << nl
        << "# time\taxialStrain\tlateralStrainX\tlateralStrainY\tforce\t"
        << "stress\tbroken\ttension\tshear" << nl;

    for (const dem::LabTestPoint& q : r.curve)
    {
        os  << q.time << tab << q.axialStrain << tab << q.lateralStrain[0]
            << tab << q.lateralStrain[1] << tab << q.force << tab << q.stress
            << tab << label(q.broken) << tab << label(q.tension) << tab
            << label(q.shear) << nl;
    }
}


//- The rows of one result; suffix names the half-rate run
void appendResults
(
    std::vector<resultRow>& rows,
    const dem::LabTestResult& r,
    const std::string& suffix
)
{
    const bool brazilian = r.test == dem::LabTestType::brazilian;
    const char* name =
        r.test == dem::LabTestType::uniaxialCompression ? "UCS"
      : r.test == dem::LabTestType::triaxial ? "sigma_1"
      : (brazilian ? "sigma_t = 2F/(pi D t)" : "T");

    rows.push_back
    ({
        "strength" + suffix, r.strength, "Pa",
        std::string(name) + ": the peak stress"
    });
    rows.push_back
    ({
        "peakForce" + suffix, r.peakForce, "N",
        "mean platen/grip force at the peak"
    });
    rows.push_back
    ({
        "peakStrain" + suffix, r.peakStrain, "-", "axial strain at the peak"
    });
    if (!brazilian)
    {
        rows.push_back
        ({
            "youngModulus" + suffix, r.youngModulus, "Pa",
            "E: slope of stress vs axial strain, pre-peak rows in the fit"
            " range"
        });
        rows.push_back
        ({
            "poissonRatio" + suffix, r.poissonRatio, "-",
            "nu: -slope of mean lateral vs axial strain, same rows"
        });
        rows.push_back
        ({
            "fitPoints" + suffix, scalar(r.fitPoints), "-",
            "curve rows in the fit"
        });
        rows.push_back
        ({
            "fitR2" + suffix, r.fitR2, "-", "R^2 of the E line"
        });
    }
    if
    (
        r.test == dem::LabTestType::uniaxialCompression
     || r.test == dem::LabTestType::triaxial
    )
    {
        const scalar peak = r.strength - r.confiningStress;
        rows.push_back
        ({
            "crackInitiation" + suffix, r.crackInitiation, "Pa",
            "sigma_ci (triaxial: of q): the stress when the breaks reach"
            " 1 % of the peak's"
        });
        rows.push_back
        ({
            "crackInitiationRatio" + suffix, r.crackInitiation/peak, "-",
            "sigma_ci/UCS (triaxial: over the peak q)"
        });
    }
    rows.push_back
    ({
        "strainRate" + suffix, r.strainRate, "1/s",
        "platen/grip closing or opening speed / L0"
    });
    rows.push_back
    ({
        "platenSpeed" + suffix, r.platenSpeed, "m/s", "of each platen/grip"
    });
    rows.push_back
    ({
        "stoppedPostPeak" + suffix,
        scalar(r.stop == dem::LabTestStop::postPeak),
        "-", "1: stress fell below stopFraction of the peak; 0: maxStrain"
    });
    rows.push_back
    ({
        "bondsBroken" + suffix, scalar(r.broken), "-", "during loading"
    });
    rows.push_back
    ({
        "tensionBreaks" + suffix, scalar(r.tension), "-", "during loading"
    });
    rows.push_back
    ({
        "shearBreaks" + suffix, scalar(r.shear), "-", "during loading"
    });
    rows.push_back
    ({
        "releaseSteps" + suffix, scalar(r.relaxSteps), "-",
        "DEM steps of the release before loading"
    });
    rows.push_back
    ({
        "releaseForceRatio" + suffix, r.relaxForceRatio, "-",
        "mean unbalanced/contact force at the end of the release"
    });
    rows.push_back
    ({
        "releaseBroken" + suffix, scalar(r.relaxBroken), "-",
        "bonds broken by the release of the locked-in stress"
    });
    rows.push_back
    ({
        "steps" + suffix, scalar(r.steps), "-", "DEM steps of the loading"
    });
    rows.push_back
    ({
        "timeStep" + suffix, r.timeStep, "s", "DEM time step"
    });
    rows.push_back
    ({
        "wallClock" + suffix, r.seconds, "s", "wall-clock time of the test"
    });
}


void writeResults
(
    const fileName& file,
    const fileName& caseDir,
    const fileName& samplePath,
    const std::vector<resultRow>& rows
)
{
    OFstream os(file);
    os.precision(10);

    os  << "# bpmLabTest results" << nl
        << "# case " << caseDir << nl
        << "# sample " << samplePath << nl
        << "# quantity\tvalue\tunit\tdescription" << nl;

    for (const resultRow& r : rows)
    {
        os  << r.name.c_str() << tab << r.value << tab << r.unit << tab
            << r.description.c_str() << nl;
    }
}


void report(const dem::LabTestResult& r, const char* heading)
{
    const bool brazilian = r.test == dem::LabTestType::brazilian;
    Info<< nl << "Results" << heading << nl
        << "    strength              " << r.strength << " Pa ("
        << (r.test == dem::LabTestType::uniaxialCompression ? "UCS"
          : r.test == dem::LabTestType::triaxial ? "sigma_1"
          : (brazilian ? "sigma_t = 2F/(pi D t)" : "T")) << ")" << nl
        << "    peak force            " << r.peakForce << " N at axial"
        << " strain " << r.peakStrain << nl;
    if (!brazilian)
    {
        Info<< "    Young modulus         " << r.youngModulus << " Pa ("
            << label(r.fitPoints) << " rows, R^2 " << r.fitR2 << ")" << nl
            << "    Poisson ratio         " << r.poissonRatio << nl;
    }
    Info<< "    bonds broken          " << label(r.broken) << " (tension "
        << label(r.tension) << ", shear " << label(r.shear) << ")" << nl
        << "    stopped               "
        << (r.stop == dem::LabTestStop::postPeak ? "after the peak"
          : "at maxStrain") << " after " << label(r.steps) << " steps ("
        << r.duration << " s), " << r.seconds << " s wall clock" << nl;
}

//- postProcessing/labTest/triaxial/<this>/ of one confinement
word confinementDir(const scalar sigma3)
{
    return word("sigma3_" + Foam::name(sigma3/1e6) + "MPa");
}


//- The triaxial series: one row per confinement and the envelopes
void writeEnvelope
(
    const fileName& file,
    const fileName& caseDir,
    const fileName& samplePath,
    const std::vector<dem::LabTestResult>& results,
    const dem::StrengthEnvelope& e
)
{
    OFstream os(file);
    os.precision(10);
    const scalar deg = 180/constant::mathematical::pi;
    os  << "# bpmLabTest triaxial series: peak axial stress sigma_1 against"
        << " the confinement sigma_3 (0: uniaxial compression)" << nl
        << "# case " << caseDir << nl
        << "# sample " << samplePath << nl
        << "# Mohr-Coulomb: sigma_1 = 2 c cos(phi)/(1 - sin(phi)) + sigma_3"
        << " (1 + sin(phi))/(1 - sin(phi)), least squares" << nl
        << "#   cohesion " << e.cohesion << " Pa, frictionAngle "
        << e.frictionAngle*deg << " deg, R2 " << e.r2MohrCoulomb << nl
        << "# Hoek-Brown (s = 1, a = 1/2): (sigma_1 - sigma_3)^2 = sigma_ci^2"
        << " + m_i sigma_ci sigma_3, least squares" << nl
        << "#   sigmaCi " << e.sigmaCi << " Pa, mi " << e.mi << ", R2 "
        << e.r2HoekBrown << nl
        << "# crack initiation: stress (q in triaxial) at 1 % of the peak's"
        << " breaks, over the peak q" << nl
        << "# units: Pa Pa Pa Pa - - - -" << nl
        << "# sigma3\tsigma1\tq\tyoungModulus\tpoissonRatio\t"
        << "crackInitiationRatio\tbondsBroken\tconfineConverged" << nl;
    for (const dem::LabTestResult& r : results)
    {
        const scalar q = r.strength - r.confiningStress;
        os  << r.confiningStress << tab << r.strength << tab << q << tab
            << r.youngModulus << tab << r.poissonRatio << tab
            << r.crackInitiation/q << tab << label(r.broken) << tab
            << label(r.confineConverged) << nl;
    }
}


//- Run one test (with the rate check) and write its curve and results to
//  outDir; returns the result at the strain rate
dem::LabTestResult runAndWrite
(
    const Time& runTime,
    const dem::LabTestType test,
    const dem::World& sample,
    const dem::LabTestParameters& params,
    const bool rateCheck,
    const fileName& outDir,
    const fileName& samplePath
)
{
    const word testName(dem::labTestName(test));
    // ---- the test ----------------------------------------------------------

    const dem::LabTestLog log = [](const std::string& line)
    {
        Info<< "DEM: " << line.c_str() << endl;
    };

    dem::RateCheckResult rc;
    try
    {
        if (rateCheck)
        {
            rc = dem::loadingRateCheck(test, sample, params, log);
        }
        else
        {
            rc.rate = dem::runLabTest(test, sample, params, log);
        }
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Lab test " << testName << " (libdem): " << e.what() << nl
            << "    on " << samplePath << exit(FatalError);
    }

    const dem::LabTestResult& r = rc.rate;
    report(r, rateCheck ? " at the strain rate" : "");
    if (rateCheck)
    {
        report(rc.halfRate, " at half the strain rate");
        Info<< nl << "Rate check: strength change "
            << 100*rc.strengthChange << " %";
        if (test != dem::LabTestType::brazilian)
        {
            Info<< ", E change " << 100*rc.modulusChange << " %";
        }
        Info<< " when the rate is halved: "
            << (rc.slowEnough() ? "slow enough" : "NOT slow enough")
            << " (SPEC 3: < " << 100*rc.tolerance << " %)" << nl;
        if (!rc.slowEnough())
        {
            WarningInFunction
                << "The strength changes by " << 100*rc.strengthChange
                << " % when strainRate " << params.strainRate
                << " is halved: lower strainRate in " << testName
                << "Coeffs" << endl;
        }
    }
    if (!r.relaxConverged)
    {
        WarningInFunction
            << "The release did not reach relaxForceRatio "
            << params.relaxForceRatio << " in relaxMaxSteps "
            << label(params.relaxMaxSteps) << " (reached "
            << r.relaxForceRatio << ")" << endl;
    }
    if (r.stop == dem::LabTestStop::maxStrain && r.broken > 0)
    {
        WarningInFunction
            << "The test reached maxStrain " << params.maxStrain
            << " before the stress fell below " << params.stopFraction
            << " of the peak: the strength may not be the failure peak"
            << endl;
    }

    // ---- output: only now that everything succeeded ------------------------

    std::vector<resultRow> rows;
    rows.push_back
    ({
        "nParticles", scalar(r.nParticles), "-", "particles tested"
    });
    rows.push_back
    ({
        "nBonds", scalar(r.nBonds), "-", "intact bonds when loading began"
    });
    rows.push_back
    ({
        "length", r.length, "m",
        "L0 when loading began: platen gap; direct tension: free length"
        " between the grips"
    });
    rows.push_back
    ({
        "area", r.area, "m^2",
        test == dem::LabTestType::brazilian
          ? "pi D t/2 (stress = force/area = 2F/(pi D t))"
          : "box cross-section (xMax - xMin)(yMax - yMin)"
    });
    if (test == dem::LabTestType::brazilian)
    {
        rows.push_back({"discDiameter", r.discDiameter, "m", "D"});
        rows.push_back({"discThickness", r.discThickness, "m", "t"});
        rows.push_back
        ({
            "nDropped", scalar(r.nDropped), "-",
            "cut particles without a bond in the disc"
        });
    }
    if (test == dem::LabTestType::directTension)
    {
        rows.push_back({"gripDepth", r.gripDepth, "m", "of each grip"});
        rows.push_back
        ({
            "nGripBottom", scalar(r.nGrip[0]), "-", "grip particles"
        });
        rows.push_back({"nGripTop", scalar(r.nGrip[1]), "-", "grip particles"});
    }
    rows.push_back
    ({
        "platenFriction", r.platenFriction, "-", "platen-particle friction"
    });
    if (test != dem::LabTestType::brazilian)
    {
        rows.push_back
        ({
            "fitLow", params.fitLow, "-", "E fit range: from this x peak"
        });
        rows.push_back
        ({
            "fitHigh", params.fitHigh, "-", "E fit range: to this x peak"
        });
    }
    if (test == dem::LabTestType::triaxial)
    {
        rows.push_back
        ({
            "confiningStress", r.confiningStress, "Pa",
            "sigma_3 held by the lateral walls"
        });
        rows.push_back
        ({
            "deviatorStrength", r.deviatorStrength, "Pa",
            "peak q = sigma_1 - sigma_3 (the curve's stress is q)"
        });
        rows.push_back
        ({
            "confineSteps", scalar(r.confineSteps), "-",
            "DEM steps of the servo confinement before loading"
        });
        rows.push_back
        ({
            "confineConverged", scalar(r.confineConverged), "-",
            "1: every wall within confiningTolerance of sigma_3"
        });
    }
    appendResults(rows, r, "");
    if (rateCheck)
    {
        appendResults(rows, rc.halfRate, "HalfRate");
        rows.push_back
        ({
            "strengthChange", rc.strengthChange, "-",
            "|strength(r/2) - strength(r)|/strength(r/2)"
        });
        if (test != dem::LabTestType::brazilian)
        {
            rows.push_back
            ({
                "modulusChange", rc.modulusChange, "-",
                "|E(r/2) - E(r)|/E(r/2)"
            });
        }
        rows.push_back
        ({
            "slowEnough", scalar(rc.slowEnough()), "-",
            "1: strengthChange < 0.02 (SPEC 3)"
        });
    }

    mkDir(outDir);
    writeCurve(outDir/"curve.dat", runTime.globalPath(), r);
    Info<< nl << "Wrote " << runTime.relativePath(outDir/"curve.dat") << nl;
    if (rateCheck)
    {
        writeCurve
        (
            outDir/"curveHalfRate.dat", runTime.globalPath(), rc.halfRate
        );
        Info<< "Wrote "
            << runTime.relativePath(outDir/"curveHalfRate.dat") << nl;
    }
    writeResults(outDir/"results.dat", runTime.globalPath(), samplePath, rows);
    Info<< "Wrote " << runTime.relativePath(outDir/"results.dat") << nl
        << endl;

    return r;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Run a numerical lab test (uniaxialCompression, directTension,"
        " brazilian or a triaxial series) on the bonded sample"
        " constant/sample.h5; curve and results in"
        " postProcessing/labTest/<test>/"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption
    (
        "test",
        "name",
        "uniaxialCompression | directTension | brazilian | triaxial"
        " (overrides 'test' in constant/labTestProperties)"
    );
    argList::addBoolOption
    (
        "rateCheck",
        "also run at half the strain rate and report the change"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    // ---- input: every entry checked before the sample is read ------------

    IOdictionary labTestProperties
    (
        IOobject
        (
            "labTestProperties",
            runTime.constant(),
            runTime,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE
        )
    );
    const bool haveDict = isFile(labTestProperties.objectPath());

    dem::LabTestType test = dem::LabTestType::uniaxialCompression;
    if (args.found("test"))
    {
        const word name(args.get<word>("test"));
        if (!bpm::labTestTypeNames.found(name))
        {
            FatalErrorInFunction
                << "Unknown -test " << name << "; expected one of "
                << flatOutput(bpm::labTestTypeNames.names()) << nl
                << exit(FatalError);
        }
        test = bpm::labTestTypeNames[name];
    }
    else if (haveDict)
    {
        test = bpmCompat::getEnum
        (
            bpm::labTestTypeNames, "test", labTestProperties
        );
    }
    else
    {
        FatalErrorInFunction
            << "No test chosen: give -test "
            << flatOutput(bpm::labTestTypeNames.names()) << " or a 'test'"
            << " entry in " << labTestProperties.objectPath() << nl
            << exit(FatalError);
    }
    const word testName(bpm::labTestTypeNames[test]);

    const dictionary& coeffs =
        labTestProperties.subOrEmptyDict(testName + "Coeffs");
    const dem::LabTestParameters params = bpm::readLabTestParameters(coeffs);

    // The triaxial series' confinements [Pa] (0: uniaxial compression)
    scalarList confiningStresses;
    if (test == dem::LabTestType::triaxial)
    {
        if (!coeffs.found("confiningStresses"))
        {
            FatalIOErrorInFunction(coeffs)
                << "Missing entry 'confiningStresses' in "
                << labTestProperties.objectPath() << " (triaxialCoeffs):"
                << " the confining stresses sigma_3 [Pa], e.g."
                << " (0 5e6 10e6 20e6)" << nl << exit(FatalIOError);
        }
        coeffs.readEntry("confiningStresses", confiningStresses);
        bool ok = !confiningStresses.empty();
        for (const scalar s : confiningStresses)
        {
            ok = ok && s >= 0 && s <= bpm::maxMagnitude;
        }
        if (!ok)
        {
            FatalIOErrorInFunction(coeffs)
                << "Entry 'confiningStresses' " << confiningStresses
                << " in " << labTestProperties.objectPath()
                << ": expected a non-empty list of stresses >= 0 [Pa]"
                << nl << exit(FatalIOError);
        }
    }

    const bool rateCheck =
        args.found("rateCheck")
     || bpm::getSwitchOrDefault(labTestProperties, "rateCheck", false);

    fileName samplePath
    (
        labTestProperties.getOrDefault<fileName>
        (
            "sample",
            fileName("constant/sample.h5")
        )
    );
    samplePath.expand();
    if (!samplePath.isAbsolute())
    {
        samplePath = runTime.globalPath()/samplePath;
    }

    // ---- the sample --------------------------------------------------------

    if (!isFile(samplePath))
    {
        if (labTestProperties.found("sample"))
        {
            FatalIOErrorInFunction(labTestProperties)
                << "Entry 'sample' in " << labTestProperties.objectPath()
                << ": the sample file " << samplePath << " does not exist"
                << " (bpmGenerateSample writes constant/sample.h5)" << nl
                << exit(FatalIOError);
        }
        FatalErrorInFunction
            << "The sample file " << samplePath << " does not exist"
            << " (bpmGenerateSample writes constant/sample.h5)" << nl
            << exit(FatalError);
    }

    dem::World sample
    {
        dem::ContactParameters{},
        dem::BondParameters{},
        dem::IntegrationParameters{}
    };
    try
    {
        dem::io::readState(sample, samplePath);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Cannot read the sample file " << samplePath << nl
            << "    " << e.what() << nl
            << exit(FatalError);
    }

    bpm::checkLabTestGeometry(coeffs, test, params, sample);

    dem::Vec3 lo, hi;
    const bool boxWalls = dem::labTestBox(sample, lo, hi);
    Info<< "Lab test " << testName << " on " << runTime.relativePath(samplePath)
        << nl
        << "    sample: " << label(sample.particles().size()) << " particles, "
        << label(sample.nBonds()) << " bonds, box (" << lo.x << ' ' << lo.y
        << ' ' << lo.z << ") (" << hi.x << ' ' << hi.y << ' ' << hi.z << ")"
        << (boxWalls ? " (walls)" : " (particle extent)") << nl
        << "    strain rate " << params.strainRate << " 1/s, maxStrain "
        << params.maxStrain << ", stop below " << params.stopFraction
        << " x peak, fit range [" << params.fitLow << ", " << params.fitHigh
        << "] x peak" << (rateCheck ? ", with the rate check at half rate"
          : "") << nl << endl;

    const fileName outDir
    (
        runTime.globalPath()/"postProcessing"/"labTest"/testName
    );

    if (test != dem::LabTestType::triaxial)
    {
        runAndWrite(runTime, test, sample, params, rateCheck, outDir, samplePath);
    }
    else
    {
        // One run per confinement (0: uniaxial compression), then the
        // envelopes through the peaks
        std::vector<double> s3, s1;
        std::vector<dem::LabTestResult> results;
        for (const scalar sigma3 : confiningStresses)
        {
            dem::LabTestParameters p = params;
            p.confiningStress = sigma3;
            const dem::LabTestType t = sigma3 > 0
              ? dem::LabTestType::triaxial
              : dem::LabTestType::uniaxialCompression;
            Info<< nl << "Confinement sigma_3 = " << sigma3 << " Pa" << nl;
            results.push_back
            (
                runAndWrite
                (
                    runTime, t, sample, p, rateCheck,
                    outDir/confinementDir(sigma3), samplePath
                )
            );
            s3.push_back(sigma3);
            s1.push_back(results.back().strength);
        }
        const dem::StrengthEnvelope e = dem::fitStrengthEnvelope(s3, s1);
        writeEnvelope
        (
            outDir/"envelope.dat", runTime.globalPath(), samplePath,
            results, e
        );
        Info<< nl << "Strength envelope over " << label(s3.size())
            << " confinements" << nl
            << "    Mohr-Coulomb  c " << e.cohesion << " Pa, phi "
            << e.frictionAngle*180/constant::mathematical::pi << " deg (R^2 "
            << e.r2MohrCoulomb << ")" << nl
            << "    Hoek-Brown    sigma_ci " << e.sigmaCi << " Pa, m_i "
            << e.mi << " (R^2 " << e.r2HoekBrown << ")" << nl
            << "Wrote "
            << runTime.relativePath(outDir/"envelope.dat") << nl << endl;
    }

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
