// Tests of libcoupling: particleLocator against polyMesh::findCell,
// exact round trips lagrangianCloudWriter -> cloudReader (ascii, binary,
// compressed ascii), ParaView's readers on the output (readWithVtk.py),
// the vtk collection on restart, and the cost for 1e5 particles.
#include "particleLocator.H"
#include "lagrangianCloudWriter.H"
#include "vtkCloudWriter.H"
#include "cloudReader.H"
#include <numeric>
#include "demCloud.H"
#include "IOField.H"
#include "IStringStream.H"
#include "cloud.H"
#include "Time.H"
#include "polyMesh.H"
#include "OSspecific.H"
#include <gtest/gtest.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>

using namespace Foam;

namespace
{

//- A case in a fresh temp dir with a blockMesh box [0 1]x[0 .5]x[0 .25]
class testCase
{
public:

    fileName dir;
    std::unique_ptr<Time> runTime;
    std::unique_ptr<polyMesh> mesh;

    testCase
    (
        const std::string& format,
        const std::string& compression,
        const label nx, const label ny, const label nz
    )
    {
        char tmpl[] = "/tmp/couplingTestXXXXXX";
        dir = mkdtemp(tmpl);
        mkDir(dir/"system");
        std::ofstream(dir/"system/controlDict")
            << "FoamFile { version 2.0; format ascii; class dictionary;"
               " object controlDict; }\n"
               "application none; startFrom startTime; startTime 0;"
               " stopAt endTime; endTime 1; deltaT 0.05;"
               " writeControl timeStep; writeInterval 1;"
               " writeFormat " << format << "; writePrecision 17;"
               " writeCompression " << compression << ";"
               " timeFormat general; timePrecision 6;\n";
        std::ofstream(dir/"system/blockMeshDict")
            << "FoamFile { version 2.0; format ascii; class dictionary;"
               " object blockMeshDict; }\n"
               "convertToMeters 1;\n"
               "vertices ((0 0 0) (1 0 0) (1 0.5 0) (0 0.5 0)"
               " (0 0 0.25) (1 0 0.25) (1 0.5 0.25) (0 0.5 0.25));\n"
               "blocks (hex (0 1 2 3 4 5 6 7) (" << nx << ' ' << ny << ' '
            << nz << ") simpleGrading (1 1 1));\n"
               "edges ();\n"
               "boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5)"
               " (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );\n";
        const std::string cmd
        (
            "cd " + dir + " && blockMesh > log.blockMesh 2>&1"
        );
        if (std::system(cmd.c_str()) != 0)
        {
            throw std::runtime_error("blockMesh failed in " + dir);
        }
        runTime.reset
        (
            new Time
            (
                Time::controlDictName,
                fileName(dir.path()),
                fileName(dir.name())
            )
        );
        mesh.reset
        (
            new polyMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion,
                    runTime->timeName(),
                    *runTime,
                    IOobject::MUST_READ
                )
            )
        );
    }

    ~testCase()
    {
        mesh.reset();
        runTime.reset();
        rmDir(dir);
    }
};


dictionary dictFrom(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}


//- A cloud with phases a (2500 kg/m3) and b (7800 kg/m3)
std::unique_ptr<dem::demCloud> makeCloud()
{
    const std::string common
    (
        " restitution 0.5; friction 0.3; kn 1000; youngsModulus 5e7;"
        " poissonsRatio 0.3; "
    );
    return std::unique_ptr<dem::demCloud>
    (
        new dem::demCloud
        (
            dictFrom
            (
                "contactModel linearSpringDashpot;"
                "phases { a { density 2500;" + common + "}"
                " b { density 7800;" + common + "} }"
                "wallMaterials { steel {" + common + "} }"
            ),
            Zero
        )
    );
}


//- n random particles in a box 10% larger than the mesh (some outside),
//  ids 3 + 7 i, the last near labelMax
void fill(dem::particleStore& p, const label n, const unsigned seed = 1)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (label i = 0; i < n; ++i)
    {
        const vector x(1.2*u(gen) - 0.1, 0.6*u(gen) - 0.05, 0.25*u(gen));
        const vector U(u(gen) - 0.5, u(gen) - 0.5, u(gen) - 0.5);
        const vector w(100*u(gen), -50*u(gen), 10*u(gen));
        const label phase = i % 2;
        const dem::particleStore::idType id =
            (i == n - 1 ? dem::particleStore::idType(2147483000) : 3 + 7*i);
        p.addWithId
        (
            x, U, w, 1e-3*(1 + u(gen)), phase, (phase ? 7800 : 2500), id
        );
    }
}


