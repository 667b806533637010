// Checkpoint and restart in HDF5: bitwise restart, corruption detection
// and fallback, round trip of every field, phase checks, initial packing,
// fromFile diameters, write cost; the order-independent (keyed) checksums
// of the row datasets, reading format version 1.
#include "demCheckpoint.H"
#include "h5Io.H"
#include "checkpointFile.H"
#include "insertionManager.H"
#include "psdModel.H"
#include "IStringStream.H"
#include "OSspecific.H"
#include "clockTime.H"
#include "testDragForce.H"
#include <gtest/gtest.h>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <set>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sys/wait.h>
#include <unistd.h>

using namespace Foam;

namespace
{

dictionary dictFrom(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

fileName tempDir()
{
    char tmpl[] = "/tmp/checkpointTestXXXXXX";
    const char* d = mkdtemp(tmpl);
    return fileName(d ? d : "/tmp");
}

//- A frictional box (floor and four sides), two phases, fed from above
std::string caseDict(const std::string& phaseB = "b", const std::string& extra = "")
{
    const std::string c =
        " restitution 0.5; friction 0.5; kn 200; ";
    return
        "contactModel linearSpringDashpot; collisionTimeRatio 20;"
        " reorderInterval 3;"
        "phases { a { density 2500;" + c
      + "  sizeDistribution { type uniform; minDiameter 1e-3; maxDiameter 1.3e-3; } }"
        " " + phaseB + " { density 2500;" + c
      + "  sizeDistribution { type fixed; diameter 1.6e-3; } } }"
        "wallMaterials { steel {" + c + "} }"
        "walls {"
        " floor { type plane; point (0 0 0); normal (0 0 1); material steel; }"
        " xLo { type plane; point (-0.006 0 0); normal (1 0 0); material steel; }"
        " xHi { type plane; point (0.006 0 0); normal (-1 0 0); material steel; }"
        " yLo { type plane; point (0 -0.006 0); normal (0 1 0); material steel; }"
        " yHi { type plane; point (0 0.006 0); normal (0 -1 0); material steel; } }"
        "injection { feed { type massInflow;"
        "  patch { type disc; centre (0 0 0.02); normal (0 0 -1); radius 0.004; }"
        "  startTime 0;"
        "  phases { a { U (0 0 -0.3); alpha 0.05; totalMass 2e-4; } } } }"
      + extra;
}

struct run
{
    std::unique_ptr<dem::demCloud> cloud;
    std::shared_ptr<dem::massLedger> ledger;
};

//- A cloud with a lattice of particles and the functions of the dict
run makeRun(const std::string& text, bool lattice = true)
{
    run r;
    const dictionary dict(dictFrom(text));
    r.cloud.reset(new dem::demCloud(dict, vector(0.5, 0, -9.81)));
    if (lattice)
    {
        std::mt19937_64 gen(3);
        std::uniform_real_distribution<double> u(0, 1);
        for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 5; ++k)
        {
            r.cloud->addParticle
            (
                vector(-0.0045 + 1.8e-3*i, -0.0045 + 1.8e-3*j, 1e-3 + 1.8e-3*k),
                vector(0.01*u(gen), 0, 0),
                (k % 2 ? 1.6e-3 : 1e-3*(1 + 0.3*u(gen))),
                k % 2
            );
        }
    }
    r.ledger = dem::insertionManager::addFunctions
    (
        *r.cloud, dict, fileName::null, tempDir()
    );
    return r;
}

//- Restart a fresh cloud of the dict from a file
run restartRun(const std::string& text, const fileName& file)
{
    run r;
    const dictionary dict(dictFrom(text));
    r.cloud.reset(new dem::demCloud(dict, vector(0.5, 0, -9.81)));
    const demCheckpoint::data d = demCheckpoint::read(file, &r.cloud->particles());
    demCheckpoint::addParticles(d, *r.cloud);
    r.cloud->setTime(d.engine.time, d.engine.step);
    r.ledger = dem::insertionManager::addFunctions
    (
        *r.cloud, dict, fileName::null, tempDir()
    );
    demCheckpoint::restore(d, *r.cloud, r.ledger.get());
    return r;
}

label indexOf(const dem::particleStore& p, dem::particleStore::idType id)
{
    for (label i = 0; i < p.size(); ++i) if (p.id()[i] == id) return i;
    return -1;
}

bool same(const vector& a, const vector& b)
{
    return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

void expectSameParticles(const dem::demCloud& A, const dem::demCloud& B)
{
    const dem::particleStore& a = A.particles();
    const dem::particleStore& b = B.particles();
    ASSERT_EQ(a.nOwned(), b.nOwned());
    label nDiff = 0;
    for (label i = 0; i < a.nOwned(); ++i)
    {
        const label j = indexOf(b, a.id()[i]);
        ASSERT_GE(j, 0) << "id " << a.id()[i] << " missing";
        const bool ok =
            same(a.x()[i], b.x()[j]) && same(a.U()[i], b.U()[j])
         && same(a.omega()[i], b.omega()[j]) && same(a.f()[i], b.f()[j])
         && same(a.t()[i], b.t()[j]) && a.d()[i] == b.d()[j]
         && a.m()[i] == b.m()[j] && a.I()[i] == b.I()[j]
         && a.phase()[i] == b.phase()[j];
        if (!ok) ++nDiff;
    }
    EXPECT_EQ(nDiff, 0) << "particles differing bitwise";
    EXPECT_EQ(A.time(), B.time());
    EXPECT_EQ(A.stepIndex(), B.stepIndex());
    EXPECT_EQ(A.nBuilds(), B.nBuilds());
    EXPECT_EQ(a.nextId(), b.nextId());
}

std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const Foam::error& e)
    {
        return e.message();
    }
    return "";
}

} // End anonymous namespace


