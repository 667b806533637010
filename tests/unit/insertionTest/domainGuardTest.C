// Particles that leave the domain away from an outlet: removed at once,
// booked as lost, kept out of the discharge record
#include "insertionTestTools.H"
#include "insertionManager.H"
#include "domainGuard.H"
#include <algorithm>

using namespace Foam;
using namespace insTest;

namespace
{

// Domain box [0, 0.1]^3; outlet: the plane z = 0.01 (removes below it),
// checked every checkInterval steps, closed after closeTime
dictionary guardCase(const std::string& outletExtra = "")
{
    return demTest::dictFrom
    (
        materials
        (
            "domain { min (0 0 0); max (0.1 0.1 0.1); }"
            "outlets { bottom { type plane; point (0 0 0.01);"
            "  normal (0 0 -1); " + outletExtra + " } }"
        )
    );
}

} // End anonymous namespace


TEST(domainGuard, lostAtOnceAndNotDischarged)
{
    const dictionary dict(guardCase("checkInterval 5;"));
    dem::demCloud cloud(dict, Zero);
    // 0: at rest inside; 1: leaves through the side x = 0.1 (lost);
    // 2: leaves down through the outlet (discharged); 3: leaves through
    // the bottom z = 0 below the outlet plane, between two outlet checks
    // (the outlet's, not lost); 4: leaves through the top (lost)
    cloud.addParticle(point(0.05, 0.05, 0.05), Zero, 3e-3, 1);
    cloud.addParticle(point(0.095, 0.05, 0.05), vector(1, 0, 0), 3e-3, 1);
    cloud.addParticle(point(0.05, 0.03, 0.02), vector(0, 0, -1), 3e-3, 1);
    cloud.addParticle(point(0.05, 0.07, 0.003), vector(0, 0, -5), 3e-3, 1);
    cloud.addParticle(point(0.03, 0.05, 0.098), vector(0, 0, 1), 1.2e-3, 0);
    const dem::particleStore& p = cloud.particles();
    const auto idOf = [&](label i) { return p.id()[i]; };
    const dem::particleStore::idType side = idOf(1), top = idOf(4);
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    ASSERT_EQ(cloud.functions().size(), 2);
    ASSERT_NE(dem::domainGuard::find(cloud), nullptr);

    while (cloud.time() < 0.05)
    {
        cloud.step();
        // After every step: every particle is inside the box, or below
        // the outlet plane (the outlet removes it at its next check)
        for (label i = 0; i < p.nOwned(); ++i)
        {
            const point& x = p.x()[i];
            const bool inBox =
                x.x() >= 0 && x.x() <= 0.1 && x.y() >= 0 && x.y() <= 0.1
             && x.z() >= 0 && x.z() <= 0.1;
            EXPECT_TRUE(inBox || x.z() < 0.01)
                << "particle " << label(p.id()[i]) << " at (" << x.x()
                << " " << x.y() << " " << x.z() << ")"
                << " outside the domain after step " << cloud.stepIndex();
        }
        EXPECT_TRUE(ledger->balanced(p)) << "step " << cloud.stepIndex();
    }
    EXPECT_EQ(p.nOwned(), 1);
    EXPECT_EQ(ledger->nLost(0), 1);
    EXPECT_EQ(ledger->nLost(1), 1);
    EXPECT_EQ(ledger->nRemoved(0), 0);
    EXPECT_EQ(ledger->nRemoved(1), 2);
    EXPECT_EQ(ledger->nLostTotal(), 2);
    EXPECT_NEAR(ledger->massLost(0), sphereMass(2500, 1.2e-3), 1e-18);
    EXPECT_NEAR(ledger->massLost(1), sphereMass(2500, 3e-3), 1e-15);
    // Exact: inserted = in domain + discharged + lost
    EXPECT_EQ
    (
        ledger->exactInserted(1),
        dem::massLedger::exactInDomain(p, 1) + ledger->exactRemoved(1)
      + ledger->exactLost(1)
    );
    // The discharge record holds only the outlet's removals
    ASSERT_EQ(ledger->events().size(), 2u);
    for (const dem::massLedger::event& e : ledger->events())
    {
        EXPECT_NE(e.id, side);
        EXPECT_NE(e.id, top);
    }
}


