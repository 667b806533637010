/*---------------------------------------------------------------------------*\
Application
    coupledBench

Description
    Timed benchmark of the CFD-DEM coupling (not a pass/fail test): runs a
    coupled case (by default tests/benchmark/coupledBench/case, a bed of
    1e5 glass beads of 1 mm fluidised in a 40 mm column, see its README in
    doc/performance.md) for -warmup untimed and -steps timed fluid steps
    of -nSub DEM steps each, and prints the CPU time per fluid step of
    each part (vansCoupling::cpuTimes, thread CPU time): the DEM sub-steps
    without the gas force, locate (the coupling's, and the solver's check
    for particles outside the mesh, demCaseFunctions::removeLost, which
    takes the coupling's cells), void fraction, interpolation, drag (the
    coefficients and the per-step force), exchange and the fluid solve,
    and their ratios to the DEM time.

    The options override demProperties: -coupling (none, oneWay, twoWay),
    -voidFraction, -interpolation, -drag, -dragUpdate. With gasCoupling
    none only the DEM part is timed (the granular integrator of the same
    bed), and the solver's locate of removeLost.

Usage
    coupledBench [-case dir] [-warmup W] [-steps S] [-nSub N]
        [-coupling word] [-voidFraction word] [-interpolation word]
        [-drag word] [-dragUpdate demStep|fluidStep]
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "uniformDimensionedFields.H"
#include "demCloud.H"
#include "gasCouplingModel.H"
#include "vansCoupling.H"
#include "demCaseFunctions.H"
#include "demCheckpoint.H"
#include "sigFpe.H"

#include <ctime>
#include <iostream>

using namespace Foam;

namespace
{

double threadCpu()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}

//- Overlapping pairs of the neighbour list
label nPairContacts(const dem::demCloud& cloud)
{
    const dem::particleStore& p = cloud.particles();
    const label* pr = cloud.search().pairs();
    label c = 0;
    for (label k = 0; k < cloud.search().nPairs(); ++k)
    {
        const label i = pr[2*k], j = pr[2*k + 1];
        if (mag(p.x()[i] - p.x()[j]) < 0.5*(p.d()[i] + p.d()[j])) ++c;
    }
    return c;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addNote("Timed benchmark of the CFD-DEM coupling");
    argList::addOption("warmup", "W", "untimed fluid steps (default 100)");
    argList::addOption("steps", "S", "timed fluid steps (default 20)");
    argList::addOption("nSub", "N", "DEM steps per fluid step (default 10)");
    argList::addOption("coupling", "word", "gasCoupling: none, oneWay, twoWay");
    argList::addOption("voidFraction", "word", "centre, divided, kernel");
    argList::addOption("interpolation", "word", "cell, cellPoint");
    argList::addOption("drag", "word", "drag law");
    argList::addOption("dragUpdate", "word", "demStep or fluidStep");
    #include "setRootCase.H"
    #include "createTime.H"

    const label warmup = args.getOrDefault<label>("warmup", 100);
    const label steps = args.getOrDefault<label>("steps", 20);
    const label nSub = args.getOrDefault<label>("nSub", 10);
    if (warmup < 0 || steps < 1 || nSub < 1)
    {
        FatalErrorInFunction
            << "need -warmup >= 0, -steps >= 1, -nSub >= 1" << exit(FatalError);
    }

    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion, runTime.timeName(), runTime,
            IOobject::MUST_READ
        )
    );
    sigFpe::unset();
    IOdictionary demProperties
    (
        IOobject
        (
            "demProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    sigFpe::set();
    word coupling = demProperties.getOrDefault<word>("gasCoupling", "none");
    args.readIfPresent("coupling", coupling);
    demProperties.set("gasCoupling", coupling);
    // Only the selected model's coefficients (the others would be unknown
    // entries); a coupled model takes those of the case's twoWay
    const dictionary twoWayCoeffs
    (
        demProperties.subDictOrAdd("twoWayCoeffs")
    );
    for (const word model : {"oneWay", "twoWay"})
    {
        demProperties.remove(model + "Coeffs");
    }
    if (coupling != "none")
    {
        const word coeffs(coupling + "Coeffs");
        demProperties.set(coeffs, twoWayCoeffs);
        dictionary& cd = demProperties.subDict(coeffs);
        word w;
        if (args.readIfPresent("voidFraction", w))
        {
            dictionary vf;
            vf.add("type", w);
            cd.set("voidFraction", vf);
        }
        if (args.readIfPresent("interpolation", w)) cd.set("interpolation", w);
        if (args.readIfPresent("drag", w)) cd.set("drag", w);
        if (args.readIfPresent("dragUpdate", w)) cd.set("dragUpdate", w);
    }
    static_cast<dictionary&>(demProperties).name() =
        runTime.globalPath()/runTime.constant()/"demProperties";
    demCaseFunctions::check(demProperties);
    uniformDimensionedVectorField g
    (
        IOobject("g", runTime.constant(), mesh, IOobject::MUST_READ)
    );

    dem::demCloud cloud
    (
        demProperties, g.value(),
        runTime.globalPath()/runTime.constant()/"triSurface"
    );
    demCaseFunctions caseFunctions(mesh, cloud, demProperties, fileName());
    const double cpuSetup0 = threadCpu();
    autoPtr<gasCouplingModel> model =
        gasCouplingModel::New(demProperties, mesh, cloud);
    const double cpuSetup = threadCpu() - cpuSetup0;
    vansCoupling* vans = dynamic_cast<vansCoupling*>(model.get());

    // nSub DEM steps of the step limit per fluid step
    runTime.setDeltaT(nSub*cloud.stepLimit(), false);
    const label n = cloud.particles().nOwned();
    Info<< "coupledBench: " << n << " particles, " << mesh.nCells()
        << " cells, gasCoupling " << coupling << ", fluid deltaT "
        << runTime.deltaTValue() << " s, " << nSub << " DEM steps of "
        << cloud.stepLimit() << " s; " << warmup << " warm-up and " << steps
        << " timed fluid steps" << nl << endl;

    double cpuTotal = 0;
    double cpuGuard = 0;
    for (label k = 0; k < warmup + steps; ++k)
    {
        if (k == warmup)
        {
            if (vans)
            {
                vans->resetCpuTime();
                vans->profile();
            }
            cpuTotal = threadCpu();
        }
        ++runTime;
        model->evolve(runTime.value());
        const double cpu0 = threadCpu();
        caseFunctions.removeLost(model->locatesParticles());
        if (k >= warmup) cpuGuard += threadCpu() - cpu0;
        Info<< "Time = " << runTime.timeName() << nl;
    }
    cpuTotal = threadCpu() - cpuTotal;

    // Bed state at the end
    const dem::particleStore& p = cloud.particles();
    scalar zMean = 0, speed = 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        zMean += p.x()[i].z();
        speed += mag(p.U()[i]);
    }
    const label nEnd = max(p.nOwned(), 1);
    zMean /= nEnd;
    speed /= nEnd;
    const scalar contactsPer = 2.0*nPairContacts(cloud)/nEnd;
    const scalar pairsPer = scalar(cloud.search().nPairs())/nEnd;

    vansCoupling::cpuTimes ct;
    if (vans)
    {
        ct = vans->cpuTime();
        // The solver's check for particles outside the mesh (demCaseFunctions
        // ::removeLost, with the coupling's cells): counted with the locate
        ct.locate += cpuGuard;
    }
    else
    {
        ct.dem = cpuTotal - cpuGuard;
        ct.locate = cpuGuard;
        ct.fluidSteps = steps;
        ct.demSteps = steps*nSub;
    }
    const scalar perStep = 1e3/max(ct.fluidSteps, label(1));
    const scalar noFluid =
        ct.locate + ct.voidFraction + ct.interpolation + ct.drag + ct.exchange;
    const scalar dem = max(ct.dem, SMALL);
    const label ps = n*ct.demSteps;

    Info<< nl << "coupledBench: per fluid step (CPU ms): DEM "
        << perStep*ct.dem << ", locate " << perStep*ct.locate
        << ", void fraction " << perStep*ct.voidFraction
        << ", interpolation " << perStep*ct.interpolation << ", drag "
        << perStep*ct.drag << ", exchange " << perStep*ct.exchange
        << ", fluid " << perStep*ct.fluid << nl
        << "coupledBench: coupling without the fluid solve "
        << 100*noFluid/dem << " % of the DEM time (target 10 %), with it "
        << 100*(noFluid + ct.fluid)/dem << " % (target 30 %)" << nl
        << "coupledBench: DEM " << ps/dem << " particle-steps per CPU second; "
        << contactsPer << " contacts, " << pairsPer
        << " listed pairs per particle; mean height " << zMean
        << " m, mean speed " << speed << " m/s" << endl;
    if (vans)
    {
        const particleLocator& loc = vans->locator();
        Info<< "coupledBench: last locate: " << loc.nSeedHits()
            << " in the previous cell, " << loc.nWalkHits() << " by a walk, "
            << loc.nTreeSearches() << " tree searches" << endl;
    }

    std::cout
        << "coupledBench-result n=" << n << " nEnd=" << p.nOwned()
        << " cells=" << mesh.nCells() << " coupling=" << coupling
        << " nSub=" << nSub << " warmup=" << warmup << " steps=" << steps
        << " dtFluid=" << runTime.deltaTValue()
        << " setupMs=" << 1e3*cpuSetup
        << " demMs=" << perStep*ct.dem
        << " locateMs=" << perStep*ct.locate
        << " voidFractionMs=" << perStep*ct.voidFraction
        << " interpolationMs=" << perStep*ct.interpolation
        << " dragMs=" << perStep*ct.drag
        << " exchangeMs=" << perStep*ct.exchange
        << " fluidMs=" << perStep*ct.fluid
        << " guardLocateMs=" << 1e3*cpuGuard/steps
        << " totalMs=" << perStep*cpuTotal
        << " couplingNoFluidPercent=" << 100*noFluid/dem
        << " couplingPercent=" << 100*(noFluid + ct.fluid)/dem
        << " demParticleStepsPerCpuSecond=" << ps/dem
        << " contactsPerParticle=" << contactsPer
        << " listedPairsPerParticle=" << pairsPer
        << " meanHeight=" << zMean << " meanSpeed=" << speed
        << std::endl;
    return 0;
}
