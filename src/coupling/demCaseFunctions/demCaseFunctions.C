#include "demCaseFunctions.H"
#include "meshPatchResolver.H"
#include "cloudReader.H"
#include "clockTime.H"
#include "Time.H"
#include "insertionManager.H"
#include "IOdictionary.H"
#include "OSspecific.H"
#include "demCheckpoint.H"
#include "domainGuard.H"
#include "demDictRead.H"
#include "IFstream.H"
#include "volFields.H"
#include "PstreamReduceOps.H"
#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <regex>

namespace
{

//- Top-level entries of demProperties that are case variables: used as
//  $name in its file, or entries of a file it #includes (caseSettings)
Foam::wordList caseVariables(const Foam::dictionary& demDict)
{
    using namespace Foam;
    wordList vars;
    const fileName file(demDict.name());
    std::ifstream in(file);
    if (file.empty() || !in) return vars;
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    for (const entry& e : demDict)
    {
        if (text.find("$" + e.keyword()) != std::string::npos)
        {
            vars.append(e.keyword());
        }
    }
    const std::regex include("#include[ \t]+\"([^\"]+)\"");
    for
    (
        std::sregex_iterator it(text.begin(), text.end(), include), end;
        it != end;
        ++it
    )
    {
        const fileName inc(file.path()/fileName((*it)[1].str()).expand());
        if (!isFile(inc)) continue;
        IFstream is(inc);
        const dictionary d(is);
        for (const entry& e : d) vars.append(e.keyword());
    }
    return vars;
}

//- Every entry of demProperties must be known (or a case variable)
void checkDemProperties(const Foam::dictionary& d)
{
    using namespace Foam;
    wordList known
    ({
        "contactModel", "rollingModel", "timeStep", "collisionTimeRatio",
        "skin", "reorderInterval", "phases", "wallMaterials", "interactions",
        "walls", "injection", "outlets", "monitors", "domain", "output",
        "checkpoint", "initialPacking", "gasCoupling", "particleForces"
    });
    for (const char* model : {"contactModel", "rollingModel", "gasCoupling"})
    {
        word type;
        if (d.readIfPresent(model, type)) known.append(type + "Coeffs");
    }
    dem::checkKeywords(d, known, caseVariables(d));
    const std::pair<const char*, wordList> subs[] =
    {
        {"output", wordList({"cloudName", "writeVTK", "compressionLevel"})},
        {"checkpoint", wordList({"write", "checkpointWallInterval", "keep"})},
        {"initialPacking", wordList({"file", "phases", "offset"})},
        {"domain", wordList({"min", "max"})}
    };
    for (const auto& sub : subs)
    {
        if (d.isDict(sub.first)) dem::checkKeywords(d.subDict(sub.first), sub.second);
    }
}

//- Names defined twice in the top-level block 'block' of a dictionary
//  file (OpenFOAM merges them silently, the later entries winning)
Foam::wordList duplicatesIn(const Foam::fileName& file, const std::string& block)
{
    Foam::wordList dups;
    std::ifstream in(file);
    if (file.empty() || !in) return dups;
    const std::string raw((std::istreambuf_iterator<char>(in)), {});
    // Strip comments, keep strings
    std::string t;
    for (size_t i = 0; i < raw.size(); ++i)
    {
        if (raw[i] == '"')
        {
            const size_t j = raw.find('"', i + 1);
            t += raw.substr(i, j == std::string::npos ? j : j - i + 1);
            if (j == std::string::npos) break;
            i = j;
        }
        else if (raw.compare(i, 2, "//") == 0)
        {
            i = raw.find('\n', i);
            if (i == std::string::npos) break;
            t += '\n';
        }
        else if (raw.compare(i, 2, "/*") == 0)
        {
            i = raw.find("*/", i + 2);
            if (i == std::string::npos) break;
            ++i;
            t += ' ';
        }
        else
        {
            t += raw[i];
        }
    }
    // Keywords at depth 1 inside the top-level block
    Foam::label depth = 0;
    bool inBlock = false, expectKey = true;
    std::string lastWord;
    std::vector<std::string> seen;
    for (size_t i = 0; i < t.size(); ++i)
    {
        const char c = t[i];
        if (c == '{')
        {
            if (depth == 0 && lastWord == block) inBlock = true;
            ++depth;
            expectKey = true;
            lastWord.clear();
        }
        else if (c == '}')
        {
            if (--depth == 0) inBlock = false;
            expectKey = true;
        }
        else if (c == ';')
        {
            expectKey = true;
            lastWord.clear();
        }
        else if (c == '#' && expectKey)
        {
            // A directive (#include ...) ends with its line
            i = t.find('\n', i);
            if (i == std::string::npos) break;
        }
        else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_')
        {
            size_t j = i;
            while
            (
                j < t.size()
             && !std::isspace(static_cast<unsigned char>(t[j]))
             && t[j] != '{' && t[j] != '}' && t[j] != ';'
            )
            {
                ++j;
            }
            const std::string w(t.substr(i, j - i));
            if (expectKey)
            {
                if (inBlock && depth == 1)
                {
                    if (std::find(seen.begin(), seen.end(), w) != seen.end())
                    {
                        dups.append(w);
                    }
                    seen.push_back(w);
                }
                lastWord = w;
                expectKey = false;
            }
            i = j - 1;
        }
        else if (!std::isspace(static_cast<unsigned char>(c)))
        {
            expectKey = false;
        }
    }
    return dups;
}

} // End anonymous namespace