// Bitwise restart: a run interrupted at step k and restarted from its
// checkpoint ends with the same particles, bit for bit, as the
// uninterrupted run.
void bitwiseRestart(const label k, const label N, const std::string& extra = "")
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict("b", extra));
    for (label s = 0; s < k; ++s) A.cloud->step();
    const fileName file = dir/"demState_k.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict("b", extra)));

    // Contacts must be active for the test to mean anything
    const dem::demCloud::engineState s = A.cloud->checkpointState();
    ASSERT_GT(s.pairXi.size(), 10u);
    ASSERT_GT(s.wallXi.size(), 10u);

    run B = restartRun(caseDict("b", extra), file);
    expectSameParticles(*A.cloud, *B.cloud);
    {
        dictionary fa, fb;
        A.cloud->functions()[0].writeState(fa);
        B.cloud->functions()[0].writeState(fb);
        EXPECT_EQ(demCheckpoint::toText(fa), demCheckpoint::toText(fb));
    }

    for (label s = k; s < N; ++s) A.cloud->step();
    for (label s = k; s < N; ++s) B.cloud->step();
    ASSERT_GT(A.cloud->particles().nOwned(), 150) << "no particles";
    expectSameParticles(*A.cloud, *B.cloud);
    for (label ph = 0; ph < 2; ++ph)
    {
        EXPECT_EQ(A.ledger->nInserted(ph), B.ledger->nInserted(ph));
        EXPECT_TRUE(A.ledger->exactInserted(ph) == B.ledger->exactInserted(ph));
    }
    EXPECT_TRUE(B.ledger->balanced(B.cloud->particles()));
    EXPECT_GT(A.cloud->nBuilds(), s.nBuilds) << "no rebuild after the restart";
}

TEST(checkpoint, bitwiseRestart)
{
    bitwiseRestart(1500, 3500);
}

TEST(checkpoint, bitwiseRestartShortHorizon)
{
    bitwiseRestart(1500, 1600);
}

// With non-contact forces (implicit drag): their fields (Su, Sp, impulse)
// are saved and the restart stays bitwise
TEST(checkpoint, bitwiseRestartWithParticleForces)
{
    bitwiseRestart
    (
        1500, 1800,
        " particleForces { testDrag { Uf (0.02 0 0.05); mu 1.8e-5; rho 1.2; }"
        " buoyancy { rhoFluid 1.2; } }"
    );
}

// A field a model declares with the restart flag is saved and read back;
// a file without it gives the field's default
TEST(checkpoint, declaredRestartField)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    dem::particleStore& p = A.cloud->particles();
    auto& q = p.addField<vector>("charge", "C", dem::fieldFlag::restart, 0);
    for (label i = 0; i < p.nOwned(); ++i) q.values()[i] = vector(p.id()[i], 1, -1);
    demCheckpoint::write(dir/"a.h5", *A.cloud, A.ledger.get(), dictFrom(caseDict()));

    run B = makeRun(caseDict(), false);
    B.cloud->particles().addField<vector>("charge", "C", dem::fieldFlag::restart, 0);
    const demCheckpoint::data d = demCheckpoint::read(dir/"a.h5", &B.cloud->particles());
    demCheckpoint::addParticles(d, *B.cloud);
    const dem::particleStore& b = B.cloud->particles();
    ASSERT_EQ(b.nOwned(), p.nOwned());
    const auto& qb = const_cast<dem::particleStore&>(b).field<vector>("charge");
    for (label i = 0; i < b.nOwned(); ++i)
    {
        EXPECT_EQ(qb.values()[i], vector(b.id()[i], 1, -1)) << i;
    }

    run C = makeRun(caseDict());
    demCheckpoint::write(dir/"c.h5", *C.cloud, C.ledger.get(), dictFrom(caseDict()));
    const demCheckpoint::data e = demCheckpoint::read(dir/"c.h5", &B.cloud->particles());
    const auto& qe = const_cast<dem::particleStore&>(e.particles).field<vector>("charge");
    ASSERT_EQ(qe.size(), size_t(e.size()));
    for (const vector& v : qe.values()) EXPECT_EQ(v, vector::zero);
}


