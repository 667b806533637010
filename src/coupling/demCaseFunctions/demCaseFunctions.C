#include "demCaseFunctions.H"
#include "meshPatchResolver.H"
#include "cloudReader.H"
#include "clockTime.H"
#include "Time.H"
#include "insertionManager.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "demCheckpoint.H"

Foam::demCaseFunctions::demCaseFunctions
(
    const fvMesh& mesh,
    dem::demCloud& cloud,
    const dictionary& demDict,
    const fileName& restartCheckpoint
)
:
    mesh_(mesh),
    cloud_(cloud),
    outputDict_(demDict.subOrEmptyDict("output")),
    cloudName_(outputDict_.getOrDefault<word>("cloudName", "demCloud")),
    locator_(mesh),
    lagWriter_(locator_, cloudName_),
    vtkWriter_(),
    demDict_(demDict),
    writeCheckpoints_
    (
        demDict.subOrEmptyDict("checkpoint").getOrDefault<bool>("write", true)
    ),
    wallInterval_
    (
        demDict.subOrEmptyDict("checkpoint")
            .getOrDefault<scalar>("checkpointWallInterval", 0)
    ),
    lastCheckpointWall_(mesh.time().elapsedClockTime())
{
    if (outputDict_.getOrDefault<bool>("writeVTK", true))
    {
        vtkWriter_.reset
        (
            new vtkCloudWriter
            (
                mesh.time(), outputDict_, cloud.materials().names()
            )
        );
    }
    cloud_.setTime(mesh.time().value(), 0);
    const Time& runTime = mesh.time();
    // Mesh patches named in demProperties, checked before any DEM step
    const dictionary resolved(meshPatchResolver(mesh).resolve(demDict));
    if (!restartCheckpoint.empty())
    {
        // Exact restart: particles first (the ledger books them), then the
        // functions, then the engine, function and ledger states
        const demCheckpoint::data d = demCheckpoint::read(restartCheckpoint, &cloud_.particles());
        if
        (
            d.demPropertiesHash
         != demCheckpoint::hash(demCheckpoint::toText(demDict))
        )
        {
            WarningInFunction
                << "demProperties changed since checkpoint "
                << restartCheckpoint << " was written: the restart is not "
                << "a continuation of the same run" << endl;
        }
        demCheckpoint::addParticles(d, cloud_);
        cloud_.setTime(d.engine.time, d.engine.step);
        ledger_ = dem::insertionManager::addFunctions
        (
            cloud_, resolved, runTime.path(), runTime.path()/"postProcessing"
        );
        demCheckpoint::restore(d, cloud_, ledger_.get());
        Info<< "Restarted " << d.size() << " particles from checkpoint "
            << restartCheckpoint << " (DEM step " << d.engine.step
            << ", t = " << d.engine.time << " s)" << nl << endl;
        return;
    }
    const bool restarted = readRestart();
    if (!restarted && demDict.found("initialPacking"))
    {
        demCheckpoint::addPacking(demDict.subDict("initialPacking"), cloud_);
    }
    ledger_ = dem::insertionManager::addFunctions
    (
        cloud_, resolved, runTime.path(), runTime.path()/"postProcessing"
    );
    if (restarted)
    {
        readState();
    }
}


void Foam::demCaseFunctions::writeCheckpoint()
{
    clockTime clock;
    const Time& runTime = mesh_.time();
    const fileName file = demCheckpoint::fileFor
    (
        runTime.path()/"checkpoints", runTime.timeName()
    );
    demCheckpoint::write
    (
        file, cloud_, ledger_.get(), demDict_, runTime.value(),
        runTime.timeIndex(), runTime.timeName()
    );
    lastCheckpointWall_ = runTime.elapsedClockTime();
    Info<< "Wrote checkpoint " << file.name() << " ("
        << cloud_.particles().nOwned() << " particles) in "
        << 1e3*clock.timeIncrement() << " ms" << endl;
}


void Foam::demCaseFunctions::checkpointIfDue()
{
    if
    (
        wallInterval_ > 0
     && mesh_.time().elapsedClockTime() - lastCheckpointWall_ >= wallInterval_
    )
    {
        writeCheckpoint();
    }
}