void Foam::demCaseFunctions::check(const dictionary& demDict)
{
    for (const char* block : {"phases", "wallMaterials"})
    {
        const wordList dups(duplicatesIn(demDict.name(), block));
        if (!dups.empty())
        {
            FatalIOErrorInFunction(demDict)
                << "'" << block << "' defines " << dups.first() << " more "
                << "than once (duplicate names: " << dups << "): OpenFOAM "
                << "would merge them, the later entries winning. Give every "
                << "phase and wall material its own name"
                << exit(FatalIOError);
        }
    }
    checkDemProperties(demDict);
}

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
        dem::readScalarInRangeOrDefault
        (
            demDict.subOrEmptyDict("checkpoint"), "checkpointWallInterval",
            0, 0, dem::unbounded
        )
    ),
    lastCheckpointWall_(mesh.time().elapsedClockTime()),
    keep_(0),
    restartFile_(restartCheckpoint),
    complete_()
{
    {
        const dictionary cd(demDict.subOrEmptyDict("checkpoint"));
        const label purge =
            mesh.time().controlDict().getOrDefault<label>("purgeWrite", 0);
        keep_ = label
        (
            dem::readScalarInRangeOrDefault(cd, "keep", max(purge, 0), 0, 1e9)
        );
        if (scalar(keep_) != cd.getOrDefault<scalar>("keep", keep_))
        {
            FatalIOErrorInFunction(cd)
                << "Entry 'keep' must be a whole number of checkpoints, not "
                << cd.get<scalar>("keep") << exit(FatalIOError);
        }
        if (writeCheckpoints_)
        {
            if (Pstream::master())
            {
                demCheckpoint::checkDirectory
                (
                    mesh.time().globalPath()/"checkpoints"
                );
            }
        }
    }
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
    if (Pstream::parRun())
    {
        // Particles belong to the processor of their cell
        domain_.reset(new meshProcessorDomain(locator_));
        cloud_.setDomain(domain_());
    }
    // Mesh patches named in demProperties, checked before any DEM step
    dictionary resolved(meshPatchResolver(mesh).resolve(demDict));
    if (!resolved.found("domain"))
    {
        // The mesh's bounding box, widened by a hair (a particle on the
        // boundary is in), at full precision
        boundBox bb(mesh.bounds());
        const vector tol(vector::uniform(1e-9*mag(bb.span())));
        const unsigned prec = IOstream::defaultPrecision(17);
        dictionary box;
        box.add("min", point(bb.min() - tol));
        box.add("max", point(bb.max() + tol));
        IOstream::defaultPrecision(prec);
        resolved.add("domain", box);
    }
    if (!restartCheckpoint.empty())
    {
        // Exact restart: particles first (the ledger books them), then the
        // functions, then the engine, function and ledger states
        const demCheckpoint::data d = demCheckpoint::readShare(restartCheckpoint, &cloud_.particles());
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
            cloud_, resolved, runTime.globalPath(),
            runTime.globalPath()/"postProcessing"
        );
        demCheckpoint::restore(d, cloud_, ledger_.get());
        guardMesh();
        Info<< "Restarted " << d.nTotal << " particles from checkpoint "
            << restartCheckpoint << " (DEM step " << d.engine.step
            << ", t = " << d.engine.time << " s)" << nl << endl;
        return;
    }
    const bool restarted = readRestart();
    if (!restarted && demDict.found("initialPacking"))
    {
        demCheckpoint::addPacking(demDict.subDict("initialPacking"), cloud_);
    }
    cloud_.syncIds();
    ledger_ = dem::insertionManager::addFunctions
    (
        cloud_, resolved, runTime.globalPath(),
            runTime.globalPath()/"postProcessing"
    );
    guardMesh();
    if (restarted)
    {
        readState();
    }
}


