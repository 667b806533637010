#include "demCheckpoint.H"
#include "PstreamReduceOps.H"
#include "byteExchange.H"
#include "h5Io.H"
#include "OStringStream.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include "Time.H"
#include "foamVersion.H"
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>
#include <cerrno>
#include <algorithm>
#include <map>

namespace
{

const char* const formatName = "dpmFoam DEM checkpoint";

typedef std::int64_t i64;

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


//- Write the first n elements of a particle field as a dataset
void writeField
(
    Foam::h5Io::file& h,
    const std::string& path,
    const Foam::dem::particleFieldBase& f,
    const Foam::label n
)
{
    using namespace Foam::dem;
    const int nc = f.nComponents();
    switch (f.info().kind)
    {
        case fieldKind::scalarKind:
        case fieldKind::vectorKind:
            h.write(path, static_cast<const double*>(f.raw()), n, nc, f.info().units);
            break;
        case fieldKind::idKind:
            h.write(path, static_cast<const i64*>(f.raw()), n, nc, f.info().units);
            break;
        case fieldKind::labelKind:
        {
            const Foam::label* l = static_cast<const Foam::label*>(f.raw());
            h.write(path, std::vector<i64>(l, l + n), f.info().units);
            break;
        }
    }
}


//- Read a particle field of n elements; false if the length differs
bool readField
(
    const Foam::h5Io::file& h,
    const std::string& path,
    Foam::dem::particleFieldBase& f,
    const Foam::label n
)
{
    using namespace Foam::dem;
    const int nc = f.nComponents();
    if (f.info().kind == fieldKind::scalarKind || f.info().kind == fieldKind::vectorKind)
    {
        const std::vector<double> v = h.readDoubles(path, nc);
        if (v.size() != size_t(n*nc)) return false;
        std::copy(v.begin(), v.end(), static_cast<double*>(f.raw()));
    }
    else
    {
        const std::vector<i64> v = h.readInts(path, nc);
        if (v.size() != size_t(n*nc)) return false;
        if (f.info().kind == fieldKind::idKind)
        {
            std::copy(v.begin(), v.end(), static_cast<i64*>(f.raw()));
        }
        else
        {
            std::copy(v.begin(), v.end(), static_cast<Foam::label*>(f.raw()));
        }
    }
    return true;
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


void Foam::demCheckpoint::gatherState
(
    const dem::particleStore& p,
    dem::demCloud::engineState& s,
    dem::particleStore& all
)
{
    using namespace dem;
    const unsigned flags = fieldFlag::restart;
    std::vector<char> buf;
    byteExchange::append(buf, p.nOwned());
    for (label i = 0; i < p.nOwned(); ++i) p.pack(i, flags, buf);
    byteExchange::append(buf, label(s.pairXi.size()));
    for (size_t k = 0; k < s.pairXi.size(); ++k)
    {
        byteExchange::append(buf, s.pairIds[2*k]);
        byteExchange::append(buf, s.pairIds[2*k + 1]);
        byteExchange::append(buf, s.pairXi[k]);
        byteExchange::append(buf, s.pairState[k]);
        byteExchange::append(buf, s.pairDv[k]);
    }
    byteExchange::append(buf, label(s.wallXi.size()));
    for (size_t k = 0; k < s.wallXi.size(); ++k)
    {
        byteExchange::append(buf, s.wallIds[k]);
        byteExchange::append(buf, s.wallIndex[k]);
        byteExchange::append(buf, s.wallFeature[k]);
        byteExchange::append(buf, s.wallXi[k]);
        byteExchange::append(buf, s.wallState[k]);
        byteExchange::append(buf, s.wallDv[k]);
    }
    std::vector<std::vector<char>> out(Pstream::nProcs());
    out[Pstream::masterNo()] = buf;
    const std::vector<std::vector<char>> in(byteExchange::exchange(out));
    if (!Pstream::master()) return;

    for (const auto& f : p.fields())
    {
        if (f->info().has(flags) && !all.findField(f->name())) all.addField(f->info());
    }
    s.pairIds.clear();
    s.pairXi.clear();
    s.pairState.clear();
    s.pairDv.clear();
    s.wallState.clear();
    s.wallDv.clear();
    s.wallIds.clear();
    s.wallIndex.clear();
    s.wallFeature.clear();
    s.wallXi.clear();
    for (const std::vector<char>& b : in)
    {
        const char* pos = b.data();
        const label n = byteExchange::take<label>(pos);
        const label i0 = all.nOwned();
        all.resizeOwned(i0 + n);
        for (label i = i0; i < i0 + n; ++i) all.unpackInto(i, flags, pos);
        const label nPair = byteExchange::take<label>(pos);
        for (label k = 0; k < nPair; ++k)
        {
            s.pairIds.push_back(byteExchange::take<particleStore::idType>(pos));
            s.pairIds.push_back(byteExchange::take<particleStore::idType>(pos));
            s.pairXi.push_back(byteExchange::take<vector>(pos));
            s.pairState.push_back(byteExchange::take<label>(pos));
            s.pairDv.push_back(byteExchange::take<scalar>(pos));
        }
        const label nWall = byteExchange::take<label>(pos);
        for (label k = 0; k < nWall; ++k)
        {
            s.wallIds.push_back(byteExchange::take<particleStore::idType>(pos));
            s.wallIndex.push_back(byteExchange::take<label>(pos));
            s.wallFeature.push_back(byteExchange::take<label>(pos));
            s.wallXi.push_back(byteExchange::take<vector>(pos));
            s.wallState.push_back(byteExchange::take<label>(pos));
            s.wallDv.push_back(byteExchange::take<scalar>(pos));
        }
    }
    all.setNextId(p.nextId());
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
    dem::demCloud::engineState s = cloud.checkpointState();
    dem::particleStore gathered;
    if (Pstream::parRun())
    {
        // One file: the master writes every processor's particles and
        // contact histories (processor order)
        gatherState(cloud.particles(), s, gathered);
        if (!Pstream::master()) return;
    }
    const dem::particleStore& p =
        Pstream::parRun() ? gathered : cloud.particles();
    const dem::materialTable& mats = cloud.materials();
    const label n = p.nOwned();

    checkDirectory(file.path());
    const fileName tmp(file + ".tmp" + Foam::name(label(::getpid())));
    {
        h5Io::file h = h5Io::file::create(tmp);
        const std::string dictText = toText(demDict);

        // Root attributes (complete last)
        h.attribute("/", "format", std::string(formatName));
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
        h.attribute("/", "nextId", i64(p.nextId()));
        h.attribute("/", "nParticles", i64(n));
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

        // Particles, in store order: every restart field
        h.createGroup("/particles");
        for (const dem::particleFieldBase* f : p.fields(dem::fieldFlag::restart))
        {
            writeField(h, "/particles/" + f->name(), *f, n);
        }

        // Contact histories
        h.createGroup("/contacts");
        h.createGroup("/contacts/pair");
        h.write("/contacts/pair/id", s.pairIds.data(), s.pairXi.size(), 2);
        h.write("/contacts/pair/xi", s.pairXi, "m");
        h.write("/contacts/pair/state", toI64(s.pairState));
        h.write("/contacts/pair/dv", s.pairDv, "m/s");
        h.createGroup("/contacts/wall");
        h.write("/contacts/wall/id", s.wallIds);
        h.write("/contacts/wall/wall", toI64(s.wallIndex));
        h.write("/contacts/wall/feature", toI64(s.wallFeature));
        h.write("/contacts/wall/xi", s.wallXi, "m");
        h.write("/contacts/wall/state", toI64(s.wallState));
        h.write("/contacts/wall/dv", s.wallDv, "m/s");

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
    syncFile(tmp);
    if (std::rename(tmp.c_str(), file.c_str()) != 0)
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
    data c;
    c.file = file;
    const h5Io::file h = h5Io::file::open(file);
    auto bad = [&](const std::string& what)
    {
        FatalErrorInFunction
            << "Checkpoint " << file << ": " << what.c_str() << exit(FatalError);
    };
    if (!h.hasAttr("/", "format") || h.attrString("/", "format") != formatName)
    {
        bad("not a dpmFoam DEM checkpoint (no format attribute)");
    }
    if (!h.hasAttr("/", "complete") || h.attrInt("/", "complete") != 1)
    {
        bad("incomplete (the write did not finish): truncated or corrupt");
    }
    if (h.attrInt("/", "formatVersion") != formatVersion)
    {
        bad("format version " + std::to_string(h.attrInt("/", "formatVersion"))
          + ", this build reads " + std::to_string(formatVersion));
    }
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

    c.phaseNames = h.readStrings("/phases/name");
    c.phaseDensity = h.readDoubles("/phases/density", 1);

    const label nParticles = label(h.attrInt("/", "nParticles"));
    dem::particleStore& p = c.particles;
    if (layout)
    {
        for (const auto& f : layout->fields())
        {
            if (!p.findField(f->name())) p.addField(f->info());
        }
    }
    p.resizeOwned(nParticles);
    const dem::particleStore builtIn;
    for (const dem::particleFieldBase* cf : p.fields(dem::fieldFlag::restart))
    {
        dem::particleFieldBase& f = *p.findField(cf->name());
        const std::string path = "/particles/" + f.name();
        if (!h.exists(path) && !builtIn.findField(f.name()))
        {
            WarningInFunction
                << "Checkpoint " << file << " has no particle field "
                << f.name().c_str() << ": it starts from its default" << endl;
            continue;
        }
        if (!readField(h, path, f, nParticles))
        {
            bad("particle datasets of different lengths (corrupt)");
        }
    }
    for (label i = 0; i < nParticles; ++i)
    {
        const label ph = p.phase()[i];
        if (ph < 0 || ph >= label(c.phaseNames.size())) bad("bad phase index (corrupt)");
    }
    p.setMassAndInertia(scalarList(c.phaseDensity.begin(), c.phaseDensity.end()));

    e.pairIds = h.readInts("/contacts/pair/id", 2);
    e.pairXi = h.readVectors("/contacts/pair/xi");
    e.wallIds = h.readInts("/contacts/wall/id", 1);
    const std::vector<i64> wi = h.readInts("/contacts/wall/wall", 1);
    const std::vector<i64> wf = h.readInts("/contacts/wall/feature", 1);
    e.wallIndex.assign(wi.begin(), wi.end());
    e.wallFeature.assign(wf.begin(), wf.end());
    e.wallXi = h.readVectors("/contacts/wall/xi");
    // Normal state (absent in older files: in contact, no correction owed)
    auto normalState = [&h](const std::string& path, const size_t n)
    {
        const std::vector<i64> s =
            h.exists(path) ? h.readInts(path, 1) : std::vector<i64>(n, 0);
        return std::vector<label>(s.begin(), s.end());
    };
    auto correction = [&h](const std::string& path, const size_t n)
    {
        return h.exists(path)
            ? h.readDoubles(path, 1) : std::vector<double>(n, 0.0);
    };
    e.pairState = normalState("/contacts/pair/state", e.pairXi.size());
    e.pairDv = correction("/contacts/pair/dv", e.pairXi.size());
    e.wallState = normalState("/contacts/wall/state", e.wallXi.size());
    e.wallDv = correction("/contacts/wall/dv", e.wallXi.size());
    if
    (
        e.pairIds.size() != 2*e.pairXi.size()
     || e.wallIndex.size() != e.wallIds.size()
     || e.wallFeature.size() != e.wallIds.size()
     || e.wallXi.size() != e.wallIds.size()
     || e.pairState.size() != e.pairXi.size()
     || e.pairDv.size() != e.pairXi.size()
     || e.wallState.size() != e.wallXi.size()
     || e.wallDv.size() != e.wallXi.size()
    )
    {
        bad("contact datasets of different lengths (corrupt)");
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
        read(file);
    }
    catch (const Foam::error& err)
    {
        why = err.message();
        ok = false;
    }
    FatalError.throwExceptions(old);
    return ok;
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


void Foam::demCheckpoint::addParticles(const data& d, dem::demCloud& cloud)
{
    checkPhases(d, cloud.materials());
    dem::particleStore& p = cloud.particles();
    if (p.size() != 0)
    {
        FatalErrorInFunction
            << "Restart from " << d.file << " into a cloud that already has "
            << p.size() << " particles" << exit(FatalError);
    }
    // Every processor reads the file and keeps the particles in its
    // subdomain (a checkpoint restarts on any number of processors)
    const labelList own
    (
        cloud.owners(UList<point>(const_cast<point*>(d.particles.x()), d.size()))
    );
    for (label i = 0; i < d.size(); ++i)
    {
        if
        (
            own[i] == Pstream::myProcNo()
         || (own[i] < 0 && Pstream::master())
        )
        {
            p.addFrom(d.particles, i);
        }
    }
    p.setMassAndInertia(cloud.materials().densities());
    p.setNextId(d.nextId);
    cloud.invalidateLists();
}


void Foam::demCheckpoint::restore
(
    const data& d,
    dem::demCloud& cloud,
    dem::massLedger* ledger
)
{
    if (returnReduce(cloud.particles().nOwned(), sumOp<label>()) != d.size())
    {
        FatalErrorInFunction
            << "Restore from " << d.file << ": the cloud has "
            << cloud.particles().nOwned() << " particles, the file "
            << d.size() << " (call addParticles first)" << exit(FatalError);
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
    const data d = read(file, &cloud.particles());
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
    const data d = read(file);
    const vector offset(dict.getOrDefault<vector>("offset", Zero));
    const dem::materialTable& m = cloud.materials();
    wordList take;
    const bool select = dict.readIfPresent("phases", take);

    // Map the file's phases to the case's by name
    std::vector<label> map(d.phaseNames.size(), -1);
    std::vector<bool> used(d.phaseNames.size(), false);
    for (label i = 0; i < d.size(); ++i) used[d.particles.phase()[i]] = true;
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
    DynamicList<point> x;
    DynamicList<vector> U, omega;
    DynamicList<scalar> dia;
    DynamicList<label> phase;
    for (label i = 0; i < d.size(); ++i)
    {
        const dem::particleStore& q = d.particles;
        const label ph = map[q.phase()[i]];
        if (ph < 0) continue;
        x.append(q.x()[i] + offset);
        U.append(q.U()[i]);
        omega.append(q.omega()[i]);
        dia.append(q.d()[i]);
        phase.append(ph);
    }
    const label nAdded = x.size();
    cloud.addParticles(x, U, dia, phase, omega);
    Info<< "initialPacking: " << nAdded << " particles from " << file
        << " (t = " << d.engine.time << " s)" << endl;
    return nAdded;
}


Foam::fileName Foam::demCheckpoint::selectStart(Time& runTime)
{
    const fileName dir = runTime.globalPath()/"checkpoints";
    if (!isDir(dir)) return fileName::null;
    for
    (
        const fileName& f
      : Pstream::master() ? removeStaleTmp(dir) : std::vector<fileName>()
    )
    {
        Info<< "Removed " << f.name() << ", a checkpoint an interrupted "
            << "write left incomplete" << endl;
    }
    const word startFrom =
        runTime.controlDict().getOrDefault<word>("startFrom", "latestTime");
    fileName file;
    if (startFrom == "latestTime")
    {
        file = latestValid(dir);
        if (file.empty())
        {
            if (!list(dir).empty())
            {
                WarningInFunction
                    << "No complete checkpoint in " << dir << ": the run "
                    << "starts from time " << runTime.timeName()
                    << " (from its lagrangian cloud, if written: a restart "
                    << "that is not exact)" << endl;
            }
            return file;
        }
    }
    else
    {
        file = fileFor(dir, runTime.timeName());
        if (!isFile(file)) return fileName::null;
        // FatalError if it is truncated or corrupt: the user chose it
        read(file);
    }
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