void Foam::demCaseFunctions::readState()
{
    const Time& runTime = mesh_.time();
    const fileName file = runTime.timePath()/"uniform"/"demState";
    if (!isFile(file))
    {
        WarningInFunction
            << "No " << file << ": insertion restarts from its beginning"
            << endl;
        return;
    }
    IOdictionary state
    (
        IOobject
        (
            "demState", runTime.timeName(), "uniform", mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    cloud_.setTime(runTime.value(), state.get<label>("step"));
    const dictionary& walls = state.subDict("walls");
    for (dem::wall& w : cloud_.walls())
    {
        if (walls.found(w.name()))
        {
            w.setDisplacement(walls.get<vector>(w.name()));
        }
    }
    const dictionary& funcs = state.subDict("functions");
    for (dem::cloudFunction& f : cloud_.functions())
    {
        if (funcs.found(f.name()))
        {
            f.readState(funcs.subDict(f.name()));
        }
    }
}


void Foam::demCaseFunctions::writeState() const
{
    // The file too is written at full precision: a restart is exact
    const unsigned prec = IOstream::defaultPrecision(17);
    const Time& runTime = mesh_.time();
    IOdictionary state
    (
        IOobject
        (
            "demState", runTime.timeName(), "uniform", mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    state.add("step", cloud_.stepIndex());
    dictionary walls;
    for (const dem::wall& w : cloud_.walls())
    {
        walls.add(w.name(), w.displacement());
    }
    state.add("walls", walls);
    dictionary funcs;
    for (const dem::cloudFunction& f : cloud_.functions())
    {
        const dictionary fd(f.state());
        if (!fd.empty()) funcs.add(f.name(), fd);
    }
    state.add("functions", funcs);
    mkDir(runTime.timePath()/"uniform");
    state.regIOobject::writeObject
    (
        IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED,
        true
    );
    IOstream::defaultPrecision(prec);
}


bool Foam::demCaseFunctions::readRestart()
{
    if (!cloudReader::found(mesh_, cloudName_))
    {
        return false;
    }
    const cloudReader reader(mesh_, cloudName_);
    dem::particleStore& p = cloud_.particles();
    const label n0 = p.nOwned();
    reader.addTo(p, cloud_.materials());
    cloud_.invalidateLists();
    label* cells = particleLocator::cellField(p).data();
    forAll(reader.cells(), i) cells[n0 + i] = reader.cells()[i];
    Info<< "Read " << reader.size() << " particles of cloud " << cloudName_
        << " at time " << mesh_.time().timeName() << nl << endl;
    return true;
}


void Foam::demCaseFunctions::report(Ostream& os) const
{
    if (!ledger_) return;
    const dem::materialTable& mats = cloud_.materials();
    os  << "    mass [kg] inserted/discharged:";
    for (label ph = 0; ph < mats.nPhases(); ++ph)
    {
        os  << ' ' << mats.name(ph) << ' ' << ledger_->massInserted(ph)
            << '/' << ledger_->massRemoved(ph);
    }
    os  << endl;
}


void Foam::demCaseFunctions::write()
{
    clockTime clock;
    dem::particleStore& p = cloud_.particles();
    const label nOutside = locator_.locate(p);
    const scalar tLocate = clock.timeIncrement();
    lagWriter_.write
    (
        p, labelUList(particleLocator::cellField(p).data(), p.nOwned())
    );
    const scalar tLag = clock.timeIncrement();
    scalar tVtk = 0;
    if (vtkWriter_.valid())
    {
        vtkWriter_->write(p);
        tVtk = clock.timeIncrement();
    }
    writeState();
    if (writeCheckpoints_)
    {
        writeCheckpoint();
    }
    Info<< "Wrote cloud " << cloudName_ << ": " << p.nOwned() << " particles ("
        << nOutside << " outside the mesh); locate " << 1e3*tLocate
        << " ms, lagrangian " << 1e3*tLag << " ms, VTK " << 1e3*tVtk
        << " ms" << endl;
}