void Foam::demCaseFunctions::guardMesh()
{
    if (dem::domainGuard* guard = dem::domainGuard::find(cloud_))
    {
        guard->setInsideTest
        (
            [this](const point& x) { return mesh_.findCell(x) >= 0; }
        );
    }
}


void Foam::demCaseFunctions::writeCheckpoint()
{
    clockTime clock;
    const Time& runTime = mesh_.time();
    const fileName file = demCheckpoint::fileFor
    (
        runTime.globalPath()/"checkpoints", runTime.timeName()
    );
    ledger_->sync();
    demCheckpoint::write
    (
        file, cloud_, ledger_.get(), demDict_, runTime.value(),
        runTime.timeIndex(), runTime.timeName()
    );
    lastCheckpointWall_ = runTime.elapsedClockTime();
    complete_.insert(file);
    Info<< "Wrote checkpoint " << file.name() << " ("
        << returnReduce(cloud_.particles().nOwned(), sumOp<label>())
        << " particles) in " << 1e3*clock.timeIncrement() << " ms" << endl;
    if (!Pstream::master()) return;
    const std::vector<fileName> deleted = demCheckpoint::purge
    (
        file.path(), keep_, runTime.value(), restartFile_, complete_
    );
    if (!deleted.empty())
    {
        Info<< "    kept the " << keep_ << " latest checkpoints, deleted";
        for (const fileName& f : deleted) Info<< ' ' << f.name();
        Info<< endl;
    }
}


void Foam::demCaseFunctions::writeRequestedCheckpoint()
{
    const word name = cloud_.takeCheckpointRequest();
    if (name.empty()) return;
    clockTime clock;
    const Time& runTime = mesh_.time();
    const fileName file =
        runTime.globalPath()/"checkpoints"/(name + "_" + runTime.timeName() + ".h5");
    ledger_->sync();
    demCheckpoint::write
    (
        file, cloud_, ledger_.get(), demDict_, runTime.value(),
        runTime.timeIndex(), runTime.timeName()
    );
    Info<< "Wrote checkpoint " << file.name() << " (asked for, kept) in "
        << 1e3*clock.timeIncrement() << " ms" << endl;
}


void Foam::demCaseFunctions::checkpointIfDue()
{
    writeRequestedCheckpoint();
    if
    (
        wallInterval_ > 0
     && mesh_.time().elapsedClockTime() - lastCheckpointWall_ >= wallInterval_
    )
    {
        writeCheckpoint();
    }
}



void Foam::demCaseFunctions::checkTimeSteps()
{
    const Time& runTime = mesh_.time();
    const scalar deltaT = runTime.deltaTValue();
    if (!(deltaT > 0) || !(runTime.endTime().value() > runTime.startTime().value()))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "deltaT " << deltaT << " must be > 0 and endTime "
            << runTime.endTime().value() << " after the start time "
            << runTime.startTime().value() << exit(FatalIOError);
    }
    // The fluid step is the coupling interval, at least one DEM step: a
    // granular run (none) steps the DEM to the end of each fluid step (a
    // longer DEM step would leave fluid steps without a DEM step); a
    // coupled run sub-cycles ceil(deltaT/dtDEM) >= 1 equal steps, which
    // would cut the DEM step below its limit
    const bool coupled =
        demDict_.getOrDefault<word>("gasCoupling", "none") != "none";
    scalar dt = 0;
    if (coupled)
    {
        dt = cloud_.stepLimit();
    }
    else
    {
        // A restarted engine keeps its saved step (exact restart)
        if (!(cloud_.deltaT() > 0)) cloud_.setTimeStep();
        dt = cloud_.deltaT();
    }
    const dictionary& cd = runTime.controlDict();
    if (dt > deltaT*(1 + 1e-9))
    {
        FatalIOErrorInFunction(cd)
            << "The DEM time step " << dt << " s (collision time "
            << cloud_.collisionTime() << " s) is larger than the fluid "
            << "deltaT " << deltaT << " s, the interval the DEM "
            << (coupled ? "sub-cycles in ceil(deltaT/dtDEM) >= 1 steps: "
                          "the DEM step would be cut below its limit."
                        : "sub-cycles to: the DEM would overshoot every "
                          "fluid step.")
            << nl << "    Make deltaT at least " << dt << " s, or check the "
            << "particle sizes, densities and stiffnesses in demProperties"
            << (coupled ? " (or ask for the shorter step: timeStep <= deltaT)"
                        : "")
            << exit(FatalIOError);
    }
    if (coupled && cd.getOrDefault<bool>("adjustTimeStep", false))
    {
        // vansCoupling::setDeltaT keeps the fluid step in [dtDEM, maxDeltaT]
        const scalar maxDeltaT = cd.getOrDefault<scalar>("maxDeltaT", GREAT);
        if (!(cd.getOrDefault<scalar>("maxCo", 0) > 0) || maxDeltaT < dt)
        {
            FatalIOErrorInFunction(cd)
                << "adjustTimeStep: maxCo must be given and positive, and "
                << "maxDeltaT " << maxDeltaT << " s at least the DEM step "
                << dt << " s (the adjusted deltaT stays between them: a "
                << "fluid step is at least one DEM step)" << exit(FatalIOError);
        }
    }
    if (coupled)
    {
        Info<< "DEM step limit " << dt << " s: " << label(std::ceil(deltaT/dt*(1 - 1e-12)))
            << " sub-steps per fluid step of " << deltaT << " s" << nl << endl;
    }
}