TEST(checkpoint, roundTripOfEveryField)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 1500; ++s) A.cloud->step();
    // A removal event for the ledger record
    A.ledger->removed(A.cloud->time(), A.cloud->particles(), 0);
    A.cloud->removeParticle(0);
    A.cloud->step();
    const fileName file = dir/"demState_rt.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict()), 0.25, 50, "0.25");
    const demCheckpoint::data d = demCheckpoint::read(file);

    const dem::particleStore& p = A.cloud->particles();
    ASSERT_EQ(d.size(), p.nOwned());
    for (label i = 0; i < p.nOwned(); ++i)
    {
        EXPECT_EQ(d.particles.id()[i], p.id()[i]);
        EXPECT_TRUE(same(d.particles.x()[i], p.x()[i]) && same(d.particles.U()[i], p.U()[i]));
        EXPECT_TRUE(same(d.particles.omega()[i], p.omega()[i]));
        EXPECT_TRUE(same(d.particles.f()[i], p.f()[i]) && same(d.particles.t()[i], p.t()[i]));
        EXPECT_EQ(d.particles.d()[i], p.d()[i]);
        EXPECT_EQ(d.particles.phase()[i], p.phase()[i]);
    }
    EXPECT_EQ(d.nextId, p.nextId());
    EXPECT_EQ(d.runTime, 0.25);
    EXPECT_EQ(d.timeIndex, 50);
    EXPECT_EQ(d.timeName, "0.25");
    const dem::demCloud::engineState s = A.cloud->checkpointState();
    EXPECT_EQ(d.engine.time, s.time);
    EXPECT_EQ(d.engine.step, s.step);
    EXPECT_EQ(d.engine.deltaT, s.deltaT);
    EXPECT_EQ(d.engine.skin, s.skin);
    EXPECT_EQ(d.engine.nBuilds, s.nBuilds);
    EXPECT_EQ(d.engine.pairIds, s.pairIds);
    ASSERT_EQ(d.engine.pairXi.size(), s.pairXi.size());
    for (size_t k = 0; k < s.pairXi.size(); ++k) EXPECT_TRUE(same(d.engine.pairXi[k], s.pairXi[k]));
    EXPECT_EQ(d.engine.wallIds, s.wallIds);
    EXPECT_EQ(d.engine.wallIndex, s.wallIndex);
    EXPECT_EQ(d.engine.wallFeature, s.wallFeature);
    ASSERT_EQ(d.engine.wallXi.size(), s.wallXi.size());
    for (size_t k = 0; k < s.wallXi.size(); ++k) EXPECT_TRUE(same(d.engine.wallXi[k], s.wallXi[k]));
    ASSERT_GT(s.pairXi.size(), 0u);
    ASSERT_GT(s.wallXi.size(), 0u);

    ASSERT_EQ(d.wallNames.size(), 5u);
    EXPECT_EQ(d.wallNames[0], "floor");
    ASSERT_EQ(d.phaseNames.size(), 2u);
    EXPECT_EQ(d.phaseNames[1], "b");
    EXPECT_EQ(d.phaseDensity[0], 2500);
    EXPECT_EQ(d.demPropertiesHash, demCheckpoint::hash(demCheckpoint::toText(dictFrom(caseDict()))));

    // Function states: the text is the writeState dictionary, at full
    // precision (the inserted mass and next diameter must round-trip)
    ASSERT_EQ(d.functions.size(), 1u);
    EXPECT_EQ(d.functions[0].first, "feed");
    {
        const unsigned prec = IOstream::defaultPrecision(17);
        dictionary fd;
        A.cloud->functions()[0].writeState(fd);
        IOstream::defaultPrecision(prec);
        EXPECT_EQ(d.functions[0].second, demCheckpoint::toText(fd));
    }

    // Ledger, exact
    ASSERT_TRUE(d.hasLedger);
    ASSERT_EQ(d.events.size(), 1u);
    EXPECT_EQ(d.events[0].id, A.ledger->events()[0].id);
    EXPECT_EQ(d.events[0].m, A.ledger->events()[0].m);
    for (label ph = 0; ph < 2; ++ph)
    {
        EXPECT_EQ(d.nInserted[ph], A.ledger->nInserted(ph));
        EXPECT_EQ(d.nRemoved[ph], A.ledger->nRemoved(ph));
        EXPECT_TRUE(d.mInserted[ph] == A.ledger->exactInserted(ph));
        EXPECT_TRUE(d.mRemoved[ph] == A.ledger->exactRemoved(ph));
    }

    // Restored: engine state, function state and ledger equal
    run B = restartRun(caseDict(), file);
    const dem::demCloud::engineState sb = B.cloud->checkpointState();
    EXPECT_EQ(sb.pairIds, s.pairIds);
    EXPECT_EQ(sb.wallIds, s.wallIds);
    EXPECT_EQ(sb.nBuilds, s.nBuilds);
    dictionary fa, fb;
    A.cloud->functions()[0].writeState(fa);
    B.cloud->functions()[0].writeState(fb);
    EXPECT_EQ(demCheckpoint::toText(fa), demCheckpoint::toText(fb));
    EXPECT_EQ(B.ledger->events().size(), 1u);
    EXPECT_TRUE(B.ledger->balanced(B.cloud->particles()));

    // A second write of the restored state is identical dataset by dataset
    const fileName file2 = dir/"demState_rt2.h5";
    demCheckpoint::write(file2, *B.cloud, B.ledger.get(), dictFrom(caseDict()), 0.25, 50, "0.25");
    const h5Io::file h1 = h5Io::file::open(file), h2 = h5Io::file::open(file2);
    for (const char* ds : {"/particles/x", "/particles/f", "/contacts/pair/xi", "/contacts/wall/xi", "/ledger/exactInserted"})
    {
        EXPECT_EQ(h1.attrInt(ds, "checksum"), h2.attrInt(ds, "checksum")) << ds;
    }
}


