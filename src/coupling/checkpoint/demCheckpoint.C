#include "demCheckpoint.H"
#include "PstreamReduceOps.H"
#include "byteExchange.H"
#include "h5Io.H"
#include "checkpointFile.H"
#include "OStringStream.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include "Time.H"
#include "foamVersion.H"
#include <memory>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>
#include <cerrno>
#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace
{

typedef std::int64_t i64;

static_assert
(
    Foam::demCheckpoint::formatVersion == Foam::checkpointFile::formatVersion,
    "one format version"
);

std::vector<i64> toI64(const std::vector<Foam::label>& v)
{
    return std::vector<i64>(v.begin(), v.end());
}

//- 128-bit fixed-point masses as (high, low) 64-bit words
std::vector<i64> splitExact(const std::vector<Foam::dem::massLedger::exactMass>& m)
{
    std::vector<i64> w(2*m.size());
    for (size_t i = 0; i < m.size(); ++i)
    {
        const unsigned __int128 u = static_cast<unsigned __int128>(m[i]);
        w[2*i] = i64(std::uint64_t(u >> 64));
        w[2*i + 1] = i64(std::uint64_t(u));
    }
    return w;
}

std::vector<Foam::dem::massLedger::exactMass> joinExact(const std::vector<i64>& w)
{
    std::vector<Foam::dem::massLedger::exactMass> m(w.size()/2);
    for (size_t i = 0; i < m.size(); ++i)
    {
        const unsigned __int128 u =
            (static_cast<unsigned __int128>(std::uint64_t(w[2*i])) << 64)
          | std::uint64_t(w[2*i + 1]);
        m[i] = static_cast<Foam::dem::massLedger::exactMass>(u);
    }
    return m;
}


//- Write this processor's n rows of a particle field (keyed by the ids)
void writeField
(
    Foam::h5Io::file& h,
    const std::string& path,
    const Foam::dem::particleFieldBase& f,
    const Foam::label n,
    const std::vector<std::uint64_t>& keys
)
{
    using namespace Foam::dem;
    const int nc = f.nComponents();
    switch (f.info().kind)
    {
        case fieldKind::scalarKind:
        case fieldKind::vectorKind:
            h.writeRows(path, static_cast<const double*>(f.raw()), n, nc, keys, "id", f.info().units);
            break;
        case fieldKind::idKind:
            h.writeRows(path, static_cast<const i64*>(f.raw()), n, nc, keys, "id", f.info().units);
            break;
        case fieldKind::labelKind:
        {
            const Foam::label* l = static_cast<const Foam::label*>(f.raw());
            const std::vector<i64> v(l, l + n*nc);
            h.writeRows(path, v.data(), n, nc, keys, "id", f.info().units);
            break;
        }
    }
}


//- Read this processor's share of a particle field
void readField
(
    const Foam::checkpointFile& c,
    Foam::dem::particleFieldBase& f
)
{
    using namespace Foam::dem;
    const int nc = f.nComponents();
    if (f.info().kind == fieldKind::scalarKind || f.info().kind == fieldKind::vectorKind)
    {
        const std::vector<double> v = c.particleDoubles(f.name(), nc);
        std::copy(v.begin(), v.end(), static_cast<double*>(f.raw()));
    }
    else
    {
        const std::vector<i64> v = c.particleInts(f.name(), nc);
        if (f.info().kind == fieldKind::idKind)
        {
            std::copy(v.begin(), v.end(), static_cast<i64*>(f.raw()));
        }
        else
        {
            std::copy(v.begin(), v.end(), static_cast<Foam::label*>(f.raw()));
        }
    }
}

//- Rows of vectors from doubles
std::vector<Foam::vector> toVectors(const std::vector<double>& d)
{
    std::vector<Foam::vector> v(d.size()/3);
    for (size_t i = 0; i < v.size(); ++i)
    {
        v[i] = Foam::vector(d[3*i], d[3*i + 1], d[3*i + 2]);
    }
    return v;
}

void syncFile(const Foam::fileName& f)
{
    const int fd = ::open(f.c_str(), O_RDONLY);
    if (fd >= 0)
    {
        ::fsync(fd);
        ::close(fd);
    }
}

} // End anonymous namespace


void Foam::demCheckpoint::checkDirectory(const fileName& dir)
{
    if (dir.empty() || isDir(dir)) return;
    if (exists(dir, false, false))
    {
        FatalErrorInFunction
            << "Cannot write checkpoints: " << dir << " exists and is not a "
            << "directory. Move it away, or set checkpoint { write false; } "
            << "in demProperties" << exit(FatalError);
    }
    if (!mkDir(dir))
    {
        FatalErrorInFunction
            << "Cannot create the checkpoint directory " << dir << ": "
            << std::strerror(errno) << exit(FatalError);
    }
}


std::string Foam::demCheckpoint::hash(const std::string& s)
{
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const unsigned char c : s)
    {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
    return buf;
}


std::string Foam::demCheckpoint::toText(const dictionary& d)
{
    OStringStream os;
    os.precision(17);
    d.write(os, false);
    return os.str();
}


Foam::fileName Foam::demCheckpoint::fileFor
(
    const fileName& dir,
    const word& timeName
)
{
    return dir/("demState_" + timeName + ".h5");
}


