// Bad input stops with a FatalIOError (or FatalError for programmatic
// calls) whose message names the keyword and the dictionary.
#include "demTestTools.H"
#include "demDictRead.H"
#include <cstdint>
#include <cstring>
#include <fstream>

using namespace demTest;

namespace
{
// The message of the error thrown by constructing a cloud from s
std::string errorOf(const std::string& s, const fileName& surfDir = fileName::null)
{
    try
    {
        makeCloud(s, Zero, surfDir);
    }
    catch (const Foam::error& err)
    {
        return err.message();
    }
    return "";
}

const std::string lawAndWall =
    "contactModel linearSpringDashpot;"
    " wallMaterials { steel { kn 100; restitution 0.5; friction 0.3; } }";
}


TEST(badInput, restitutionOutsideRange)
{
    for (const char* e : {"0", "1.5", "-0.2"})
    {
        const std::string msg = errorOf
        (
            lawAndWall + " phases { a { density 2500; kn 100; restitution "
          + e + "; friction 0.3; } }"
        );
        EXPECT_NE(msg.find("restitution"), std::string::npos) << msg;
        EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
    }
}


TEST(badInput, negativeFriction)
{
    const std::string msg = errorOf
    (
        lawAndWall + " phases { a { density 2500; kn 100; restitution 0.5;"
        " friction -0.1; } }"
    );
    EXPECT_NE(msg.find("friction"), std::string::npos) << msg;
}


TEST(badInput, missingKeyword)
{
    const std::string msg = errorOf
    (
        lawAndWall + " phases { a { kn 100; restitution 0.5; friction 0.3; } }"
    );
    EXPECT_NE(msg.find("density"), std::string::npos) << msg;
    const std::string msg2 = errorOf
    (
        "phases { a { density 1; kn 100; restitution 0.5; friction 0.3; } }"
    );
    EXPECT_NE(msg2.find("contactModel"), std::string::npos) << msg2;
}


TEST(badInput, unknownPhaseOrMaterial)
{
    const std::string base =
        lawAndWall + " phases { a { density 2500; kn 100; restitution 0.5;"
        " friction 0.3; } }";
    const std::string msg = errorOf
    (
        base + " interactions { a-glass { restitution 0.4; } }"
    );
    EXPECT_NE(msg.find("glass"), std::string::npos) << msg;
    const std::string msg2 = errorOf
    (
        base + " walls { w { type plane; point (0 0 0); normal (0 0 1);"
        " material wood; } }"
    );
    EXPECT_NE(msg2.find("wood"), std::string::npos) << msg2;
}


TEST(badInput, zeroOrNegativeDiameter)
{
    auto cloud = makeCloud(materials("linearSpringDashpot", 0.5, 0.3));
    EXPECT_THROW(cloud->addParticle(Zero, Zero, 0, 0), Foam::error);
    EXPECT_THROW(cloud->addParticle(Zero, Zero, -1e-3, 0), Foam::error);
    EXPECT_THROW(cloud->addParticle(Zero, Zero, 1e-3, 5), Foam::error);
}


TEST(badInput, unreadableStl)
{
    const std::string msg = errorOf
    (
        materials("linearSpringDashpot", 0.5, 0.3)
      + " walls { hopper { type triSurface; file \"missing.stl\";"
        " material steel; } }",
        "/nonexistent"
    );
    EXPECT_NE(msg.find("missing.stl"), std::string::npos) << msg;
}


TEST(badInput, lawNeedsItsProperties)
{
    // Hertz without youngsModulus
    const std::string msg = errorOf
    (
        "contactModel hertzMindlin;"
        " phases { a { density 2500; kn 100; restitution 0.5; friction 0.3; } }"
    );
    EXPECT_NE(msg.find("youngsModulus"), std::string::npos) << msg;
}