TEST(domainGuard, closedOutletClaimsNothing)
{
    // An outlet closed for good does not claim: a particle below it and
    // outside the box is lost
    const dictionary dict(guardCase("closeTime 0;"));
    dem::demCloud cloud(dict, Zero);
    cloud.addParticle(point(0.05, 0.05, 0.003), vector(0, 0, -5), 3e-3, 1);
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    while (cloud.time() < 0.01) cloud.step();
    EXPECT_EQ(cloud.particles().nOwned(), 0);
    EXPECT_EQ(ledger->nLost(1), 1);
    EXPECT_EQ(ledger->nRemoved(1), 0);
    EXPECT_TRUE(ledger->balanced(cloud.particles()));
}


TEST(domainGuard, externalTestAndBadBox)
{
    const dictionary dict(guardCase());
    dem::demCloud cloud(dict, Zero);
    for (label k = 0; k < 4; ++k)
    {
        cloud.addParticle(point(0.02 + 0.02*k, 0.05, 0.05), Zero, 3e-3, 1);
    }
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    dem::domainGuard* guard = dem::domainGuard::find(cloud);
    ASSERT_NE(guard, nullptr);
    // An application's own test (a mesh): particles with x > 0.05 are out
    const dem::particleStore& p = cloud.particles();
    const label n = guard->removeLost
    (
        cloud, [&](label i) { return p.x()[i].x() > 0.05; }, "the test"
    );
    EXPECT_EQ(n, 2);
    EXPECT_EQ(p.nOwned(), 2);
    for (label i = 0; i < p.nOwned(); ++i) EXPECT_LE(p.x()[i].x(), 0.05);
    EXPECT_EQ(ledger->nLost(1), 2);
    EXPECT_TRUE(ledger->balanced(p));

    const dictionary bad
    (
        demTest::dictFrom
        (
            materials("domain { min (0 0 0); max (0.1 0 0.1); }")
        )
    );
    dem::demCloud c2(bad, Zero);
    try
    {
        dem::insertionManager::addFunctions(c2, bad, fileName::null, tempDir());
        FAIL() << "no error for a flat domain box";
    }
    catch (const Foam::error& e)
    {
        EXPECT_NE(std::string(e.message()).find("Domain box"), std::string::npos)
            << e.message();
    }
}


