/*---------------------------------------------------------------------------*\
Application
    checkpointBench

Description
    Restart a case from its checkpoint (demCheckpoint::selectStart, as
    dpmHopperFoam does) and write the checkpoint of that time again, with
    no DEM step between: the state written is the state read, on any
    number of processors. Prints the restart and write times (wall clock,
    not a pass/fail test) as "checkpointBench-result ..." lines; the
    rewritten file replaces checkpoints/demState_<time>.h5 of the case.

    Used by tests/parallel/settlingBed (the same state written on 1, 2
    and 4 processors) and to time the collective write (doc/parallel.md).

Usage
    checkpointBench [-repeat N] [-parallel]
\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "fvMesh.H"
#include "clockTime.H"
#include "uniformDimensionedFields.H"
#include "demCloud.H"
#include "demCaseFunctions.H"
#include "demCheckpoint.H"
#include "PstreamReduceOps.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("Restart from the checkpoint and write it again (timed)");
    argList::addOption("repeat", "N", "writes (default 1)");
    #include "setRootCase.H"
    #include "createTime.H"
    const label repeat = args.getOrDefault<label>("repeat", 1);
    if (repeat < 1)
    {
        FatalErrorInFunction << "-repeat must be >= 1" << exit(FatalError);
    }
    const fileName restart = demCheckpoint::selectStart(runTime);
    if (restart.empty())
    {
        FatalErrorInFunction
            << "No checkpoint of the start time in "
            << runTime.globalPath()/"checkpoints" << exit(FatalError);
    }
    fvMesh mesh
    (
        IOobject(fvMesh::defaultRegion, runTime.timeName(), runTime, IOobject::MUST_READ)
    );
    IOdictionary demProperties
    (
        IOobject
        (
            "demProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    static_cast<dictionary&>(demProperties).name() =
        runTime.globalPath()/runTime.constant()/"demProperties";
    uniformDimensionedVectorField g
    (
        IOobject("g", runTime.constant(), mesh, IOobject::MUST_READ)
    );
    dem::demCloud cloud
    (
        demProperties, g.value(),
        runTime.globalPath()/runTime.constant()/"triSurface"
    );
    clockTime clock;
    demCaseFunctions caseFunctions(mesh, cloud, demProperties, restart);
    const scalar tRead = clock.timeIncrement();
    const label n = returnReduce(cloud.particles().nOwned(), sumOp<label>());
    for (label r = 0; r < repeat; ++r)
    {
        returnReduce(label(0), sumOp<label>());
        clock.timeIncrement();
        caseFunctions.writeCheckpoint();
        const scalar tWrite = clock.timeIncrement();
        Info<< "checkpointBench-result np=" << Pstream::nProcs()
            << " n=" << n << " restartSeconds=" << tRead
            << " writeSeconds=" << tWrite << nl;
    }
    Info<< "End" << nl << endl;
    return 0;
}