void Foam::demCheckpoint::write
(
    const fileName& file,
    dem::demCloud& cloud,
    const dem::massLedger* ledger,
    const dictionary& demDict,
    const scalar runTime,
    const label timeIndex,
    const word& timeName
)
{
    cloud.prepareCheckpoint();
    const dem::demCloud::engineState s = cloud.checkpointState();
    const dem::particleStore& p = cloud.particles();
    const dem::materialTable& mats = cloud.materials();
    const label n = p.nOwned();
    // In parallel every processor writes its rows of the one file
    // (collective MPI-IO); the other datasets hold the master's values
    const bool par = Pstream::parRun();
    const label nTotal = returnReduce(n, sumOp<label>());
    dem::particleStore::idType nextId = p.nextId();
    if (par) reduce(nextId, maxOp<dem::particleStore::idType>());

    label pid = label(::getpid());
    if (Pstream::master()) checkDirectory(file.path());
    // The master's process id names the temporary (after the directory)
    Pstream::scatter(pid);
    const fileName tmp(file + ".tmp" + Foam::name(pid));
    {
        h5Io::file h = h5Io::file::create(tmp, par);
        const std::string dictText = toText(demDict);

        // Root attributes (complete last)
        h.attribute("/", "format", std::string(checkpointFile::formatName));
        h.attribute("/", "formatVersion", i64(formatVersion));
        h.attribute
        (
            "/", "program",
            std::string("dpmFoam on OpenFOAM ") + foamVersion::version
          + " (api " + std::to_string(foamVersion::api) + ")"
        );
        h.attribute("/", "units", std::string("SI: m, s, kg, N, N m, rad/s"));
        h.attribute("/", "time", s.time);
        h.attribute("/", "runTime", runTime);
        h.attribute("/", "timeIndex", i64(timeIndex));
        h.attribute("/", "timeName", std::string(timeName));
        h.attribute("/", "step", i64(s.step));
        h.attribute("/", "deltaT", s.deltaT);
        h.attribute("/", "skin", s.skin);
        h.attribute("/", "nBuilds", i64(s.nBuilds));
        h.attribute("/", "displacementBound", s.displacementBound);
        h.attribute("/", "initialised", i64(s.initialised));
        h.attribute("/", "nextId", i64(nextId));
        h.attribute("/", "nParticles", i64(nTotal));
        const vector& g = cloud.g();
        h.attribute("/", "gravity", std::vector<double>{g.x(), g.y(), g.z()});
        h.attribute("/", "demPropertiesHash", hash(dictText));
        h.writeString("/demProperties", dictText);

        // Phase table
        h.createGroup("/phases");
        {
            std::vector<std::string> names;
            std::vector<double> rho;
            for (label ph = 0; ph < mats.nPhases(); ++ph)
            {
                names.push_back(mats.name(ph));
                rho.push_back(mats.density(ph));
            }
            h.writeStrings("/phases/name", names);
            h.write("/phases/density", rho, "kg/m^3");
        }

        // Particles, in store order (in parallel processor by processor):
        // every restart field, checksums keyed by the particle ids
        h.createGroup("/particles");
        {
            const std::vector<std::uint64_t> keys(p.id(), p.id() + n);
            for (const dem::particleFieldBase* f : p.fields(dem::fieldFlag::restart))
            {
                writeField(h, "/particles/" + f->name(), *f, n, keys);
            }
        }

        // Contact histories: rows keyed by the pair's ids, the wall
        // contact's particle id, wall and feature
        h.createGroup("/contacts");
        h.createGroup("/contacts/pair");
        {
            const size_t m = s.pairXi.size();
            const std::vector<std::uint64_t> keys(h5Io::rowKeys(m, {{s.pairIds.data(), 2}}));
            h.writeRows("/contacts/pair/id", s.pairIds.data(), m, 2, keys, "id");
            h.writeRows
            (
                "/contacts/pair/xi", reinterpret_cast<const double*>(s.pairXi.data()),
                m, 3, keys, "id", "m"
            );
            const std::vector<i64> state(toI64(s.pairState));
            h.writeRows("/contacts/pair/state", state.data(), m, 1, keys, "id");
            h.writeRows("/contacts/pair/dv", s.pairDv.data(), m, 1, keys, "id", "m/s");
        }
        h.createGroup("/contacts/wall");
        {
            const size_t m = s.wallXi.size();
            const std::vector<i64> wall(toI64(s.wallIndex)), feature(toI64(s.wallFeature));
            const std::vector<std::uint64_t> keys
            (
                h5Io::rowKeys(m, {{s.wallIds.data(), 1}, {wall.data(), 1}, {feature.data(), 1}})
            );
            const std::string k("id wall feature");
            h.writeRows("/contacts/wall/id", s.wallIds.data(), m, 1, keys, k);
            h.writeRows("/contacts/wall/wall", wall.data(), m, 1, keys, k);
            h.writeRows("/contacts/wall/feature", feature.data(), m, 1, keys, k);
            h.writeRows
            (
                "/contacts/wall/xi", reinterpret_cast<const double*>(s.wallXi.data()),
                m, 3, keys, k, "m"
            );
            const std::vector<i64> state(toI64(s.wallState));
            h.writeRows("/contacts/wall/state", state.data(), m, 1, keys, k);
            h.writeRows("/contacts/wall/dv", s.wallDv.data(), m, 1, keys, k, "m/s");
        }

        // Walls
        h.createGroup("/walls");
        {
            std::vector<std::string> names;
            std::vector<vector> disp;
            for (const dem::wall& w : cloud.walls())
            {
                names.push_back(w.name());
                disp.push_back(w.displacement());
            }
            h.writeStrings("/walls/name", names);
            h.write("/walls/displacement", disp, "m");
        }

        // Functions: state dictionaries as text
        h.createGroup("/functions");
        {
            std::vector<std::string> names;
            for (const dem::cloudFunction& f : cloud.functions())
            {
                names.push_back(f.name());
                h.writeString("/functions/" + f.name(), toText(f.state()));
            }
            h.writeStrings("/functions/names", names);
        }

        // Ledger
        if (ledger)
        {
            h.createGroup("/ledger");
            const label nPh = ledger->nPhases();
            std::vector<i64> nIns(nPh), nRem(nPh);
            std::vector<double> mIns(nPh), mRem(nPh);
            std::vector<dem::massLedger::exactMass> eIns(nPh), eRem(nPh);
            for (label ph = 0; ph < nPh; ++ph)
            {
                nIns[ph] = ledger->nInserted(ph);
                nRem[ph] = ledger->nRemoved(ph);
                mIns[ph] = ledger->massInserted(ph);
                mRem[ph] = ledger->massRemoved(ph);
                eIns[ph] = ledger->exactInserted(ph);
                eRem[ph] = ledger->exactRemoved(ph);
            }
            h.write("/ledger/nInserted", nIns);
            h.write("/ledger/nRemoved", nRem);
            h.write("/ledger/massInserted", mIns, "kg");
            h.write("/ledger/massRemoved", mRem, "kg");
            const std::vector<i64> wi = splitExact(eIns), wr = splitExact(eRem);
            h.write("/ledger/exactInserted", wi.data(), nPh, 2, "2^-100 kg");
            h.write("/ledger/exactRemoved", wr.data(), nPh, 2, "2^-100 kg");
            const std::vector<dem::massLedger::event>& ev = ledger->events();
            std::vector<double> et(ev.size()), ed(ev.size()), em(ev.size());
            std::vector<i64> eid(ev.size()), eph(ev.size());
            for (size_t k = 0; k < ev.size(); ++k)
            {
                et[k] = ev[k].time;
                eid[k] = ev[k].id;
                eph[k] = ev[k].phase;
                ed[k] = ev[k].d;
                em[k] = ev[k].m;
            }
            h.createGroup("/ledger/events");
            h.write("/ledger/events/time", et, "s");
            h.write("/ledger/events/id", eid);
            h.write("/ledger/events/phase", eph);
            h.write("/ledger/events/d", ed, "m");
            h.write("/ledger/events/m", em, "kg");
            std::vector<i64> nLost(nPh);
            std::vector<double> mLost(nPh);
            std::vector<dem::massLedger::exactMass> eLost(nPh);
            for (label ph = 0; ph < nPh; ++ph)
            {
                nLost[ph] = ledger->nLost(ph);
                mLost[ph] = ledger->massLost(ph);
                eLost[ph] = ledger->exactLost(ph);
            }
            h.write("/ledger/nLost", nLost);
            h.write("/ledger/massLost", mLost, "kg");
            const std::vector<i64> wl = splitExact(eLost);
            h.write("/ledger/exactLost", wl.data(), nPh, 2, "2^-100 kg");
        }

        h.attribute("/", "complete", i64(1));
        h.close();
    }
    // Closed on every processor (collective): the master makes it durable
    // and renames it
    bool renamed = true;
    if (Pstream::master())
    {
        syncFile(tmp);
        renamed = std::rename(tmp.c_str(), file.c_str()) == 0;
    }
    Pstream::scatter(renamed);
    if (!renamed)
    {
        FatalErrorInFunction
            << "Cannot rename " << tmp << " to " << file << exit(FatalError);
    }
}


