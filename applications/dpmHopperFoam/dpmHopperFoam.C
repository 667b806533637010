/*---------------------------------------------------------------------------*\
Application
    dpmHopperFoam

Description
    Discrete-element (DEM) solver for granular and gas-solid flows on an
    OpenFOAM mesh: hopper filling, settling and discharge.

    The cloud is configured by constant/demProperties (phases and their
    size distributions, contact law, walls, insertion, outlets, monitors;
    see doc/demProperties.md) and gravity by constant/g. Each time step of
    controlDict sub-cycles several DEM steps; gasCoupling selects how the
    gas is coupled (none: granular flow, no fluid solved).

Usage
    dpmHopperFoam [-case dir] [-parallel]

    In parallel (decomposePar, then mpirun -np N dpmHopperFoam -parallel)
    each processor owns the particles in its part of the mesh; see
    doc/parallel.md.
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "uniformDimensionedFields.H"
#include "demCloud.H"
#include "runMonitor.H"
#include "gasCouplingModel.H"
#include "demCaseFunctions.H"
#include "demCheckpoint.H"
#include "sigFpe.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "DEM solver for granular and gas-solid flows (hopper discharge)"
    );
    #include "setRootCase.H"
    #include "createTime.H"

    // Exact restart from the latest complete (or the start time's) checkpoint
    const fileName restartCheckpoint = demCheckpoint::selectStart(runTime);

    Info<< "Create mesh for time = " << runTime.timeName() << nl << endl;
    fvMesh mesh
    (
        IOobject
        (
            fvMesh::defaultRegion, runTime.timeName(), runTime,
            IOobject::MUST_READ
        )
    );

    // Read without floating-point traps: a number that overflows (1e400)
    // is then a reading error naming the entry, not a SIGFPE in the parser
    sigFpe::unset();
    IOdictionary demProperties
    (
        IOobject
        (
            "demProperties", runTime.constant(), mesh,
            IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE
        )
    );
    sigFpe::set();
    // In parallel the master reads the file and sends it: every processor
    // names it by its file (the checks read the file's text)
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
    demCaseFunctions caseFunctions
    (
        mesh, cloud, demProperties, restartCheckpoint
    );
    autoPtr<gasCouplingModel> coupling =
        gasCouplingModel::New(demProperties, mesh, cloud);

    caseFunctions.checkTimeSteps();
    dem::runMonitor monitor(cloud);
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        coupling->setDeltaT(runTime);
        ++runTime;
        const label n0 = cloud.particles().nOwned();
        const label nSteps = coupling->evolve(runTime.value());
        monitor.addSteps(nSteps, (n0 + cloud.particles().nOwned())/2);
        caseFunctions.removeLost(coupling->locatesParticles());

        Info<< "Time = " << runTime.timeName() << ", " << nSteps
            << " DEM steps" << nl;
        monitor.report(Info, runTime.endTime().value());
        caseFunctions.report(Info);

        if (runTime.writeTime())
        {
            caseFunctions.write();
        }
        else
        {
            caseFunctions.checkpointIfDue();
        }
        runTime.write();
        runTime.printExecutionTime(Info);
    }

    Info<< "End: particle-steps per second " << monitor.particleStepsPerSecond()
        << nl << endl;
    return 0;
}