TEST(checkpoint, corruptFileDetectedAndFallback)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 200; ++s) A.cloud->step();
    const fileName good = demCheckpoint::fileFor(dir, "0.1");
    demCheckpoint::write(good, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    for (label s = 0; s < 200; ++s) A.cloud->step();
    const fileName later = demCheckpoint::fileFor(dir, "0.2");
    demCheckpoint::write(later, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    EXPECT_EQ(demCheckpoint::latestValid(dir), later);
    // No temporary left behind
    EXPECT_EQ(readDir(dir, fileName::FILE).size(), 2);

    // Truncated
    const fileName trunc = dir/"trunc.h5";
    {
        std::ifstream in(later, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream out(trunc, std::ios::binary);
        out.write(bytes.data(), bytes.size()/2);
    }
    std::string msg = errorOf([&]{ demCheckpoint::read(trunc); });
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
    EXPECT_NE(msg.find("trunc.h5"), std::string::npos) << msg;

    // Corrupted data: flip bytes inside /particles/x
    const fileName bad = dir/"bad.h5";
    cp(later, bad);
    haddr_t offset = 0;
    {
        hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        hid_t ds = H5Dopen2(f, "/particles/x", H5P_DEFAULT);
        offset = H5Dget_offset(ds);
        H5Dclose(ds);
        H5Fclose(f);
    }
    ASSERT_NE(offset, HADDR_UNDEF);
    {
        std::fstream io(bad, std::ios::binary | std::ios::in | std::ios::out);
        io.seekp(offset + 100);
        const char junk[4] = {'\x13', '\x37', '\x42', '\x7f'};
        io.write(junk, 4);
    }
    msg = errorOf([&]{ demCheckpoint::read(bad); });
    EXPECT_NE(msg.find("corrupt"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/particles/x"), std::string::npos) << msg;

    // Not HDF5 at all
    const fileName junkFile = dir/"junk.h5";
    {
        std::ofstream out(junkFile);
        out << "not a checkpoint\n";
    }
    msg = errorOf([&]{ demCheckpoint::read(junkFile); });
    EXPECT_NE(msg.find("HDF5"), std::string::npos) << msg;

    // Latest is corrupt: fall back to the previous complete one
    cp(trunc, later);
    EXPECT_EQ(demCheckpoint::latestValid(dir), good);
    cp(bad, later);
    EXPECT_EQ(demCheckpoint::latestValid(dir), good);
    // A crash mid-write leaves only a temporary, never a corrupt latest
    const fileName tmp = demCheckpoint::fileFor(dir, "0.3") + ".tmp123";
    cp(trunc, tmp);
    EXPECT_EQ(demCheckpoint::latestValid(dir), good);
}


TEST(checkpoint, retentionKeepsLatestComplete)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    const dictionary dict(dictFrom(caseDict()));
    std::set<std::string> complete;
    std::vector<fileName> written;
    for (label k = 1; k <= 5; ++k)
    {
        for (label s = 0; s < 20; ++s) A.cloud->step();
        const fileName f = demCheckpoint::fileFor(dir, Foam::name(0.1*k));
        demCheckpoint::write(f, *A.cloud, A.ledger.get(), dict);
        complete.insert(f);
        written.push_back(f);
    }
    // A checkpoint after the current time (an earlier, longer run)
    const fileName future = demCheckpoint::fileFor(dir, "0.9");
    cp(written[4], future);
    // The latest (0.5) is corrupt: it does not count as complete
    const fileName truncated = written[4];
    {
        std::ifstream in(future, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream out(truncated, std::ios::binary);
        out.write(bytes.data(), bytes.size()/2);
    }
    complete.erase(truncated);

    // keep 2 at t = 0.5, restarted from 0.1: 0.4 and 0.3 are the two
    // latest complete ones; 0.2 goes, 0.1 is protected, 0.9 is untouched
    // and the corrupt 0.5 is newer than the kept ones, so it stays
    const std::vector<fileName> deleted =
        demCheckpoint::purge(dir, 2, 0.5, written[0], complete);
    ASSERT_EQ(deleted.size(), 1u);
    EXPECT_EQ(deleted[0], written[1]);
    EXPECT_TRUE(isFile(written[0]));
    EXPECT_FALSE(isFile(written[1]));
    EXPECT_TRUE(isFile(written[2]));
    EXPECT_TRUE(isFile(written[3]));
    EXPECT_TRUE(isFile(truncated));
    EXPECT_TRUE(isFile(future));

    // keep 1: only 0.4 (and the protected 0.1, the newer 0.5 and 0.9)
    const std::vector<fileName> d2 =
        demCheckpoint::purge(dir, 1, 0.5, written[0], complete);
    ASSERT_EQ(d2.size(), 1u);
    EXPECT_EQ(d2[0], written[2]);
    EXPECT_TRUE(isFile(written[3]));
    // keep 0: keep all
    EXPECT_TRUE(demCheckpoint::purge(dir, 0, 0.5, fileName(), complete).empty());
    // Files not known complete are verified: a fresh set gives the same
    std::set<std::string> none;
    EXPECT_TRUE(demCheckpoint::purge(dir, 1, 0.5, written[0], none).empty());
    EXPECT_EQ(none.count(written[3]), 1u);
}


TEST(checkpoint, staleTemporaryRemovedAndDirectoryChecked)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    const fileName f = demCheckpoint::fileFor(dir, "0.1");
    demCheckpoint::write(f, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    // Left by a writer that was killed (no such process: pid above the
    // kernel's pid_max) and by a running one (this process)
    const fileName dead = f + ".tmp99999999";
    const fileName alive = f + ".tmp" + Foam::name(label(::getpid()));
    cp(f, dead);
    cp(f, alive);
    const std::vector<fileName> removed = demCheckpoint::removeStaleTmp(dir);
    ASSERT_EQ(removed.size(), 1u);
    EXPECT_EQ(removed[0], dead);
    EXPECT_FALSE(isFile(dead));
    EXPECT_TRUE(isFile(alive));
    EXPECT_TRUE(isFile(f));

    // A checkpoints path that is a file: the error says so
    const fileName notDir = dir/"checkpoints";
    {
        std::ofstream out(notDir);
        out << "x\n";
    }
    const std::string msg = errorOf([&]{ demCheckpoint::checkDirectory(notDir); });
    EXPECT_NE(msg.find("is not a directory"), std::string::npos) << msg;
    const std::string msg2 = errorOf
    (
        [&]
        {
            demCheckpoint::write
            (
                demCheckpoint::fileFor(notDir, "0.2"), *A.cloud,
                A.ledger.get(), dictFrom(caseDict())
            );
        }
    );
    EXPECT_NE(msg2.find("is not a directory"), std::string::npos) << msg2;
}


//- Run a command; its exit status and output (stdout and stderr)
int runCommand(const std::string& cmd, std::string& out)
{
    out.clear();
    FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!pipe) return -1;
    char buf[512];
    while (std::fgets(buf, sizeof(buf), pipe)) out += buf;
    const int rc = ::pclose(pipe);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}


TEST(checkpoint, pythonReaderVerifiesByDefaultOneLineErrors)
{
    const char* py = std::getenv("DPMFOAM_PYTHON");
    const char* root = std::getenv("DPMFOAM_DIR");
    const std::string reader =
        std::string(py ? py : "/usr/bin/python3") + " "
      + (root ? root : ".") + "/tools/python/demCheckpoint.py ";
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 50; ++s) A.cloud->step();
    const fileName good = demCheckpoint::fileFor(dir, "0.1");
    demCheckpoint::write(good, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    std::string out;
    ASSERT_EQ(runCommand(reader + good, out), 0) << out;
    EXPECT_NE(out.find("particles"), std::string::npos) << out;

    // Corrupt /particles/x: detected without any option, one line
    const fileName bad = dir/"bad.h5";
    cp(good, bad);
    haddr_t offset = 0;
    {
        hid_t f = H5Fopen(bad.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        hid_t ds = H5Dopen2(f, "/particles/x", H5P_DEFAULT);
        offset = H5Dget_offset(ds);
        H5Dclose(ds);
        H5Fclose(f);
    }
    {
        std::fstream io(bad, std::ios::binary | std::ios::in | std::ios::out);
        io.seekp(offset + 16);
        io.write("\x13\x37\x42\x7f", 4);
    }
    const auto oneLine = [](const std::string& s)
    {
        return std::count(s.begin(), s.end(), '\n') == 1
            && s.find("Traceback") == std::string::npos;
    };
    EXPECT_EQ(runCommand(reader + bad, out), 1) << out;
    EXPECT_TRUE(oneLine(out)) << out;
    EXPECT_NE(out.find("/particles/x"), std::string::npos) << out;
    EXPECT_NE(out.find("corrupt"), std::string::npos) << out;
    // --no-verify skips the checksums
    EXPECT_EQ(runCommand(reader + bad + " --no-verify", out), 0) << out;

    // Truncated, not HDF5, missing: one line each, naming the file
    const fileName trunc = dir/"trunc.h5";
    {
        std::ifstream in(good, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream o(trunc, std::ios::binary);
        o.write(bytes.data(), bytes.size()/2);
    }
    const fileName junk = dir/"junk.h5";
    {
        std::ofstream o(junk);
        o << "not a checkpoint\n";
    }
    for (const fileName& f : {trunc, junk, fileName(dir/"missing.h5")})
    {
        EXPECT_EQ(runCommand(reader + f, out), 1) << out;
        EXPECT_TRUE(oneLine(out)) << out;
        EXPECT_NE(out.find(f.name()), std::string::npos) << out;
    }
}


TEST(checkpoint, phaseMismatchRefused)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 50; ++s) A.cloud->step();
    const fileName file = dir/"demState_p.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict()));

    std::string msg = errorOf([&]{ restartRun(caseDict("coarse"), file); });
    EXPECT_NE(msg.find("'b'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'coarse'"), std::string::npos) << msg;

    // Density differs
    std::string other = caseDict();
    other.replace(other.find("density 2500"), 12, "density 2600");
    msg = errorOf([&]{ restartRun(other, file); });
    EXPECT_NE(msg.find("density"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'a'"), std::string::npos) << msg;
}


TEST(checkpoint, initialPackingIntoAnotherCase)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 300; ++s) A.cloud->step();
    const fileName file = dir/"demState_0.5.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    const dem::particleStore& pa = A.cloud->particles();
    label nB = 0;
    for (label i = 0; i < pa.nOwned(); ++i) nB += (pa.phase()[i] == 1);

    // Another case: phases in the other order, one wall, no injection
    const std::string c = " restitution 0.5; friction 0.5; kn 200; ";
    const std::string other =
        "contactModel linearSpringDashpot;"
        "phases { b { density 2500;" + c + "} a { density 2500;" + c + "} }"
        "wallMaterials { steel {" + c + "} }"
        "walls { floor { type plane; point (0 0 -1e-3); normal (0 0 1); material steel; } }";
    dem::demCloud B(dictFrom(other), vector(0, 0, -9.81));
    const label n = demCheckpoint::addPacking
    (
        dictFrom("file \"" + file + "\"; offset (0 0 1e-3);"), B
    );
    EXPECT_EQ(n, pa.nOwned());
    const dem::particleStore& pb = B.particles();
    label nBinB = 0;
    for (label i = 0; i < pb.nOwned(); ++i) nBinB += (pb.phase()[i] == 0);
    EXPECT_EQ(nBinB, nB) << "phases not mapped by name";
    EXPECT_EQ(pb.x()[0].z(), pa.x()[0].z() + 1e-3);
    EXPECT_EQ(pb.d()[0], pa.d()[0]);
    for (label s = 0; s < 10; ++s) B.step();

    // Only phase a
    dem::demCloud C(dictFrom(other), vector(0, 0, -9.81));
    EXPECT_EQ
    (
        demCheckpoint::addPacking(dictFrom("file \"" + file + "\"; phases (a);"), C),
        pa.nOwned() - nB
    );

    // A case without phase b is refused, naming it
    const std::string onlyA =
        "contactModel linearSpringDashpot;"
        "phases { a { density 2500;" + c + "} } wallMaterials { steel {" + c + "} }";
    dem::demCloud D(dictFrom(onlyA), Zero);
    const std::string msg = errorOf([&]{ demCheckpoint::addPacking(dictFrom("file \"" + file + "\";"), D); });
    EXPECT_NE(msg.find("'b'"), std::string::npos) << msg;
}


TEST(checkpoint, fromFileDiametersFromHdf5)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 20; ++s) A.cloud->step();
    const fileName file = dir/"demState_psd.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    const dem::particleStore& p = A.cloud->particles();

    auto psd = psdModel::New(dictFrom("type fromFile; file \"" + file + "\"; phase b;"));
    EXPECT_EQ(psd->minDiameter(), 1.6e-3);
    EXPECT_EQ(psd->maxDiameter(), 1.6e-3);
    auto all = psdModel::New(dictFrom("type fromFile; file \"" + file + "\";"));
    scalar dMin = GREAT;
    for (label i = 0; i < p.nOwned(); ++i) dMin = min(dMin, p.d()[i]);
    EXPECT_EQ(all->minDiameter(), dMin);

    const std::string msg = errorOf([&]{ psdModel::New(dictFrom("type fromFile; file \"" + file + "\"; phase c;")); });
    EXPECT_NE(msg.find("'c'"), std::string::npos) << msg;
}


TEST(checkpoint, writeCost1e5Particles)
{
    const std::string c = " restitution 0.5; friction 0.5; kn 200; ";
    const dictionary dict(dictFrom
    (
        "contactModel linearSpringDashpot; timeStep 1e-6;"
        "phases { a { density 2500;" + c + "} }"
    ));
    dem::demCloud cloud(dict, Zero);
    const label n = 100000;
    for (label i = 0; i < n; ++i)
    {
        cloud.addParticle
        (
            vector(1.1e-3*(i % 50), 1.1e-3*((i/50) % 50), 1.1e-3*(i/2500)),
            Zero, 1e-3, 0
        );
    }
    cloud.step();
    const fileName dir = tempDir();
    clockTime clock;
    demCheckpoint::write(dir/"big.h5", cloud, nullptr, dict);
    const scalar tWrite = clock.timeIncrement();
    const demCheckpoint::data d = demCheckpoint::read(dir/"big.h5");
    const scalar tRead = clock.timeIncrement();
    EXPECT_EQ(d.size(), n);
    std::cout << "[ checkpoint ] " << n << " particles, " << d.engine.pairXi.size()
        << " pair histories: write " << 1e3*tWrite << " ms, read "
        << 1e3*tRead << " ms, " << fileSize(dir/"big.h5")/1e6 << " MB" << std::endl;
}



TEST(checkpoint, keyedChecksumIndependentOfRowOrder)
{
    // Rows of 3 words keyed by ids: any permutation of the rows (with
    // their keys) has the same checksum; a value moved to another row, a
    // changed key or a changed bit has another
    const std::vector<std::int64_t> ids{7, 2, 11, 5};
    const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    const std::vector<std::uint64_t> k(h5Io::rowKeys(4, {{ids.data(), 1}}));
    EXPECT_EQ(k[0], 7u);
    const std::uint64_t c = h5Io::checksumRows(x.data(), 4, 3, k.data());
    const std::vector<size_t> perm{2, 0, 3, 1};
    std::vector<double> xp;
    std::vector<std::uint64_t> kp;
    for (const size_t r : perm)
    {
        xp.insert(xp.end(), x.begin() + 3*r, x.begin() + 3*r + 3);
        kp.push_back(k[r]);
    }
    EXPECT_EQ(h5Io::checksumRows(xp.data(), 4, 3, kp.data()), c);
    // Summed over slices (processors) in any order
    EXPECT_EQ
    (
        h5Io::checksumRows(xp.data() + 6, 2, 3, kp.data() + 2)
      + h5Io::checksumRows(xp.data(), 2, 3, kp.data()),
        c
    );
    std::vector<double> swapped(x);
    std::swap(swapped[0], swapped[3]);
    EXPECT_NE(h5Io::checksumRows(swapped.data(), 4, 3, k.data()), c);
    std::vector<std::uint64_t> k2(k);
    k2[1] += 1;
    EXPECT_NE(h5Io::checksumRows(x.data(), 4, 3, k2.data()), c);
    // With dense keys 0..N-1 in order it is the positional checksum
    const std::vector<std::uint64_t> dense{0, 1, 2, 3};
    EXPECT_EQ(h5Io::checksumRows(x.data(), 4, 3, dense.data()), h5Io::checksum(x.data(), 8*x.size()));
    // Pair keys fold the two ids: (a, b) and (b, a) differ
    const std::vector<std::int64_t> ab{3, 9}, ba{9, 3};
    EXPECT_NE(h5Io::rowKeys(1, {{ab.data(), 2}})[0], h5Io::rowKeys(1, {{ba.data(), 2}})[0]);
    EXPECT_EQ(h5Io::rowKeys(1, {{ab.data(), 2}})[0], h5Io::mix(3) ^ 9u);
}


TEST(checkpoint, rowDatasetsKeyedAndPairsFromTheSmallerId)
{
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 1500; ++s) A.cloud->step();
    const fileName file = dir/"demState_keys.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    const h5Io::file h = h5Io::file::open(file);
    EXPECT_EQ(h.attrInt("/", "formatVersion"), 2);
    for (const char* ds : {"/particles/x", "/particles/id", "/particles/phase", "/contacts/pair/xi"})
    {
        EXPECT_EQ(h.attrString(ds, "checksumKey"), "id") << ds;
    }
    EXPECT_EQ(h.attrString("/contacts/wall/xi", "checksumKey"), "id wall feature");
    EXPECT_FALSE(h.hasAttr("/ledger/nInserted", "checksumKey"));
    // The keyed checksum of /particles/x from the ids, as the reader does
    const std::vector<double> x = h.readDoubles("/particles/x", 3);
    const std::vector<std::int64_t> ids = h.readInts("/particles/id", 1);
    const std::vector<std::uint64_t> k(ids.begin(), ids.end());
    EXPECT_EQ
    (
        std::uint64_t(h.attrInt("/particles/x", "checksum")),
        h5Io::checksumRows(x.data(), ids.size(), 3, k.data())
    );
    // Every pair saved from its smaller id
    const std::vector<std::int64_t> pairs = h.readInts("/contacts/pair/id", 2);
    ASSERT_GT(pairs.size(), 0u);
    for (size_t r = 0; r < pairs.size()/2; ++r) EXPECT_LT(pairs[2*r], pairs[2*r + 1]);
    // One dataset in memory at a time: the file verifies
    std::string why;
    EXPECT_TRUE(demCheckpoint::valid(file, why)) << why;
}