double msSince(const std::chrono::steady_clock::time_point& t0)
{
    return std::chrono::duration<double, std::milli>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}


std::string python()
{
    const char* py = std::getenv("DPMFOAM_PYTHON");
    return py ? py : "/usr/bin/python3";
}


std::string script()
{
    const char* dir = std::getenv("DPMFOAM_DIR");
    return std::string(dir ? dir : ".")
        + "/tests/unit/couplingTest/readWithVtk.py";
}


//- Write with both writers at t = 0.1, read back, compare every field,
//  run the VTK readers
void roundTrip(const std::string& format, const std::string& compression)
{
    testCase c(format, compression, 20, 10, 5);
    const polyMesh& mesh = *c.mesh;
    c.runTime->setTime(0.1, 2);

    dem::particleStore p;
    fill(p, 500);
    const label n = p.nOwned();

    particleLocator locator(mesh);
    labelList cells;
    const label nOut = locator.locate(p, cells);
    ASSERT_GT(nOut, 0);
    ASSERT_LT(nOut, n);

    lagrangianCloudWriter writer(locator, "demCloud");
    const fileName cloudDir = writer.write(p, cells);
    EXPECT_EQ(cloudDir, c.dir/"0.1/lagrangian/demCloud");

    vtkCloudWriter vtkWriter(*c.runTime, "demCloud", wordList({"a", "b"}));
    const fileName vtp = vtkWriter.write(p);
    EXPECT_EQ(vtp, c.dir/"VTK/demCloud/demCloud_2.vtp");
    EXPECT_TRUE(isFile(vtp));

    ASSERT_TRUE(cloudReader::found(mesh, "demCloud"));
    EXPECT_FALSE(cloudReader::found(mesh, "otherCloud"));
    cloudReader in(mesh, "demCloud", "0.1");
    ASSERT_EQ(in.size(), n);

    IOField<label> inMesh
    (
        IOobject
        (
            "inMesh", "0.1", cloud::prefix/"demCloud", mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    ASSERT_EQ(inMesh.size(), n);

    for (label i = 0; i < n; ++i)
    {
        EXPECT_EQ(in.particles().x()[i], p.x()[i]) << i;
        EXPECT_EQ(in.particles().U()[i], p.U()[i]) << i;
        EXPECT_EQ(in.particles().omega()[i], p.omega()[i]) << i;
        EXPECT_EQ(in.particles().d()[i], p.d()[i]) << i;
        EXPECT_EQ(in.particles().phase()[i], p.phase()[i]) << i;
        EXPECT_EQ(in.particles().id()[i], p.id()[i]) << i;

        const label celli = mesh.findCell(p.x()[i]);
        EXPECT_EQ(cells[i], celli) << i;
        EXPECT_EQ(inMesh[i], label(celli >= 0)) << i;
        EXPECT_EQ
        (
            in.cells()[i],
            celli >= 0 ? celli : locator.nearestCell(p.x()[i])
        ) << i;
    }
    EXPECT_EQ(in.maxId(), 2147483000);

    // Restart: re-add with ids into an engine
    auto demCloud = makeCloud();
    in.addTo(demCloud->particles(), demCloud->materials());
    const dem::particleStore& q = demCloud->particles();
    ASSERT_EQ(q.nOwned(), n);
    for (label i = 0; i < n; ++i)
    {
        EXPECT_EQ(q.id()[i], p.id()[i]);
        EXPECT_EQ(q.x()[i], p.x()[i]);
        EXPECT_DOUBLE_EQ(q.m()[i], p.m()[i]);
    }

    // ParaView's readers
    const fileName expected(c.dir/"expected.txt");
    {
        std::ofstream os(expected);
        os.precision(17);
        os  << n << '\n';
        for (label i = 0; i < n; ++i)
        {
            os  << p.id()[i] << ' ' << p.d()[i] << '\n';
        }
    }
    const std::string cmd
    (
        python() + ' ' + script() + ' ' + c.dir + " 0.1 demCloud "
      + vtp + ' ' + expected
    );
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

} // End anonymous namespace


TEST(particleLocator, matchesFindCellAndUsesSeeds)
{
    testCase c("ascii", "off", 20, 10, 5);
    const polyMesh& mesh = *c.mesh;

    dem::particleStore p;
    fill(p, 2000);
    const label n = p.nOwned();

    particleLocator locator(mesh);
    labelList cells;
    label nOut = locator.locate(p, cells);
    ASSERT_EQ(cells.size(), n);
    label nOutExpected = 0;
    for (label i = 0; i < n; ++i)
    {
        const label celli = mesh.findCell(p.x()[i]);
        EXPECT_EQ(cells[i], celli) << i;
        nOutExpected += (celli < 0);
    }
    EXPECT_EQ(nOut, nOutExpected);
    EXPECT_GT(nOut, 0);
    EXPECT_EQ(locator.nSeedHits() + locator.nWalkHits(), 0);
    EXPECT_LE(locator.nTreeSearches(), n);

    // Move by up to 0.4 cells: seeds and their neighbours find nearly all
    std::mt19937 gen(2);
    std::uniform_real_distribution<double> u(-0.02, 0.02);
    for (label i = 0; i < n; ++i)
    {
        p.x()[i] += vector(u(gen), u(gen), 0.5*u(gen));
    }
    nOut = locator.locate(p, cells);
    nOutExpected = 0;
    for (label i = 0; i < n; ++i)
    {
        const label celli = mesh.findCell(p.x()[i]);
        EXPECT_EQ(cells[i], celli) << i;
        nOutExpected += (celli < 0);
    }
    EXPECT_EQ(nOut, nOutExpected);
    EXPECT_GT(locator.nSeedHits(), n/3);
    EXPECT_GT(locator.nSeedHits() + locator.nWalkHits(), n - nOut - n/20);

    // Stale or wrong seeds are harmless
    for (label i = 0; i < n; ++i)
    {
        cells[i] = (i*37) % mesh.nCells();
    }
    cells[0] = mesh.nCells() + 5;
    locator.locate(p, cells);
    for (label i = 0; i < n; ++i)
    {
        EXPECT_EQ(cells[i], mesh.findCell(p.x()[i]));
    }
}


// The cell as a particle field: it follows removal and reordering, so
// every particle still inside its cell is a seed hit after them
TEST(particleLocator, cellFieldFollowsTheParticles)
{
    testCase c("ascii", "off", 20, 10, 5);
    const polyMesh& mesh = *c.mesh;
    dem::particleStore p;
    fill(p, 2000);
    particleLocator locator(mesh);
    const label nOut = locator.locate(p);
    const dem::particleField<label>& cell = particleLocator::cellField(p);
    for (label i = 0; i < p.nOwned(); ++i)
    {
        EXPECT_EQ(cell.values()[i], mesh.findCell(p.x()[i])) << i;
    }
    for (label k = 0; k < 100; ++k) p.remove(3*k);
    labelList order(p.nOwned());
    for (label k = 0; k < order.size(); ++k) order[k] = (7*k + 3) % order.size();
    ASSERT_EQ(std::gcd(label(7), label(order.size())), 1) << "not a permutation";
    p.reorder(order);
    const label nOut2 = locator.locate(p);
    label nIn = 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        EXPECT_EQ(cell.values()[i], mesh.findCell(p.x()[i])) << i;
        nIn += (cell.values()[i] >= 0);
    }
    EXPECT_LE(nOut2, nOut);
    EXPECT_EQ(locator.nSeedHits(), nIn);
    EXPECT_EQ(locator.nWalkHits(), 0);
}


TEST(lagrangianCloudWriter, asciiRoundTripAndParaView)
{
    roundTrip("ascii", "off");
}


TEST(lagrangianCloudWriter, binaryRoundTripAndParaView)
{
    roundTrip("binary", "off");
}


TEST(lagrangianCloudWriter, compressedAsciiRoundTripAndParaView)
{
    // v1912 turns compression off for binary; ascii + gzip is tested
    roundTrip("ascii", "on");
}


TEST(lagrangianCloudWriter, badInput)
{
    testCase c("ascii", "off", 4, 2, 1);
    particleLocator locator(*c.mesh);
    dem::particleStore p;
    fill(p, 10);
    labelList cells(5, -1);
    lagrangianCloudWriter writer(locator);
    EXPECT_THROW(writer.write(p, cells), Foam::error);
    EXPECT_THROW
    (
        lagrangianCloudWriter(locator, dictFrom("cloudName \"\";")),
        Foam::IOerror
    );
}


TEST(vtkCloudWriter, collectionKeptOnRestart)
{
    testCase c("ascii", "off", 4, 2, 1);
    Time& runTime = *c.runTime;
    dem::particleStore p;
    fill(p, 50);

    auto countEntries = [&]()
    {
        std::ifstream is(c.dir/"VTK/demCloud.pvd");
        std::string line;
        label k = 0;
        while (std::getline(is, line))
        {
            k += (line.find("<DataSet") != std::string::npos);
        }
        return k;
    };

    {
        vtkCloudWriter w(runTime, dictFrom("compressionLevel 5;"));
        for (label k = 1; k <= 3; ++k)
        {
            runTime.setTime(0.05*k, k);
            w.write(p);
        }
        EXPECT_EQ(w.entries().size(), 3u);
        EXPECT_EQ(countEntries(), 3);
        EXPECT_TRUE(isFile(c.dir/"VTK/demCloud/demCloud_3.vtp"));
        // Rewriting a time replaces its entry
        w.write(p);
        EXPECT_EQ(countEntries(), 3);
    }

    // Restart from 0.1: 0.15 is dropped, 0.05 and 0.1 kept
    runTime.setTime(0.1, 2);
    vtkCloudWriter w(runTime);
    ASSERT_EQ(w.entries().size(), 2u);
    EXPECT_DOUBLE_EQ(w.entries()[0].time, 0.05);
    EXPECT_EQ(w.entries()[1].file, fileName("demCloud/demCloud_2.vtp"));
    runTime.setTime(0.12, 3);
    w.write(p);
    EXPECT_EQ(countEntries(), 3);
    EXPECT_DOUBLE_EQ(w.entries()[2].time, 0.12);

    EXPECT_THROW
    (
        vtkCloudWriter(runTime, dictFrom("compressionLevel 0;")),
        Foam::IOerror
    );
    EXPECT_THROW
    (
        vtkCloudWriter(runTime, "demCloud", wordList(), 10),
        Foam::error
    );
}


TEST(coupling, cost1e5)
{
    const label n = 100000;
    for (const std::string format : {"ascii", "binary"})
    {
        testCase c(format, "off", 40, 20, 10);
        c.runTime->setTime(0.1, 1);
        dem::particleStore p;
        fill(p, n);

        auto t0 = std::chrono::steady_clock::now();
        particleLocator locator(*c.mesh);
        labelList cells;
        locator.locate(p, cells);
        const double tFirst = msSince(t0);

        for (label i = 0; i < n; ++i)
        {
            p.x()[i] += vector(0.003, -0.002, 0.001);
        }
        t0 = std::chrono::steady_clock::now();
        locator.locate(p, cells);
        const double tSeeded = msSince(t0);

        t0 = std::chrono::steady_clock::now();
        lagrangianCloudWriter(locator).write(p, cells);
        const double tLag = msSince(t0);

        t0 = std::chrono::steady_clock::now();
        cloudReader in(*c.mesh, "demCloud");
        const double tRead = msSince(t0);
        EXPECT_EQ(in.size(), n);

        vtkCloudWriter vtkWriter(*c.runTime);
        t0 = std::chrono::steady_clock::now();
        vtkWriter.write(p);
        const double tVtk = msSince(t0);

        std::printf
        (
            "[ cost     ] %ld particles, %ld cells, %s: locate first %.1f ms"
            " (seed hits %ld, walk %ld, tree %ld), locate seeded %.1f ms,"
            " lagrangian write %.1f ms, read %.1f ms, vtp write %.1f ms\n",
            long(n), long(c.mesh->nCells()), format.c_str(), tFirst,
            long(locator.nSeedHits()), long(locator.nWalkHits()),
            long(locator.nTreeSearches()), tSeeded, tLag, tRead, tVtk
        );
    }
}
