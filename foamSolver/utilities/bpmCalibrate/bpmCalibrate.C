/*---------------------------------------------------------------------------*\
    bpmFoam: bonded-particle rock fracturing with OpenFOAM and libdem
-------------------------------------------------------------------------------
License
    This file is part of bpmFoam, distributed under GPL-3.0-or-later.

Application
    bpmCalibrate

Group
    grpPreProcessingUtilities

Description
    Calibrates the micro-parameters of a bonded-particle sample (SPEC 3,
    Calibration) to target macro-properties (the paper's Table 1: E 25 GPa,
    nu 0.27, UCS 70 MPa, T 3.2 MPa, density 2600 kg/m3), and writes the
    calibrated micro-parameters as constant/calibratedProperties, a
    dictionary a case includes at the end of its demProperties:

    \verbatim
    #include "calibratedProperties"
    \endverbatim

    Each iteration generates the sample from the case's demProperties with
    the iteration's micro-parameters (dem::generateSample, as
    bpmGenerateSample: same seed, same packing) and runs a uniaxial
    compression test (E, nu, UCS) and a tensile test (directTension or
    brazilian: T) on it in-process with libdem's LabTest, as bpmLabTest
    does. The sample is regenerated rather than re-parameterised because
    the installation of genesis (the locked-in stress) depends on the
    contact modulus: a case that includes calibratedProperties and runs
    bpmGenerateSample and bpmLabTest reproduces the last iteration bit for
    bit. With a \c microcracks dictionary in calibrationProperties
    (bpmMicrocracks' entries) every iteration's sample gets those natural
    microcracks before its lab tests (dem::placeMicrocracks): the sample is
    calibrated microcracked, and a case adds bpmMicrocracks with the same
    entries to reproduce it.

    Knobs (calibrationUpdate.H): Ec and Eb scaled together (E), the
    contact and bond kn/ks (nu), every bond strength scaled by one factor
    (UCS) and one ratio knob (UCS/T, default c/sigma_c = tau_c/sigma_c);
    log-linear secant updates from the previous iterations; stop when every
    target is within its tolerance, or when the ratio knob is at its bound
    with E, nu and UCS within theirs (T then cannot be matched), or after
    maxIterations.

    Output:
    - postProcessing/calibration/iterations.dat: micro-parameters,
      macro-properties and errors of each iteration (plotCalibration,
      beside this source, draws iterations.png);
    - postProcessing/calibration/results.dat: target, achieved, error,
      tolerance of the last iteration;
    - constant/calibratedProperties (the last iteration's parameters).

    A bad entry stops with FATAL IO ERROR naming the file and the keyword,
    before anything is computed or written.

Usage
    \b bpmCalibrate [OPTION]

    Options:
      - \par -case \<dir\>
        The case directory

    constant/calibrationProperties: calibrationProperties.H;
    doc/utilities/bpmCalibrate.md.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"

#include "demProperties.H"
#include "genesisDictionaryReaders.H"
#include "labTestDictionaryReaders.H"
#include "calibrationProperties.H"
#include "calibrationUpdate.H"

#include "dem/procedures/Genesis.hpp"
#include "dem/procedures/LabTest.hpp"
#include "dem/World.hpp"

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The start values the knobs multiply
struct startValues
{
    scalar Ec, Eb;          //!< [Pa]
    scalar rc, rb;          //!< contact, bond kn/ks [-]
    scalar sigma, sigmaCv;  //!< mean sigma_c [Pa], std/mean [-]
    scalar cohesionCv;      //!< std/mean of c [-]
    scalar cohesionRatio;   //!< c/sigma_c when it is not the knob [-]
    scalar momentFactor;    //!< bond beta when it is not the knob [-]
    scalar q;               //!< ratio knob
    scalar density;         //!< particle density [kg/m3]
};


//- The genesis parameters of one iteration
dem::GenesisParameters apply
(
    const dem::GenesisParameters& base,
    const startValues& s0,
    const bpm::calibration::knobs& k,
    const bpm::ratioKnob knob,
    const scalar density
)
{
    dem::GenesisParameters p = base;
    p.contact.modulus = k.sE*s0.Ec;
    p.bond.modulus = k.sE*s0.Eb;
    p.contact.stiffnessRatio = k.r;
    p.bond.stiffnessRatio = k.r*s0.rb/s0.rc;
    p.bond.tensileStrength = k.s*s0.sigma;
    p.bond.momentFactor = s0.momentFactor;
    scalar sigmaCv = s0.sigmaCv;
    scalar cohesionCv = s0.cohesionCv;
    scalar cohesionRatio = s0.cohesionRatio;
    switch (knob)
    {
        case bpm::ratioKnob::cohesionRatio:
            cohesionRatio = k.q;
            break;
        case bpm::ratioKnob::momentFactor:
            p.bond.momentFactor = k.q;
            break;
        case bpm::ratioKnob::strengthCoV:
            sigmaCv = k.q;
            cohesionCv = k.q;
            break;
        case bpm::ratioKnob::none:
            break;
    }
    p.bond.tensileStrengthStd = sigmaCv*p.bond.tensileStrength;
    p.bond.cohesion = cohesionRatio*p.bond.tensileStrength;
    p.bond.cohesionStd = cohesionCv*p.bond.cohesion;
    p.packing.density = density;
    return p;
}


//- One iteration's record
struct iterationRecord
{
    bpm::calibration::knobs k;
    bpm::calibration::properties p;
    dem::GenesisParameters params;
    scalar porosity = 0;
    scalar bulkDensity = 0;
    label nParticles = 0;
    label nBonds = 0;
    label microcracks = 0;      //!< bonds deleted by the microcracks
    scalar microcrackDUI = 0;   //!< their DUI over the sample's cube
    scalar seconds = 0;
    scalar errE = 0, errNu = 0, errUCS = 0, errT = 0, errRho = 0;
};


scalar relErr(const scalar x, const scalar target)
{
    return x/target - 1;
}


void writeIterations
(
    const fileName& file,
    const fileName& caseDir,
    const word& knobName,
    const word& tensileTest,
    const std::vector<iterationRecord>& it
)
{
    OFstream os(file);
    os.precision(10);
    os  << "# bpmCalibrate iterations" << nl
        << "# case " << caseDir << nl
        << "# ratio knob " << knobName << ", T from " << tensileTest << nl
        << "# errors: relative (E, UCS, T, rho: x/target - 1), absolute"
        << " (nu: x - target)" << nl
        << "# units: - Pa Pa - - Pa Pa - kg/m3 Pa - Pa Pa - kg/m3 - - - - -"
        << " - s - -" << nl
        << "# microcracks: bonds deleted by calibrationProperties'"
        << " microcracks (0: none), microcrackDUI their DUI" << nl
        << "# iteration\tEc\tEb\tknksContact\tknksBond\tsigmaC\tcohesion\t"
        << "ratioKnob\tparticleDensity\tE\tnu\tUCS\tT\tUCSoverT\t"
        << "bulkDensity\terrE\terrNu\terrUCS\terrT\terrRho\tporosity\t"
        << "seconds\tmicrocracks\tmicrocrackDUI" << nl;

    for (std::size_t i = 0; i < it.size(); ++i)
    {
        const iterationRecord& r = it[i];
        os  << label(i + 1) << tab << r.params.contact.modulus << tab
            << r.params.bond.modulus << tab
            << r.params.contact.stiffnessRatio << tab
            << r.params.bond.stiffnessRatio << tab
            << r.params.bond.tensileStrength << tab
            << r.params.bond.cohesion << tab << r.k.q << tab
            << r.params.packing.density << tab << r.p.E << tab << r.p.nu
            << tab << r.p.UCS << tab << r.p.T << tab << r.p.UCS/r.p.T << tab
            << r.bulkDensity << tab << r.errE << tab << r.errNu << tab
            << r.errUCS << tab << r.errT << tab << r.errRho << tab
            << r.porosity << tab << r.seconds << tab << r.microcracks << tab
            << r.microcrackDUI << nl;
    }
}


void writeCalibrated
(
    const fileName& file,
    const fileName& caseDir,
    const iterationRecord& r,
    const label iteration,
    const word& status,
    const dictionary* microcracks
)
{
    OFstream os(file);
    const dem::GenesisParameters& p = r.params;

    os  << "// calibratedProperties: written by bpmCalibrate (case "
        << caseDir << ")" << nl
        << "// Iteration " << iteration << " (" << status.c_str() << "):"
        << " E " << r.p.E << " Pa, nu " << r.p.nu << ", UCS " << r.p.UCS
        << " Pa, T " << r.p.T << " Pa, UCS/T " << r.p.UCS/r.p.T
        << ", bulk density " << r.bulkDensity << " kg/m3" << nl
        << "// Include it at the end of constant/demProperties (OpenFOAM"
        << " merges the sub-dictionaries):" << nl
        << "//     #include \"calibratedProperties\"" << nl
        << "// With the same sample entries and seed, bpmGenerateSample and"
        << " bpmLabTest reproduce these values." << nl;
    if (microcracks)
    {
        os  << "// Calibrated with natural microcracks: " << r.microcracks
            << " of " << r.nBonds << " bonds deleted (DUI "
            << r.microcrackDUI << "), by calibrationProperties' microcracks"
            << nl << "// entries; bpmMicrocracks with the same entries in"
            << " constant/microcrackProperties, after" << nl
            << "// bpmGenerateSample, gives the calibrated sample:" << nl;
        for (const entry& e : *microcracks)
        {
            OStringStream es;
            es << e;
            os  << "//     " << es.str().c_str();
        }
    }
    os  << nl;

    // Every digit, so that the case reads back the same doubles
    os.precision(17);
    os  << "sample" << nl << "{" << nl
        << "    density             " << p.packing.density << ";" << nl
        << "    installModulus      " << p.install.modulus << ";" << nl
        << "    installStiffnessRatio " << p.install.stiffnessRatio << ";"
        << nl
        << "}" << nl << nl
        << "contact" << nl << "{" << nl
        << "    modulus             " << p.contact.modulus << ";" << nl
        << "    stiffnessRatio      " << p.contact.stiffnessRatio << ";" << nl
        << "}" << nl << nl
        << "bond" << nl << "{" << nl
        << "    modulus             " << p.bond.modulus << ";" << nl
        << "    stiffnessRatio      " << p.bond.stiffnessRatio << ";" << nl
        << "    tensileStrength     " << p.bond.tensileStrength << ";" << nl
        << "    tensileStrengthStd  " << p.bond.tensileStrengthStd << ";" << nl
        << "    cohesion            " << p.bond.cohesion << ";" << nl
        << "    cohesionStd         " << p.bond.cohesionStd << ";" << nl
        << "    momentFactor        " << p.bond.momentFactor << ";" << nl
        << "}" << nl << nl
        << "// ************************************************************"
        << "************* //" << nl;
}


struct resultRow
{
    const char* name;
    scalar target, achieved, error, tolerance;
    const char* kind;
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Calibrate the micro-parameters of constant/demProperties to the"
        " macro-properties of constant/calibrationProperties (uniaxial"
        " compression and a tensile test per iteration); writes"
        " constant/calibratedProperties and postProcessing/calibration/"
    );
    argList::noParallel();
    argList::noFunctionObjects();

    #include "setRootCase.H"
    #include "createTime.H"

    // ---- input: every entry checked before anything is computed ------------

    const bpm::calibrationProperties calib(runTime);
    bpm::demProperties demProperties(runTime);

    if
    (
        demProperties.contact().stiffness
     != dem::ContactParameters::Stiffness::modulus
    )
    {
        FatalIOErrorInFunction(demProperties.subDict("contact"))
            << "Entry 'stiffness' in dictionary "
            << demProperties.subDict("contact").name() << " is series;"
            << " bpmCalibrate scales the moduli: expected modulus" << nl
            << exit(FatalIOError);
    }

    dem::GenesisParameters base = bpm::readGenesisParameters(demProperties);

    if
    (
        base.bond.model == dem::BondParameters::Model::flatJoint
     && calib.knob == bpm::ratioKnob::momentFactor
    )
    {
        FatalIOErrorInFunction(calib)
            << "Entry 'ratioKnob' momentFactor in " << calib.objectPath()
            << ": the bonds of " << demProperties.objectPath() << " are flat"
            << " joints (bond { model flatJoint; }), which have no moment"
            << " factor; expected cohesionRatio, strengthCoV or none" << nl
            << exit(FatalIOError);
    }

    startValues s0;
    s0.Ec = calib.start("contactModulus", base.contact.modulus);
    s0.Eb = calib.start("bondModulus", base.bond.modulus);
    s0.rc = calib.start("stiffnessRatio", base.contact.stiffnessRatio);
    s0.rb = s0.rc*base.bond.stiffnessRatio/base.contact.stiffnessRatio;
    s0.sigma = calib.start("tensileStrength", base.bond.tensileStrength);
    s0.sigmaCv = base.bond.tensileStrengthStd/base.bond.tensileStrength;
    s0.cohesionCv =
        base.bond.cohesion > 0 ? base.bond.cohesionStd/base.bond.cohesion : 0;
    s0.cohesionRatio = calib.start
    (
        "cohesionRatio", base.bond.cohesion/base.bond.tensileStrength
    );
    s0.momentFactor = calib.start("momentFactor", base.bond.momentFactor);
    switch (calib.knob)
    {
        case bpm::ratioKnob::cohesionRatio:
            s0.q = calib.start("ratio", s0.cohesionRatio);
            s0.cohesionRatio = s0.q;
            break;
        case bpm::ratioKnob::momentFactor:
            s0.q = calib.start("ratio", s0.momentFactor);
            break;
        case bpm::ratioKnob::strengthCoV:
            s0.q = calib.start("ratio", s0.sigmaCv);
            break;
        case bpm::ratioKnob::none:
            s0.q = 1;
            break;
    }
    s0.density = calib.start("density", base.packing.density);

    if
    (
        calib.knob != bpm::ratioKnob::none
     && (s0.q < calib.ratioMin || s0.q > calib.ratioMax)
    )
    {
        bpm::invalidEntry
        (
            calib.subDict("start"), "ratio", s0.q,
            "a start value in [ratioMin, ratioMax]"
        );
    }

    // One packing and installation for every iteration: installed with the
    // start's contact stiffness unless demProperties fixes another, so
    // that only the bonded sample's parameters change between iterations
    // (otherwise each Ec gives a different installation and the strengths
    // scatter by ~10 % from iteration to iteration on 1000 particles)
    if (!(base.install.modulus > 0))
    {
        base.install.modulus = s0.Ec;
    }
    if (!(base.install.stiffnessRatio > 0))
    {
        base.install.stiffnessRatio = s0.rc;
    }

    const word knobName(bpm::ratioKnobNames[calib.knob]);
    const word tensileName(bpm::labTestTypeNames[calib.tensileTest]);

    demProperties.report(Info);
    Info<< nl << "Calibration: targets E " << calib.youngModulus.value
        << " Pa (+- " << 100*calib.youngModulus.tolerance << " %), nu "
        << calib.poissonRatio.value << " (+- "
        << calib.poissonRatio.tolerance << "), UCS " << calib.UCS.value
        << " Pa (+- " << 100*calib.UCS.tolerance << " %), T "
        << calib.tensileStrength.value << " Pa (+- "
        << 100*calib.tensileStrength.tolerance << " %, " << tensileName
        << ")";
    if (calib.density.active)
    {
        Info<< ", bulk density " << calib.density.value << " kg/m3";
    }
    Info<< nl << "    knobs: Ec, Eb x sE; kn/ks (contact, bond); strengths x s;"
        << " ratio knob " << knobName << " in [" << calib.ratioMin << ", "
        << calib.ratioMax << "]" << nl
        << "    installation (every iteration): contact modulus "
        << base.install.modulus << " Pa, kn/ks "
        << base.install.stiffnessRatio << nl
        << "    start: Ec " << s0.Ec << " Pa, Eb " << s0.Eb << " Pa, kn/ks "
        << s0.rc << " (bond " << s0.rb << "), sigma_c " << s0.sigma
        << " Pa, " << knobName << ' ' << s0.q << ", particle density "
        << s0.density << " kg/m3; at most " << calib.maxIterations
        << " iterations" << nl << endl;

    bpm::calibration::properties target;
    target.E = calib.youngModulus.value;
    target.nu = calib.poissonRatio.value;
    target.UCS = calib.UCS.value;
    target.T = calib.tensileStrength.value;

    bpm::calibration::updateSettings settings;
    settings.rMin = calib.stiffnessRatioMin;
    settings.rMax = calib.stiffnessRatioMax;
    settings.qMin = calib.ratioMin;
    settings.qMax = calib.ratioMax;
    settings.fixedRatio = calib.knob == bpm::ratioKnob::none;
    settings.strengthFromT = calib.strengthFromT;
    settings.bDefault = calib.bDefault;
    settings.bMin = calib.bMin;
    settings.bMax = calib.bMax;
    settings.dDefault = calib.dDefault;
    settings.dMin = calib.dMin;
    settings.dMax = calib.dMax;
    settings.nuHold = 0.5*calib.poissonRatio.tolerance;

    const fileName outDir(runTime.globalPath()/"postProcessing"/"calibration");

    // ---- the iterations ----------------------------------------------------

    std::vector<iterationRecord> records;
    std::vector<bpm::calibration::knobs> knobHistory;
    std::vector<bpm::calibration::properties> propHistory;

    bpm::calibration::knobs k;
    k.sE = 1;
    k.r = s0.rc;
    k.s = 1;
    k.q = s0.q;
    scalar density = s0.density;

    word status("maxIterations reached");
    bool converged = false;

    const dem::LabTestLog quiet;

    // Wall-clock seconds of the iterations so far (the progress line)
    scalar iterationSeconds = 0;

    for (label iter = 1; iter <= calib.maxIterations; ++iter)
    {
        const auto t0 = std::chrono::steady_clock::now();
        iterationRecord rec;
        rec.k = k;
        rec.params = apply(base, s0, k, calib.knob, density);

        Info<< "Iteration " << iter << ": Ec " << rec.params.contact.modulus
            << " Pa, Eb " << rec.params.bond.modulus << " Pa, kn/ks "
            << rec.params.contact.stiffnessRatio << " (bond "
            << rec.params.bond.stiffnessRatio << "), sigma_c "
            << rec.params.bond.tensileStrength << " Pa, c "
            << rec.params.bond.cohesion << " Pa, " << knobName << ' '
            << k.q << ", particle density " << rec.params.packing.density
            << nl;

        dem::LabTestResult ucs, ten;
        try
        {
            dem::GenesisReport report;
            dem::World sample = dem::generateSample(rec.params, report);

            // The installation does not depend on the masses (genesis runs
            // it density-scaled at a fixed stiffness), so the porosity of
            // the first sample is every iteration's: the particle density
            // that gives the bulk density target is set once, here
            const scalar rhoFit =
                calib.density.active
              ? calib.density.value/(1 - report.porosity) : density;
            if (iter == 1 && rhoFit != density)
            {
                Info<< "    particle density " << density << " -> " << rhoFit
                    << " kg/m3: bulk density target at porosity "
                    << report.porosity << nl;
                density = rhoFit;
                rec.params.packing.density = density;
                sample = dem::generateSample(rec.params, report);
            }
            rec.porosity = report.porosity;
            rec.nParticles = label(report.nParticles);
            rec.nBonds = label(report.nBonds);

            // The natural microcracks, as bpmMicrocracks places them in
            // the written sample
            if (calib.microcracksActive)
            {
                const bpm::microcrackPlacement m = bpm::placeMicrocracks
                (
                    calib.microcracks, calib.subDict("microcracks"), sample
                );
                rec.microcracks = label(m.report.deleted);
                rec.microcrackDUI = m.dui.dui;
                Info<< "    microcracks: "
                    << bpm::microcrackSummary(m.params).c_str() << ": "
                    << rec.microcracks << " of " << rec.nBonds
                    << " bonds deleted by " << label(m.report.counted)
                    << " ellipsoids, DUI " << rec.microcrackDUI << " (nMax "
                    << calib.microcracks.nMax << ")" << nl;
            }

            if (iter == 1)
            {
                bpm::checkLabTestGeometry
                (
                    calib.subOrEmptyDict
                    (
                        word(bpm::labTestTypeNames
                        [dem::LabTestType::uniaxialCompression]) + "Coeffs"
                    ),
                    dem::LabTestType::uniaxialCompression, calib.uniaxial,
                    sample
                );
                bpm::checkLabTestGeometry
                (
                    calib.subOrEmptyDict(tensileName + "Coeffs"),
                    calib.tensileTest, calib.tension, sample
                );
            }

            ucs = dem::runLabTest
            (
                dem::LabTestType::uniaxialCompression, sample,
                calib.uniaxial, quiet
            );
            ten = dem::runLabTest(calib.tensileTest, sample, calib.tension, quiet);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << "Iteration " << iter << " (libdem): " << e.what() << nl
                << exit(FatalError);
        }

        if (!std::isfinite(ucs.youngModulus) || !std::isfinite(ucs.poissonRatio))
        {
            FatalErrorInFunction
                << "Iteration " << iter << ": no E or nu from the uniaxial"
                << " test (too few curve rows in the fit range: lower"
                << " recordStrain in uniaxialCompressionCoeffs)" << nl
                << exit(FatalError);
        }
        if (ucs.stop != dem::LabTestStop::postPeak)
        {
            WarningInFunction
                << "Iteration " << iter << ": the uniaxial test reached"
                << " maxStrain before failure" << endl;
        }
        if (ten.stop != dem::LabTestStop::postPeak)
        {
            WarningInFunction
                << "Iteration " << iter << ": the " << tensileName
                << " test reached maxStrain before failure" << endl;
        }

        rec.p.E = ucs.youngModulus;
        rec.p.nu = ucs.poissonRatio;
        rec.p.UCS = ucs.strength;
        rec.p.T = ten.strength;
        rec.bulkDensity = rec.params.packing.density*(1 - rec.porosity);
        rec.errE = relErr(rec.p.E, target.E);
        rec.errNu = rec.p.nu - target.nu;
        rec.errUCS = relErr(rec.p.UCS, target.UCS);
        rec.errT = relErr(rec.p.T, target.T);
        rec.errRho =
            calib.density.active
          ? relErr(rec.bulkDensity, calib.density.value) : 0;
        rec.seconds = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
        iterationSeconds += rec.seconds;

        // Progress: this iteration of at most maxIterations, and the time
        // left if every remaining one runs (the mean rate so far)
        Info<< "    progress: iteration " << iter << " of at most "
            << calib.maxIterations << ", " << rec.seconds << " s ("
            << iterationSeconds << " s in all); at most "
            << std::round
               (
                   iterationSeconds/iter*(calib.maxIterations - iter)
               )
            << " s left" << nl;

        Info<< "    sample " << rec.nParticles << " particles, " << rec.nBonds
            << " bonds, porosity " << rec.porosity << nl
            << "    E   " << rec.p.E << " Pa (" << 100*rec.errE << " %)" << nl
            << "    nu  " << rec.p.nu << " (" << rec.errNu << ")" << nl
            << "    UCS " << rec.p.UCS << " Pa (" << 100*rec.errUCS << " %)"
            << nl
            << "    T   " << rec.p.T << " Pa (" << 100*rec.errT << " %), UCS/T "
            << rec.p.UCS/rec.p.T << " (target "
            << target.UCS/target.T << ")" << nl
            << "    bulk density " << rec.bulkDensity << " kg/m3";
        if (calib.density.active)
        {
            Info<< " (" << 100*rec.errRho << " %)";
        }
        Info<< nl << "    bonds broken: uniaxial " << label(ucs.broken)
            << " (tension " << label(ucs.tension) << ", shear "
            << label(ucs.shear) << "), " << tensileName << ' '
            << label(ten.broken) << " (tension " << label(ten.tension)
            << ", shear " << label(ten.shear) << "); " << rec.seconds
            << " s" << endl;

        records.push_back(rec);
        knobHistory.push_back(k);
        propHistory.push_back(rec.p);

        const bool okE = std::abs(rec.errE) <= calib.youngModulus.tolerance;
        const bool okNu = std::abs(rec.errNu) <= calib.poissonRatio.tolerance;
        const bool okUCS = std::abs(rec.errUCS) <= calib.UCS.tolerance;
        const bool okT = std::abs(rec.errT) <= calib.tensileStrength.tolerance;
        const bool okRho =
            !calib.density.active
         || std::abs(rec.errRho) <= calib.density.tolerance;

        if (okE && okNu && okUCS && okT && okRho)
        {
            converged = true;
            status = "converged";
            Info<< "    every target within its tolerance" << nl << endl;
            break;
        }

        if (iter == calib.maxIterations)
        {
            Info<< nl;
            break;
        }

        bpm::calibration::slopes used;
        const bpm::calibration::knobs next = bpm::calibration::update
        (
            knobHistory, propHistory, target, settings, used
        );

        // The ratio knob is held at a bound and the others are matched:
        // further iterations cannot move T
        const bool atBound =
            !settings.fixedRatio
         && next.q == k.q
         && (k.q == settings.qMin || k.q == settings.qMax);
        const bool okStrength = settings.strengthFromT ? okT : okUCS;
        if
        (
            okE && okNu && okStrength && okRho
         && (atBound || settings.fixedRatio)
        )
        {
            const std::string matched =
                settings.strengthFromT ? "E, nu, T matched; " : "E, nu, UCS matched; ";
            const std::string missed =
                settings.strengthFromT ? "UCS not reached" : "T not reached";
            status =
                matched
              + (
                    settings.fixedRatio
                  ? "ratio not calibrated (ratioKnob none)"
                  : "ratio knob at its bound, " + missed
                );
            Info<< "    " << status.c_str() << nl << endl;
            break;
        }

        Info<< "    update: d nu/d ln r " << used.a << ", d ln(UCS/T)/d ln q "
            << used.b << ", d ln(E/sE)/d ln r " << used.c
            << ", d ln(UCS/s)/d ln q " << used.d << nl << endl;

        k = next;
    }

    // ---- output ------------------------------------------------------------

    const iterationRecord& last = records.back();
    const label nIter = label(records.size());

    mkDir(outDir);
    writeIterations
    (
        outDir/"iterations.dat", runTime.globalPath(), knobName, tensileName,
        records
    );

    const std::vector<resultRow> rows
    ({
        {"youngModulus", target.E, last.p.E, last.errE,
            calib.youngModulus.tolerance, "relative"},
        {"poissonRatio", target.nu, last.p.nu, last.errNu,
            calib.poissonRatio.tolerance, "absolute"},
        {"UCS", target.UCS, last.p.UCS, last.errUCS, calib.UCS.tolerance,
            "relative"},
        {"tensileStrength", target.T, last.p.T, last.errT,
            calib.tensileStrength.tolerance, "relative"},
        {"UCSoverT", target.UCS/target.T, last.p.UCS/last.p.T,
            relErr(last.p.UCS/last.p.T, target.UCS/target.T), 0, "relative"},
        {"bulkDensity",
            calib.density.active ? calib.density.value : 0,
            last.bulkDensity, last.errRho,
            calib.density.active ? calib.density.tolerance : 0, "relative"},
    });
    {
        OFstream os(outDir/"results.dat");
        os.precision(10);
        os  << "# bpmCalibrate results: iteration " << nIter << " ("
            << status.c_str() << ")" << nl
            << "# case " << runTime.globalPath() << nl
            << "# iterations " << nIter << "; converged " << label(converged)
            << "; ratio knob " << knobName << " = " << last.k.q
            << "; T from " << tensileName << nl;
        if (calib.microcracksActive)
        {
            os  << "# microcracks " << last.microcracks << " of "
                << last.nBonds << " bonds deleted, DUI " << last.microcrackDUI
                << " (nMax " << calib.microcracks.nMax << ")" << nl;
        }
        os  << "# quantity\ttarget\tachieved\terror\ttolerance\terrorKind"
            << nl;
        for (const resultRow& r : rows)
        {
            os  << r.name << tab << r.target << tab << r.achieved << tab
                << r.error << tab << r.tolerance << tab << r.kind << nl;
        }
    }

    writeCalibrated
    (
        runTime.constantPath()/"calibratedProperties", runTime.globalPath(),
        last, nIter, status,
        calib.microcracksActive ? &calib.subDict("microcracks") : nullptr
    );

    Info<< "Calibration: " << status.c_str() << " after " << nIter
        << " iteration" << (nIter > 1 ? "s" : "") << nl
        << "    quantity          target        achieved      error" << nl;
    for (const resultRow& r : rows)
    {
        if (string(r.name) == "bulkDensity" && !calib.density.active)
        {
            continue;
        }
        Info<< "    " << r.name << tab << r.target << tab << r.achieved << tab
            << (string(r.kind) == "relative" ? 100*r.error : r.error)
            << (string(r.kind) == "relative" ? " %" : "") << nl;
    }
    if (!converged)
    {
        WarningInFunction
            << "Not every target within its tolerance: " << status.c_str()
            << endl;
    }

    Info<< nl << "Wrote " << runTime.relativePath(outDir/"iterations.dat")
        << ", " << runTime.relativePath(outDir/"results.dat") << " and "
        << runTime.relativePath(runTime.constantPath()/"calibratedProperties")
        << nl << endl;

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