TEST(domainGuard, placementOutsideOrAcrossAWallIsAnError)
{
    const auto errorOfRun = [](const std::string& c)
    {
        const dictionary dict
        (
            demTest::dictFrom
            (
                materials
                (
                    "domain { min (0 0 0); max (0.1 0.1 0.1); }"
                    "walls { floor { type plane; point (0 0 0.02);"
                    "  normal (0 0 1); material steel; } }" + c
                )
            )
        );
        dem::demCloud cloud(dict, Zero);
        try
        {
            dem::insertionManager::addFunctions
            (
                cloud, dict, fileName::null, tempDir()
            );
            for (label s = 0; s < 3; ++s) cloud.step();
        }
        catch (const Foam::error& e)
        {
            return std::string(e.message());
        }
        return std::string();
    };
    // A fill region partly outside the domain box
    std::string msg = errorOfRun
    (
        "injection { bed { type fillRegion; seed 1;"
        "  region { type box; min (0.05 0.05 0.05); max (0.15 0.1 0.1); }"
        "  phases { coarse { number 200; } } } }"
    );
    EXPECT_NE(msg.find("outside the domain box"), std::string::npos) << msg;
    // A fill region across the floor
    msg = errorOfRun
    (
        "injection { bed { type fillRegion; seed 1;"
        "  region { type box; min (0.01 0.01 0.01); max (0.09 0.09 0.05); }"
        "  phases { coarse { number 200; } } } }"
    );
    // (its first particle that is overlapping, or wholly behind, the floor)
    EXPECT_TRUE
    (
        msg.find("overlapping wall floor") != std::string::npos
     || msg.find("wholly behind plane wall floor") != std::string::npos
    ) << msg;
    // An inflow slab across the floor: the disc at z = 0.021, slab above
    // it, particles of radius 1.5 mm reach below z = 0.0225; and a lid
    // through the middle of the slab (z 0.05 to 0.056)
    msg = errorOfRun
    (
        "injection { feed { type massInflow; seed 1;"
        "  patch { type disc; centre (0.05 0.05 0.021); normal (0 0 -1);"
        "   radius 0.02; }"
        "  phases { coarse { U (0 0 -0.5); massFlowRate 0.5; } } } }"
    );
    EXPECT_NE(msg.find("crosses wall floor"), std::string::npos) << msg;
    msg = errorOfRun
    (
        "walls { lid { type plane; point (0 0 0.053); normal (0 0 -1);"
        "  material steel; } }"
        "injection { feed { type massInflow; seed 1;"
        "  patch { type disc; centre (0.05 0.05 0.05); normal (0 0 -1);"
        "   radius 0.02; }"
        "  phases { coarse { U (0 0 -0.5); massFlowRate 0.5; } } } }"
    );
    EXPECT_NE(msg.find("crosses wall lid"), std::string::npos) << msg;
    // The same inflow clear of the floor runs
    msg = errorOfRun
    (
        "injection { feed { type massInflow; seed 1;"
        "  patch { type disc; centre (0.05 0.05 0.05); normal (0 0 -1);"
        "   radius 0.02; }"
        "  phases { coarse { U (0 0 -0.5); massFlowRate 0.5; } } } }"
    );
    EXPECT_EQ(msg, "");
    // Velocity pointing away from the domain (against the patch normal)
    msg = errorOfRun
    (
        "injection { feed { type massInflow;"
        "  patch { type disc; centre (0.05 0.05 0.05); normal (0 0 -1);"
        "   radius 0.02; }"
        "  phases { coarse { U (0 0 0.5); massFlowRate 0.5; } } } }"
    );
    EXPECT_NE(msg.find("points away"), std::string::npos) << msg;
    // A fill region wholly behind the floor (inside the domain box)
    msg = errorOfRun
    (
        "injection { bed { type fillRegion; seed 1;"
        "  region { type box; min (0.01 0.01 0.001); max (0.09 0.09 0.015); }"
        "  phases { coarse { number 20; } } } }"
    );
    EXPECT_NE(msg.find("wholly behind plane wall floor"), std::string::npos) << msg;
    // A fill region smaller than one particle
    msg = errorOfRun
    (
        "injection { bed { type fillRegion;"
        "  region { type box; min (0.05 0.05 0.05); max (0.051 0.051 0.051); }"
        "  phases { coarse { volumeFraction 0.5; } } } }"
    );
    EXPECT_NE(msg.find("less than half a particle"), std::string::npos) << msg;
}


