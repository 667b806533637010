// Bad input stops with a FatalIOError (or FatalError for programmatic
// calls) whose message names the keyword and the dictionary.
#include "demTestTools.H"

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