TEST(badInput, implausiblePhysicalQuantities)
{
    // Each in range would overflow or hang later (collision time of a
    // 1e300 density, a 1e30 spring's step): out of range, named
    const std::string phase =
        " restitution 0.5; friction 0.3; } }";
    const struct { const char* entry; const char* key; } cases[] =
    {
        {"density 1e300; kn 100;", "density"},
        {"density 0; kn 100;", "density"},
        {"density 2500; kn 1e30;", "kn"},
        {"density 2500; kn -1;", "kn"},
        {"density 2500; kn 100; kt 1e40;", "kt"},
        {"density 2500; kn 100; ktRatio 1e5;", "ktRatio"},
    };
    for (const auto& c : cases)
    {
        const std::string msg = errorOf
        (
            lawAndWall + " phases { a { " + c.entry + phase
        );
        EXPECT_NE(msg.find(c.key), std::string::npos) << c.entry << ": " << msg;
        EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
    }
    const std::string base =
        lawAndWall + " phases { a { density 2500; kn 100;" + phase;
    for (const char* e : {"collisionTimeRatio 1e9;", "timeStep 10;", "skin 5;"})
    {
        const std::string msg = errorOf(base + " " + e);
        const std::string key(std::string(e).substr(0, std::string(e).find(' ')));
        EXPECT_NE(msg.find(key), std::string::npos) << e << ": " << msg;
    }
}


TEST(badInput, misspeltKeywordNamesNearest)
{
    const std::string msg = errorOf
    (
        lawAndWall + " phases { a { density 2500; kn 100; ktratio 0.3;"
        " restitution 0.5; friction 0.3; } }"
    );
    EXPECT_NE(msg.find("ktratio"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'ktRatio'"), std::string::npos) << msg;
    const std::string msg2 = errorOf
    (
        "contactModel linearSpringDashpot;"
        " wallMaterials { steel { kn 100; restitution 0.5; frcition 0.3; } }"
        " phases { a { density 2500; kn 100; restitution 0.5; friction 0.3; } }"
    );
    EXPECT_NE(msg2.find("did you mean 'friction'"), std::string::npos) << msg2;
    EXPECT_EQ(dem::editDistance("colisionTimeRatio", "collisionTimeRatio"), 1);
    EXPECT_EQ(dem::editDistance("ktratio", "ktRatio"), 0);
    EXPECT_EQ(dem::editDistance("abc", ""), 3);
}


TEST(badInput, garbageOrTruncatedStlNamesFileAndWall)
{
    char tmpl[] = "/tmp/badStlXXXXXX";
    const fileName dir(mkdtemp(tmpl));
    const auto writeBytes = [&](const word& name, const std::string& bytes)
    {
        std::ofstream out(dir/name, std::ios::binary);
        out.write(bytes.data(), bytes.size());
    };
    std::string garbage(20000, '\0');
    std::uint64_t state = 12345;
    for (char& c : garbage)
    {
        state = state*6364136223846793005ULL + 1442695040888963407ULL;
        c = char(state >> 56);
    }
    writeBytes("garbage.stl", garbage);
    // Header claims 1e9 triangles, the file holds 2
    std::string counted(84 + 100, '\0');
    const std::uint32_t n = 1000000000u;
    std::memcpy(&counted[80], &n, 4);
    writeBytes("tooMany.stl", counted);
    writeBytes("short.stl", "abc");
    writeBytes("asciiJunk.stl", std::string("solid x\n") + garbage);
    for (const char* f : {"garbage.stl", "tooMany.stl", "short.stl", "asciiJunk.stl"})
    {
        const std::string msg = errorOf
        (
            materials("linearSpringDashpot", 0.5, 0.3)
          + " walls { hopper { type triSurface; file \"" + f + "\";"
            " material steel; } }",
            dir
        );
        EXPECT_NE(msg.find(f), std::string::npos) << msg;
        EXPECT_NE(msg.find("Wall hopper"), std::string::npos) << msg;
        EXPECT_NE(msg.find("not a valid STL"), std::string::npos) << msg;
    }
}