// Particles that migration appends (here added at the end of the owned
// range, as demCloud::migrateParticles does) were checked where they were
// placed: one touching a wall is not a placement error. Before the first
// check (a restart's first list build) they are present particles:
// checked for the domain only.
TEST(domainGuard, particlesReceivedByMigrationAreNotPlacements)
{
    const dictionary dict
    (
        demTest::dictFrom
        (
            materials
            (
                "domain { min (0 0 0); max (0.1 0.1 0.1); }"
                "walls { floor { type plane; point (0 0 0.02);"
                "  normal (0 0 1); material steel; } }"
            )
        )
    );
    // Radius 1.5 mm, centre 1 mm above the floor: overlapping it
    const point onFloor(0.03, 0.05, 0.021);
    const auto errorOf =
        [&](const bool stepFirst, const bool received, const point& x)
    {
        dem::demCloud cloud(dict, Zero);
        cloud.addParticle(point(0.05, 0.05, 0.05), Zero, 3e-3, 1);
        try
        {
            dem::insertionManager::addFunctions
            (
                cloud, dict, fileName::null, tempDir()
            );
            dem::domainGuard* guard = dem::domainGuard::find(cloud);
            if (stepFirst) cloud.step();
            const label first = cloud.particles().nOwned();
            cloud.addParticle(x, Zero, 3e-3, 1);
            if (received) guard->particlesReceived(cloud, first);
            for (label s = 0; s < 2; ++s) cloud.step();
        }
        catch (const Foam::error& e)
        {
            return std::string(e.message());
        }
        return std::string();
    };
    // After the first check: received, no error; placed, the error
    EXPECT_EQ(errorOf(true, true, onFloor), "");
    std::string msg = errorOf(true, false, onFloor);
    EXPECT_NE(msg.find("overlapping wall floor"), std::string::npos) << msg;
    // Before it: a received particle on the floor is present; one outside
    // the domain box is still an error
    EXPECT_EQ(errorOf(false, true, onFloor), "");
    msg = errorOf(false, false, onFloor);
    EXPECT_NE(msg.find("overlapping wall floor"), std::string::npos) << msg;
    msg = errorOf(false, true, point(0.03, 0.05, 0.15));
    EXPECT_NE(msg.find("outside the domain box"), std::string::npos) << msg;
}


TEST(domainGuard, behindAPlaneWallIsLostActivationExempts)
{
    // Domain box reaching far below the floor: only the plane wall can
    // find a particle that went through it. shelf: a plane at z = 0.05
    // that appears at t = 1e-3 above a particle at rest
    const std::string walls =
        "walls { floor { type plane; point (0 0 0.02); normal (0 0 1);"
        "  material steel; }"
        " shelf { type plane; point (0 0 0.05); normal (0 0 1);"
        "  material steel; activeFrom 1e-3; } }";
    const dictionary dict
    (
        demTest::dictFrom
        (
            materials("domain { min (0 0 -1); max (0.1 0.1 0.1); }" + walls)
        )
    );
    dem::demCloud cloud(dict, Zero);
    // 0: below the shelf (exempt when it appears); 1: above both walls;
    // 2: fast towards the floor: the soft floor (kn 10 N/m) cannot stop
    // it, it ends wholly behind it and is lost
    cloud.addParticle(point(0.05, 0.05, 0.03), Zero, 3e-3, 1);
    cloud.addParticle(point(0.05, 0.05, 0.08), Zero, 3e-3, 1);
    cloud.addParticle(point(0.02, 0.02, 0.025), vector(0, 0, -20), 3e-3, 1);
    const dem::particleStore& p = cloud.particles();
    const dem::particleStore::idType fast = p.id()[2];
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    while (cloud.time() < 5e-3)
    {
        cloud.step();
        for (label i = 0; i < p.nOwned(); ++i)
        {
            // Never kept wholly behind the floor
            EXPECT_GT(p.x()[i].z(), 0.02 - 1.5e-3) << "step " << cloud.stepIndex();
        }
        EXPECT_TRUE(ledger->balanced(p));
    }
    ASSERT_LT(20*cloud.deltaT(), 0.02) << "the fast particle must not jump past z = 0";
    EXPECT_EQ(p.nOwned(), 2);
    EXPECT_EQ(ledger->nLost(1), 1);
    for (label i = 0; i < p.nOwned(); ++i) EXPECT_NE(p.id()[i], fast);
    EXPECT_TRUE(ledger->events().empty());

    // A particle present at the start (a packing) behind the floor
    dem::demCloud c2(dict, Zero);
    c2.addParticle(point(0.05, 0.05, 0.01), Zero, 3e-3, 1);
    dem::insertionManager::addFunctions(c2, dict, fileName::null, tempDir());
    try
    {
        c2.step();
        FAIL() << "no error for a particle placed behind the floor";
    }
    catch (const Foam::error& e)
    {
        EXPECT_NE
        (
            std::string(e.message()).find("wholly behind plane wall floor"),
            std::string::npos
        ) << e.message();
    }
}