Foam::demCheckpoint::data Foam::demCheckpoint::read
(
    const fileName& file,
    const dem::particleStore* layout
)
{
    return readPart(file, layout, false);
}


Foam::demCheckpoint::data Foam::demCheckpoint::readShare
(
    const fileName& file,
    const dem::particleStore* layout
)
{
    return readPart(file, layout, Pstream::parRun());
}


Foam::demCheckpoint::data Foam::demCheckpoint::readPart
(
    const fileName& file,
    const dem::particleStore* layout,
    const bool collective
)
{
    data c;
    c.file = file;
    c.distributed = collective;
    const checkpointFile cf(file, collective);
    const h5Io::file& h = cf.h5();
    auto bad = [&](const std::string& what)
    {
        FatalErrorInFunction
            << "Checkpoint " << file << ": " << what.c_str() << exit(FatalError);
    };
    dem::demCloud::engineState& e = c.engine;
    e.time = h.attrDouble("/", "time");
    e.step = label(h.attrInt("/", "step"));
    e.deltaT = h.attrDouble("/", "deltaT");
    e.skin = h.attrDouble("/", "skin");
    e.nBuilds = label(h.attrInt("/", "nBuilds"));
    e.displacementBound = h.attrDouble("/", "displacementBound");
    e.initialised = h.attrInt("/", "initialised") != 0;
    c.runTime = h.attrDouble("/", "runTime");
    c.timeIndex = label(h.attrInt("/", "timeIndex"));
    c.timeName = h.attrString("/", "timeName");
    c.nextId = h.attrInt("/", "nextId");
    c.demPropertiesHash = h.attrString("/", "demPropertiesHash");
    c.demProperties = h.readString("/demProperties");

    c.phaseNames = cf.phaseNames();
    c.phaseDensity = cf.phaseDensities();

    // Particles: this processor's share of the rows (all when serial)
    c.nTotal = label(cf.nParticles());
    dem::particleStore& p = c.particles;
    if (layout)
    {
        for (const auto& f : layout->fields())
        {
            if (!p.findField(f->name())) p.addField(f->info());
        }
    }
    const label nMine = label(cf.share().second);
    p.resizeOwned(nMine);
    const dem::particleStore builtIn;
    for (const dem::particleFieldBase* cf2 : p.fields(dem::fieldFlag::restart))
    {
        dem::particleFieldBase& f = *p.findField(cf2->name());
        if (!cf.hasField(f.name()) && !builtIn.findField(f.name()))
        {
            WarningInFunction
                << "Checkpoint " << file << " has no particle field "
                << f.name().c_str() << ": it starts from its default" << endl;
            continue;
        }
        readField(cf, f);
    }
    for (label i = 0; i < nMine; ++i)
    {
        const label ph = p.phase()[i];
        if (ph < 0 || ph >= label(c.phaseNames.size())) bad("bad phase index (corrupt)");
    }
    p.setMassAndInertia(scalarList(c.phaseDensity.begin(), c.phaseDensity.end()));

    // Contact histories: this processor's share of the rows
    {
        const size_t m = h.rows("/contacts/pair/xi");
        const size_t k = h.rows("/contacts/wall/xi");
        if
        (
            h.rows("/contacts/pair/id") != m || h.rows("/contacts/wall/id") != k
         || h.rows("/contacts/wall/wall") != k || h.rows("/contacts/wall/feature") != k
        )
        {
            bad("contact datasets of different lengths (corrupt)");
        }
        const auto sp = h.share(m), sw = h.share(k);
        e.pairIds = h.readIntRows("/contacts/pair/id", 2, sp.first, sp.second);
        e.pairXi = toVectors(h.readDoubleRows("/contacts/pair/xi", 3, sp.first, sp.second));
        e.wallIds = h.readIntRows("/contacts/wall/id", 1, sw.first, sw.second);
        const std::vector<i64> wi = h.readIntRows("/contacts/wall/wall", 1, sw.first, sw.second);
        const std::vector<i64> wf = h.readIntRows("/contacts/wall/feature", 1, sw.first, sw.second);
        e.wallIndex.assign(wi.begin(), wi.end());
        e.wallFeature.assign(wf.begin(), wf.end());
        e.wallXi = toVectors(h.readDoubleRows("/contacts/wall/xi", 3, sw.first, sw.second));
        // The contacts' normal state and owed correction (absent in files
        // of before the contact-phase treatment: in contact, none owed)
        auto state = [&h](const std::string& path, const std::pair<size_t, size_t>& r)
        {
            const std::vector<i64> v =
                h.exists(path) ? h.readIntRows(path, 1, r.first, r.second)
              : std::vector<i64>(r.second, 0);
            return std::vector<label>(v.begin(), v.end());
        };
        auto correction = [&h](const std::string& path, const std::pair<size_t, size_t>& r)
        {
            return h.exists(path)
                ? h.readDoubleRows(path, 1, r.first, r.second)
                : std::vector<double>(r.second, 0.0);
        };
        e.pairState = state("/contacts/pair/state", sp);
        e.pairDv = correction("/contacts/pair/dv", sp);
        e.wallState = state("/contacts/wall/state", sw);
        e.wallDv = correction("/contacts/wall/dv", sw);
        if
        (
            e.pairState.size() != e.pairXi.size() || e.pairDv.size() != e.pairXi.size()
         || e.wallState.size() != e.wallXi.size() || e.wallDv.size() != e.wallXi.size()
        )
        {
            bad("contact datasets of different lengths (corrupt)");
        }
    }

    c.wallNames = h.readStrings("/walls/name");
    c.wallDisplacement = h.readVectors("/walls/displacement");
    if (c.wallNames.size() != c.wallDisplacement.size()) bad("wall datasets differ (corrupt)");

    for (const std::string& fn : h.readStrings("/functions/names"))
    {
        c.functions.push_back({fn, h.readString("/functions/" + fn)});
    }

    c.hasLedger = h.exists("/ledger");
    if (c.hasLedger)
    {
        const std::vector<i64> nIns = h.readInts("/ledger/nInserted", 1);
        const std::vector<i64> nRem = h.readInts("/ledger/nRemoved", 1);
        c.nInserted.assign(nIns.begin(), nIns.end());
        c.nRemoved.assign(nRem.begin(), nRem.end());
        c.mInserted = joinExact(h.readInts("/ledger/exactInserted", 2));
        c.mRemoved = joinExact(h.readInts("/ledger/exactRemoved", 2));
        const std::vector<double> et = h.readDoubles("/ledger/events/time", 1);
        const std::vector<i64> eid = h.readInts("/ledger/events/id", 1);
        const std::vector<i64> eph = h.readInts("/ledger/events/phase", 1);
        const std::vector<double> ed = h.readDoubles("/ledger/events/d", 1);
        const std::vector<double> em = h.readDoubles("/ledger/events/m", 1);
        if
        (
            eid.size() != et.size() || eph.size() != et.size()
         || ed.size() != et.size() || em.size() != et.size()
        )
        {
            bad("ledger event datasets differ (corrupt)");
        }
        for (size_t k = 0; k < et.size(); ++k)
        {
            c.events.push_back({et[k], eid[k], label(eph[k]), ed[k], em[k]});
        }
        if (h.exists("/ledger/nLost"))
        {
            const std::vector<i64> nLost = h.readInts("/ledger/nLost", 1);
            c.nLost.assign(nLost.begin(), nLost.end());
            c.mLost = joinExact(h.readInts("/ledger/exactLost", 2));
        }
        else
        {
            c.nLost.assign(c.nInserted.size(), 0);
            c.mLost.assign(c.nInserted.size(), 0);
        }
    }
    return c;
}