void Foam::demCaseFunctions::removeLost(const bool located)
{
    dem::domainGuard* guard = dem::domainGuard::find(cloud_);
    if (!guard) return;
    dem::particleStore& p = cloud_.particles();
    // The cell field follows the particles; outside(i) is evaluated before
    // any particle at index <= i moves
    const label* cells = particleLocator::cellField(p).data();
    label nOutside = 0;
    if (located)
    {
        for (label i = 0; i < p.nOwned(); ++i)
        {
            nOutside += (cells[i] < 0);
        }
    }
    else
    {
        nOutside = locator_.locate(p);
    }
    if (returnReduce(nOutside, sumOp<label>()) == 0) return;
    std::vector<bool> lost(p.nOwned(), false);
    DynamicList<label> outside;
    DynamicList<point> x;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (cells[i] < 0)
        {
            outside.append(i);
            x.append(p.x()[i]);
        }
    }
    if (Pstream::parRun())
    {
        // Outside this processor's mesh is lost only if outside every
        // processor's (else it migrates at the next list build)
        label nAll = 0;
        const labelList own(cloud_.ownersOfLocal(x, nAll));
        forAll(outside, k) lost[outside[k]] = own[k] < 0;
    }
    else
    {
        for (const label i : outside) lost[i] = true;
    }
    guard->removeLost
    (
        cloud_, [&lost](label i) { return bool(lost[i]); }, "the mesh"
    );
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
    WarningInFunction
        << "Restart from the lagrangian cloud of time "
        << mesh_.time().timeName() << ", not from a checkpoint: the "
        << "continuation is not exact (contact histories and forces are "
        << "not in the lagrangian output; the mass ledger starts again "
        << "from the particles present)" << endl;
    return true;
}


void Foam::demCaseFunctions::report(Ostream& os) const
{
    if (!ledger_) return;
    ledger_->sync();
    const dem::materialTable& mats = cloud_.materials();
    os  << "    mass [kg] inserted/discharged:";
    for (label ph = 0; ph < mats.nPhases(); ++ph)
    {
        os  << ' ' << mats.name(ph) << ' ' << ledger_->massInserted(ph)
            << '/' << ledger_->massRemoved(ph);
    }
    os  << endl;
    label nLost = 0;
    scalar mLost = 0;
    for (label ph = 0; ph < mats.nPhases(); ++ph)
    {
        nLost += ledger_->nLost(ph);
        mLost += ledger_->massLost(ph);
    }
    os  << "    particles lost (left the domain away from an outlet): "
        << nLost << " (" << mLost << " kg)" << endl;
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
    writeParticleCount();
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
    writeRequestedCheckpoint();
    Info<< "Wrote cloud " << cloudName_ << ": "
        << returnReduce(p.nOwned(), sumOp<label>()) << " particles ("
        << returnReduce(nOutside, sumOp<label>())
        << " outside the mesh); locate " << 1e3*tLocate
        << " ms, lagrangian " << 1e3*tLag << " ms, VTK " << 1e3*tVtk
        << " ms" << endl;
}


void Foam::demCaseFunctions::writeParticleCount() const
{
    const dem::particleStore& p = cloud_.particles();
    const label* cells = particleLocator::cellField(cloud_.particles()).data();
    volScalarField count
    (
        IOobject
        (
            "particleCount", mesh_.time().timeName(), mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        mesh_,
        dimensionedScalar(dimless, Zero)
    );
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (cells[i] >= 0) count[cells[i]] += 1;
    }
    count.write();
}