TEST(checkpoint, readsFormatVersion1)
{
    // A file of version 1 (every checksum positional, no checksumKey):
    // rewrite the row datasets' checksums the old way
    const fileName dir = tempDir();
    run A = makeRun(caseDict());
    for (label s = 0; s < 300; ++s) A.cloud->step();
    const fileName file = dir/"demState_v1.h5";
    demCheckpoint::write(file, *A.cloud, A.ledger.get(), dictFrom(caseDict()));
    const demCheckpoint::data d2 = demCheckpoint::read(file);
    {
        hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        for
        (
            const char* ds
          : {
                "/particles/id", "/particles/x", "/particles/U", "/particles/omega",
                "/particles/f", "/particles/t", "/particles/d", "/particles/phase",
                "/contacts/pair/id", "/contacts/pair/xi", "/contacts/wall/id",
                "/contacts/wall/wall", "/contacts/wall/feature", "/contacts/wall/xi"
            }
        )
        {
            hid_t id = H5Dopen2(f, ds, H5P_DEFAULT);
            hid_t sp = H5Dget_space(id);
            const hssize_t n = H5Sget_simple_extent_npoints(sp);
            // The words as stored: float64 or int64
            std::vector<std::int64_t> w(n);
            hid_t type = H5Dget_type(id);
            const bool isFloat = H5Tget_class(type) == H5T_FLOAT;
            H5Tclose(type);
            H5Dread
            (
                id, isFloat ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64,
                H5S_ALL, H5S_ALL, H5P_DEFAULT, w.data()
            );
            const std::int64_t c = std::int64_t(h5Io::checksum(w.data(), 8*n));
            H5Adelete(id, "checksumKey");
            hid_t a = H5Aopen(id, "checksum", H5P_DEFAULT);
            H5Awrite(a, H5T_NATIVE_INT64, &c);
            H5Aclose(a);
            H5Sclose(sp);
            H5Dclose(id);
        }
        const std::int64_t v1 = 1;
        hid_t a = H5Aopen(f, "formatVersion", H5P_DEFAULT);
        H5Awrite(a, H5T_NATIVE_INT64, &v1);
        H5Aclose(a);
        H5Fclose(f);
    }
    const demCheckpoint::data d1 = demCheckpoint::read(file);
    ASSERT_EQ(d1.size(), d2.size());
    for (label i = 0; i < d1.size(); ++i)
    {
        EXPECT_EQ(d1.particles.id()[i], d2.particles.id()[i]);
        EXPECT_TRUE(same(d1.particles.x()[i], d2.particles.x()[i]));
    }
    EXPECT_EQ(d1.engine.pairIds, d2.engine.pairIds);
    std::string why;
    EXPECT_TRUE(demCheckpoint::valid(file, why)) << why;
    // ... and a changed value fails the positional checksum
    {
        hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        hid_t id = H5Dopen2(f, "/particles/d", H5P_DEFAULT);
        std::vector<double> v(d1.size());
        H5Dread(id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        v[0] *= 1.5;
        H5Dwrite(id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        H5Dclose(id);
        H5Fclose(f);
    }
    EXPECT_FALSE(demCheckpoint::valid(file, why));
    EXPECT_NE(why.find("/particles/d"), std::string::npos) << why;
}


TEST(checkpoint, fromFileReadsAnotherHdf5File)
{
    // Not a checkpoint: the dataset read without a checksum; 'phase'
    // needs a checkpoint
    const fileName file = tempDir()/"other.h5";
    {
        hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        const hsize_t n = 3;
        hid_t sp = H5Screate_simple(1, &n, nullptr);
        hid_t ds = H5Dcreate2(f, "/dia", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        const double d[3] = {1e-3, 2e-3, 1.5e-3};
        H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d);
        H5Dclose(ds);
        H5Sclose(sp);
        H5Fclose(f);
    }
    auto psd = psdModel::New(dictFrom("type fromFile; file \"" + file + "\"; dataset \"/dia\";"));
    EXPECT_EQ(psd->minDiameter(), 1e-3);
    EXPECT_EQ(psd->maxDiameter(), 2e-3);
    const std::string msg = errorOf
    (
        [&]{ psdModel::New(dictFrom("type fromFile; file \"" + file + "\"; dataset \"/dia\"; phase a;")); }
    );
    EXPECT_NE(msg.find("checkpoint"), std::string::npos) << msg;
}