bool Foam::demCheckpoint::valid(const fileName& file, std::string& why)
{
    const bool old = FatalError.throwExceptions();
    bool ok = true;
    try
    {
        verifyFile(file);
    }
    catch (const Foam::error& err)
    {
        why = err.message();
        ok = false;
    }
    FatalError.throwExceptions(old);
    return ok;
}


void Foam::demCheckpoint::verifyFile(const fileName& file)
{
    const checkpointFile cf(file);
    for
    (
        const char* ds
      : {
            "/demProperties", "/phases/name", "/phases/density",
            "/particles/id", "/particles/x", "/particles/U", "/particles/omega",
            "/particles/f", "/particles/t", "/particles/d", "/particles/phase",
            "/contacts/pair/id", "/contacts/pair/xi", "/contacts/wall/id",
            "/contacts/wall/wall", "/contacts/wall/feature", "/contacts/wall/xi",
            "/walls/name", "/walls/displacement", "/functions/names"
        }
    )
    {
        if (!cf.h5().exists(ds))
        {
            FatalErrorInFunction
                << "Checkpoint " << file << " is corrupt or truncated: no "
                << "dataset " << ds << exit(FatalError);
        }
    }
    cf.h5().verify();
}


std::vector<std::pair<Foam::scalar, Foam::fileName>>
Foam::demCheckpoint::list(const fileName& dir)
{
    std::vector<std::pair<scalar, fileName>> files;
    for (const fileName& f : readDir(dir, fileName::FILE, false))
    {
        const std::string s(f);
        if (s.size() < 13 || s.compare(0, 9, "demState_") != 0) continue;
        if (s.compare(s.size() - 3, 3, ".h5") != 0) continue;
        scalar t = 0;
        if (readScalar(s.substr(9, s.size() - 12), t))
        {
            files.push_back({t, dir/f});
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}


Foam::fileName Foam::demCheckpoint::latestValid(const fileName& dir)
{
    const auto files = list(dir);
    for (auto it = files.rbegin(); it != files.rend(); ++it)
    {
        std::string why;
        if (valid(it->second, why))
        {
            return it->second;
        }
        WarningInFunction
            << "Skipping checkpoint " << it->second << ": " << why.c_str()
            << nl << "    Falling back to the previous complete checkpoint"
            << endl;
    }
    return fileName::null;
}


std::vector<Foam::fileName> Foam::demCheckpoint::purge
(
    const fileName& dir,
    const label keep,
    const scalar t,
    const fileName& protect,
    std::set<std::string>& complete
)
{
    std::vector<fileName> deleted;
    if (keep < 1) return deleted;
    const auto files = list(dir);
    const scalar tol = 1e-9*max(scalar(1), mag(t));
    label nComplete = 0;
    for (auto it = files.rbegin(); it != files.rend(); ++it)
    {
        if (it->first > t + tol) continue;
        const fileName& f = it->second;
        if (nComplete < keep)
        {
            if (!complete.count(f))
            {
                std::string why;
                if (!valid(f, why)) continue;
                complete.insert(f);
            }
            ++nComplete;
        }
        else if (f != protect && Foam::rm(f))
        {
            complete.erase(f);
            deleted.push_back(f);
        }
    }
    return deleted;
}


std::vector<Foam::fileName> Foam::demCheckpoint::removeStaleTmp
(
    const fileName& dir
)
{
    std::vector<fileName> removed;
    for (const fileName& f : readDir(dir, fileName::FILE, false))
    {
        const std::string s(f);
        const auto k = s.rfind(".h5.tmp");
        if (s.compare(0, 9, "demState_") != 0 || k == std::string::npos)
        {
            continue;
        }
        const std::string pidText = s.substr(k + 7);
        if
        (
            pidText.empty()
         || pidText.find_first_not_of("0123456789") != std::string::npos
        )
        {
            continue;
        }
        const long pid = std::stol(pidText);
        // A running writer (another run of the case) keeps its file
        if (pid > 0 && (::kill(pid_t(pid), 0) == 0 || errno == EPERM))
        {
            continue;
        }
        if (Foam::rm(dir/f)) removed.push_back(dir/f);
    }
    return removed;
}


void Foam::demCheckpoint::checkPhases
(
    const data& d,
    const dem::materialTable& m
)
{
    OStringStream fileList, caseList;
    for (const std::string& s : d.phaseNames) fileList << ' ' << s.c_str();
    for (label ph = 0; ph < m.nPhases(); ++ph) caseList << ' ' << m.name(ph);
    const label nFile = label(d.phaseNames.size());
    std::string what;
    for (label ph = 0; ph < max(nFile, m.nPhases()) && what.empty(); ++ph)
    {
        if (ph >= nFile)
        {
            what = "phase " + std::to_string(ph) + " '" + m.name(ph)
                + "' of the case is not in the file";
        }
        else if (ph >= m.nPhases())
        {
            what = "phase " + std::to_string(ph) + " '" + d.phaseNames[ph]
                + "' of the file is not in the case";
        }
        else if (d.phaseNames[ph] != m.name(ph))
        {
            what = "phase " + std::to_string(ph) + " is '" + d.phaseNames[ph]
                + "' in the file and '" + m.name(ph) + "' in the case";
        }
        else if (d.phaseDensity[ph] != m.density(ph))
        {
            OStringStream os;
            os.precision(17);
            os  << "phase '" << m.name(ph).c_str() << "' has density "
                << d.phaseDensity[ph] << " in the file and " << m.density(ph)
                << " in the case";
            what = os.str();
        }
    }
    if (!what.empty())
    {
        FatalErrorInFunction
            << "Checkpoint " << d.file << " does not match the case's phases: "
            << what.c_str() << nl
            << "    phases of the file: (" << fileList.str().c_str() << " )" << nl
            << "    phases of the case: (" << caseList.str().c_str() << " )" << nl
            << "    (use initialPacking to start another case from it)"
            << exit(FatalError);
    }
}


void Foam::demCheckpoint::load
(
    const dem::particleStore& rows,
    dem::demCloud& cloud,
    const bool replicated
)
{
    using namespace dem;
    particleStore& p = cloud.particles();
    if (p.size() != p.nOwned()) p.clearGhosts();
    if (!Pstream::parRun())
    {
        p.reserve(p.size() + rows.nOwned());
        for (label i = 0; i < rows.nOwned(); ++i) p.addFrom(rows, i);
    }
    else
    {
        // Rows of a replicated file: the master's go out, once
        const label n = (replicated && !Pstream::master()) ? 0 : rows.nOwned();
        label nAll = 0;
        const labelList own
        (
            cloud.ownersOfLocal(UList<point>(const_cast<point*>(rows.x()), n), nAll)
        );
        // Each row to its owner (outside every subdomain: the master, the
        // guards find it), in row order; received processor by processor
        const unsigned flags = fieldFlag::restart;
        std::vector<std::vector<char>> out(Pstream::nProcs());
        for (label i = 0; i < n; ++i)
        {
            std::vector<char>& b = out[own[i] < 0 ? Pstream::masterNo() : own[i]];
            rows.pack(i, flags, b);
        }
        const std::vector<std::vector<char>> in(byteExchange::exchange(out));
        particleStore got;
        for (const auto& f : rows.fields())
        {
            if (!got.findField(f->name())) got.addField(f->info());
        }
        const size_t entry = got.packedSize(flags);
        for (const std::vector<char>& b : in)
        {
            const char* pos = b.data();
            const label i0 = got.nOwned();
            got.resizeOwned(i0 + label(b.size()/entry));
            for (label i = i0; i < got.nOwned(); ++i) got.unpackInto(i, flags, pos);
        }
        for (label i = 0; i < got.nOwned(); ++i) p.addFrom(got, i);
    }
    p.setMassAndInertia(cloud.materials().densities());
    cloud.invalidateLists();
}


void Foam::demCheckpoint::addParticles(const data& d, dem::demCloud& cloud)
{
    checkPhases(d, cloud.materials());
    dem::particleStore& p = cloud.particles();
    if (returnReduce(p.size(), sumOp<label>()) != 0)
    {
        FatalErrorInFunction
            << "Restart from " << d.file << " into a cloud that already has "
            << p.size() << " particles" << exit(FatalError);
    }
    // A checkpoint restarts on any number of processors: each particle
    // goes to the processor of its subdomain
    load(d.particles, cloud, !d.distributed);
    p.setNextId(d.nextId);
}


namespace
{

//- Route the contact histories of a distributed read to the processors
//- that own their particles (a pair's to both): through the processor
//- id % nProcs, which learns the owners of its ids (collective)
void distributeHistories
(
    Foam::dem::demCloud::engineState& e,
    const Foam::dem::particleStore& p
)
{
    using namespace Foam;
    using namespace Foam::dem;
    typedef particleStore::idType idType;
    const label nProcs = Pstream::nProcs();
    auto home = [nProcs](const idType id)
    {
        return label(std::uint64_t(id) % std::uint64_t(nProcs));
    };
    // Plain records (the spring as three doubles: trivially copyable)
    struct pairRec { idType a, b, to; double xi[3]; double dv; label state; };
    struct wallRec { idType id; label wall, feature; double xi[3]; double dv; label state; };
    auto rec = [](const vector& v, double* xi)
    {
        xi[0] = v.x();
        xi[1] = v.y();
        xi[2] = v.z();
    };

    // 1. Owners of the ids, and the histories, to the ids' homes
    std::vector<std::vector<idType>> ids(nProcs);
    for (label i = 0; i < p.nOwned(); ++i) ids[home(p.id()[i])].push_back(p.id()[i]);
    std::vector<std::vector<pairRec>> pairs(nProcs);
    for (size_t k = 0; k < e.pairXi.size(); ++k)
    {
        const idType a = e.pairIds[2*k], b = e.pairIds[2*k + 1];
        pairRec r{a, b, a, {0, 0, 0}, e.pairDv[k], e.pairState[k]};
        rec(e.pairXi[k], r.xi);
        pairs[home(a)].push_back(r);
        r.to = b;
        pairs[home(b)].push_back(r);
    }
    std::vector<std::vector<wallRec>> walls(nProcs);
    for (size_t k = 0; k < e.wallXi.size(); ++k)
    {
        wallRec r
        {
            e.wallIds[k], e.wallIndex[k], e.wallFeature[k], {0, 0, 0},
            e.wallDv[k], e.wallState[k]
        };
        rec(e.wallXi[k], r.xi);
        walls[home(e.wallIds[k])].push_back(r);
    }
    auto pack = [](std::vector<char>& b, const auto& v)
    {
        byteExchange::append(b, label(v.size()));
        for (const auto& r : v) byteExchange::append(b, r);
    };
    std::vector<std::vector<char>> out(nProcs);
    for (label q = 0; q < nProcs; ++q)
    {
        pack(out[q], ids[q]);
        pack(out[q], pairs[q]);
        pack(out[q], walls[q]);
    }
    std::vector<std::vector<char>> in(byteExchange::exchange(out));

    // 2. At the home: forward each history to its particle's owner
    std::unordered_map<idType, label> owner;
    std::vector<pairRec> homePairs;
    std::vector<wallRec> homeWalls;
    for (label q = 0; q < nProcs; ++q)
    {
        const char* pos = in[q].data();
        const label nIds = byteExchange::take<label>(pos);
        for (label k = 0; k < nIds; ++k) owner[byteExchange::take<idType>(pos)] = q;
        const label nPairs = byteExchange::take<label>(pos);
        for (label k = 0; k < nPairs; ++k) homePairs.push_back(byteExchange::take<pairRec>(pos));
        const label nWalls = byteExchange::take<label>(pos);
        for (label k = 0; k < nWalls; ++k) homeWalls.push_back(byteExchange::take<wallRec>(pos));
    }
    for (auto& v : pairs) v.clear();
    for (auto& v : walls) v.clear();
    for (const pairRec& r : homePairs)
    {
        auto it = owner.find(r.to);
        if (it != owner.end()) pairs[it->second].push_back(r);
    }
    for (const wallRec& r : homeWalls)
    {
        auto it = owner.find(r.id);
        if (it != owner.end()) walls[it->second].push_back(r);
    }
    for (label q = 0; q < nProcs; ++q)
    {
        out[q].clear();
        pack(out[q], pairs[q]);
        pack(out[q], walls[q]);
    }
    in = byteExchange::exchange(out);

    // 3. The histories of this processor's particles (a pair whose two
    // particles are both here arrives twice: kept once)
    e.pairIds.clear();
    e.pairXi.clear();
    e.pairState.clear();
    e.pairDv.clear();
    e.wallIds.clear();
    e.wallIndex.clear();
    e.wallFeature.clear();
    e.wallXi.clear();
    e.wallState.clear();
    e.wallDv.clear();
    std::set<std::pair<idType, idType>> seen;
    for (label q = 0; q < nProcs; ++q)
    {
        const char* pos = in[q].data();
        const label nPairs = byteExchange::take<label>(pos);
        for (label k = 0; k < nPairs; ++k)
        {
            const pairRec r = byteExchange::take<pairRec>(pos);
            if (!seen.insert({r.a, r.b}).second) continue;
            e.pairIds.push_back(r.a);
            e.pairIds.push_back(r.b);
            e.pairXi.push_back(vector(r.xi[0], r.xi[1], r.xi[2]));
            e.pairState.push_back(r.state);
            e.pairDv.push_back(r.dv);
        }
        const label nWalls = byteExchange::take<label>(pos);
        for (label k = 0; k < nWalls; ++k)
        {
            const wallRec r = byteExchange::take<wallRec>(pos);
            e.wallIds.push_back(r.id);
            e.wallIndex.push_back(r.wall);
            e.wallFeature.push_back(r.feature);
            e.wallXi.push_back(vector(r.xi[0], r.xi[1], r.xi[2]));
            e.wallState.push_back(r.state);
            e.wallDv.push_back(r.dv);
        }
    }
}

} // End anonymous namespace


void Foam::demCheckpoint::restore
(
    const data& d,
    dem::demCloud& cloud,
    dem::massLedger* ledger
)
{
    const label nCloud = returnReduce(cloud.particles().nOwned(), sumOp<label>());
    if (nCloud != d.nTotal)
    {
        FatalErrorInFunction
            << "Restore from " << d.file << ": the cloud has "
            << nCloud << " particles, the file "
            << d.nTotal << " (call addParticles first)" << exit(FatalError);
    }

    // Walls by name; histories of walls the case does not have are dropped
    std::map<std::string, label> wallOf;
    forAll(cloud.walls(), wi) wallOf[cloud.walls()[wi].name()] = wi;
    std::vector<label> newIndex(d.wallNames.size(), -1);
    for (size_t k = 0; k < d.wallNames.size(); ++k)
    {
        auto it = wallOf.find(d.wallNames[k]);
        if (it == wallOf.end())
        {
            WarningInFunction
                << "Wall " << d.wallNames[k].c_str() << " of " << d.file
                << " is not in the case: its state is dropped" << endl;
            continue;
        }
        newIndex[k] = it->second;
        cloud.walls()[it->second].setDisplacement(d.wallDisplacement[k]);
    }
    dem::demCloud::engineState e = d.engine;
    if (d.distributed) distributeHistories(e, cloud.particles());
    {
        dem::demCloud::engineState w(e);
        w.wallIds.clear();
        w.wallIndex.clear();
        w.wallFeature.clear();
        w.wallXi.clear();
        w.wallState.clear();
        w.wallDv.clear();
        for (size_t k = 0; k < e.wallIds.size(); ++k)
        {
            const label wi = e.wallIndex[k];
            if (wi < 0 || wi >= label(newIndex.size()) || newIndex[wi] < 0) continue;
            w.wallIds.push_back(e.wallIds[k]);
            w.wallIndex.push_back(newIndex[wi]);
            w.wallFeature.push_back(e.wallFeature[k]);
            w.wallXi.push_back(e.wallXi[k]);
            w.wallState.push_back(e.wallState[k]);
            w.wallDv.push_back(e.wallDv[k]);
        }
        e = w;
    }
    cloud.restoreCheckpoint(e);

    for (dem::cloudFunction& f : cloud.functions())
    {
        bool found = false;
        for (const auto& fs : d.functions)
        {
            if (fs.first != f.name()) continue;
            found = true;
            IStringStream is(fs.second);
            const dictionary fd(is);
            f.readState(fd);
        }
        if (!found)
        {
            WarningInFunction
                << "No state of function " << f.name() << " in " << d.file
                << ": it restarts from its beginning" << endl;
        }
    }

    if (ledger && d.hasLedger)
    {
        ledger->setState(d.nInserted, d.nRemoved, d.mInserted, d.mRemoved, d.events);
        ledger->setLost(d.nLost, d.mLost);
        ledger->markSynced();
    }
}


void Foam::demCheckpoint::restart
(
    const fileName& file,
    dem::demCloud& cloud,
    dem::massLedger* ledger
)
{
    const data d = readShare(file, &cloud.particles());
    addParticles(d, cloud);
    restore(d, cloud, ledger);
}


Foam::label Foam::demCheckpoint::addPacking
(
    const dictionary& dict,
    dem::demCloud& cloud
)
{
    const fileName file(dict.get<fileName>("file").expand());
    // This processor's share of the rows (every row when serial), freed
    // before the cloud takes them (one copy at a time)
    std::unique_ptr<data> share(new data(readShare(file)));
    const data& d = *share;
    const vector offset(dict.getOrDefault<vector>("offset", Zero));
    const dem::materialTable& m = cloud.materials();
    wordList take;
    const bool select = dict.readIfPresent("phases", take);

    // Map the file's phases to the case's by name
    std::vector<label> map(d.phaseNames.size(), -1);
    labelList used(d.phaseNames.size(), 0);
    for (label i = 0; i < d.size(); ++i) used[d.particles.phase()[i]] = 1;
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(used, maxEqOp<label>());
        Pstream::listCombineScatter(used);
    }
    for (size_t k = 0; k < d.phaseNames.size(); ++k)
    {
        if (select && !take.found(word(d.phaseNames[k]))) continue;
        for (label ph = 0; ph < m.nPhases(); ++ph)
        {
            if (m.name(ph) == d.phaseNames[k]) map[k] = ph;
        }
        if (map[k] < 0 && used[k])
        {
            OStringStream caseList;
            for (label ph = 0; ph < m.nPhases(); ++ph) caseList << ' ' << m.name(ph);
            FatalIOErrorInFunction(dict)
                << "Packing " << file << " has particles of phase '"
                << d.phaseNames[k].c_str() << "', which the case does not "
                << "define; the case's phases: (" << caseList.str().c_str()
                << " )" << nl << "    (select phases with 'phases (...)')"
                << exit(FatalIOError);
        }
        if (map[k] >= 0 && d.phaseDensity[k] != m.density(map[k]))
        {
            WarningInFunction
                << "Phase " << m.name(map[k]) << " has density "
                << d.phaseDensity[k] << " in " << file << " and "
                << m.density(map[k]) << " in the case (the case's is used)"
                << endl;
        }
    }
    for (const word& w : take)
    {
        if (std::find(d.phaseNames.begin(), d.phaseNames.end(), w) == d.phaseNames.end())
        {
            FatalIOErrorInFunction(dict)
                << "Phase " << w << " selected in 'phases' is not in " << file
                << exit(FatalIOError);
        }
    }

    // The rows taken, with new ids in file order (those of the processors
    // before this one first): position, velocities, diameter, phase
    const dem::particleStore& q = d.particles;
    std::vector<label> taken;
    for (label i = 0; i < d.size(); ++i)
    {
        if (map[q.phase()[i]] >= 0) taken.push_back(i);
    }
    labelList nTaken(Pstream::nProcs(), 0);
    nTaken[Pstream::myProcNo()] = label(taken.size());
    if (Pstream::parRun())
    {
        Pstream::gatherList(nTaken);
        Pstream::scatterList(nTaken);
    }
    dem::particleStore::idType base = cloud.particles().nextId();
    if (Pstream::parRun()) reduce(base, maxOp<dem::particleStore::idType>());
    dem::particleStore::idType first = base;
    label nAdded = 0;
    forAll(nTaken, r)
    {
        if (r < Pstream::myProcNo()) first += nTaken[r];
        nAdded += nTaken[r];
    }
    dem::particleStore rows;
    rows.reserve(label(taken.size()));
    for (size_t k = 0; k < taken.size(); ++k)
    {
        const label i = taken[k];
        const label ph = map[q.phase()[i]];
        if (!(q.d()[i] > 0))
        {
            FatalErrorInFunction
                << "Packing " << file << ": particle " << q.id()[i]
                << " has diameter " << q.d()[i] << exit(FatalError);
        }
        rows.addWithId
        (
            q.x()[i] + offset, q.U()[i], q.omega()[i], q.d()[i], ph,
            m.density(ph), first + dem::particleStore::idType(k)
        );
    }
    const scalar tFile = d.engine.time;
    share.reset();
    load(rows, cloud, false);
    cloud.particles().setNextId(base + nAdded);
    Info<< "initialPacking: " << nAdded << " particles from " << file
        << " (t = " << tFile << " s)" << endl;
    return nAdded;
}


Foam::fileName Foam::demCheckpoint::selectStart(Time& runTime)
{
    const fileName dir = runTime.globalPath()/"checkpoints";
    // The master chooses and verifies the file (one dataset in memory at
    // a time); the restart then reads it collectively
    fileName file;
    if (Pstream::master() && isDir(dir))
    {
        for (const fileName& f : removeStaleTmp(dir))
        {
            Info<< "Removed " << f.name() << ", a checkpoint an interrupted "
                << "write left incomplete" << endl;
        }
        const word startFrom =
            runTime.controlDict().getOrDefault<word>("startFrom", "latestTime");
        if (startFrom == "latestTime")
        {
            file = latestValid(dir);
            if (file.empty() && !list(dir).empty())
            {
                WarningInFunction
                    << "No complete checkpoint in " << dir << ": the run "
                    << "starts from time " << runTime.timeName()
                    << " (from its lagrangian cloud, if written: a restart "
                    << "that is not exact)" << endl;
            }
        }
        else
        {
            file = fileFor(dir, runTime.timeName());
            if (!isFile(file))
            {
                file.clear();
            }
            else
            {
                // FatalError if it is truncated or corrupt: the user chose it
                verifyFile(file);
            }
        }
    }
    if (Pstream::parRun()) Pstream::scatter(file);
    if (file.empty()) return file;
    const h5Io::file h = h5Io::file::open(file);
    const scalar t = h.attrDouble("/", "runTime");
    const label index = label(h.attrInt("/", "timeIndex"));
    if (mag(t - runTime.value()) > 1e-9*max(scalar(1), mag(t)))
    {
        WarningInFunction
            << "Restarting from checkpoint " << file << " at time " << t
            << ", not the start time " << runTime.timeName()
            << " of the time directories" << endl;
    }
    runTime.setTime(t, index);
    Info<< "Restart from checkpoint " << file << nl << endl;
    return file;
}
