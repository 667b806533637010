// A gate that goes once the bed on it has settled (walls' openWhen,
// dem::wallRelease): it opens at the first check whose kinetic energy per
// particle is below the threshold, asks for a checkpoint, the bed then
// drains; its opening survives a restart; activeUntil stays a deadline;
// an empty hopper is not settled; bad entries are errors. A discharge
// monitor with startWith the gate starts at its opening
#include "insertionTestTools.H"
#include "insertionManager.H"
#include "wallRelease.H"
#include "dischargeMonitor.H"
#include "wall.H"
#include <vector>

using namespace Foam;
using namespace insTest;

namespace
{

// A 2 cm square column, its floor the gate at z = 1 cm; an outlet removes
// what falls below z = 0; a discharge monitor started by the gate
dictionary gateCase(const std::string& gateExtra)
{
    return demTest::dictFrom
    (
        materials
        (
            "walls {"
            " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
            " x1 { type plane; point (0.02 0 0); normal (-1 0 0); material steel; }"
            " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
            " y1 { type plane; point (0 0.02 0); normal (0 -1 0); material steel; }"
            " gate { type plane; point (0 0 0.01); normal (0 0 1);"
            "   material steel; " + gateExtra + " } }"
            "outlets { below { type plane; point (0 0 0); normal (0 0 -1); } }"
            "monitors { discharge { type discharge; fines fines; startWith gate;"
            "  writeInterval 0.01; } }"
        )
    );
}

// 18 coarse beads (3 mm) in two layers of 3 x 3, at rest 2 cm above the
// gate (a fall of 0.064 s)
void addBed(dem::demCloud& cloud)
{
    for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
    {
        cloud.addParticle
        (
            point(0.004 + 0.006*i, 0.004 + 0.006*j, 0.03 + 0.004*k),
            Zero, 3e-3, 1
        );
    }
}

const dem::dischargeMonitor* monitorOf(dem::demCloud& cloud)
{
    for (const dem::cloudFunction& f : cloud.functions())
    {
        if (auto* m = dynamic_cast<const dem::dischargeMonitor*>(&f)) return m;
    }
    return nullptr;
}

dem::wallRelease* releaseOf(dem::demCloud& cloud)
{
    for (dem::cloudFunction& f : cloud.functions())
    {
        if (auto* r = dynamic_cast<dem::wallRelease*>(&f)) return r;
    }
    return nullptr;
}

const dem::wall& gateOf(const dem::demCloud& cloud)
{
    for (const dem::wall& w : cloud.walls())
    {
        if (w.name() == "gate") return w;
    }
    throw std::runtime_error("no gate");
}

const vector g(0, 0, -9.81);

//- The gate case with gateExtra, its bed added (or not), its functions
struct gateCloud
{
    dictionary dict;
    dem::demCloud cloud;
    dem::wallRelease* release;

    gateCloud(const std::string& gateExtra, const bool bed = true)
    :
        dict(gateCase(gateExtra)),
        cloud(dict, g),
        release(nullptr)
    {
        if (bed) addBed(cloud);
        dem::insertionManager::addFunctions
        (
            cloud, dict, fileName::null, tempDir()
        );
        release = releaseOf(cloud);
    }
};

} // End anonymous namespace


TEST(wallRelease, opensWhenSettledThenTheBedDrains)
{
    // A 3 mm bead (3.5e-5 kg) at 1 cm/s carries 1.8e-9 J
    const scalar threshold = 1e-9;
    gateCloud c
    (
        "openWhen { kineticEnergyPerParticle 1e-9; after 0.02;"
        " checkInterval 10; }"
    );
    const dictionary& dict = c.dict;
    dem::demCloud& cloud = c.cloud;
    dem::wallRelease* rel = c.release;
    ASSERT_NE(rel, nullptr);
    EXPECT_EQ(rel->name(), "gateOpenWhen");
    const label n0 = cloud.particles().nOwned();
    const dem::dischargeMonitor* mon = monitorOf(cloud);
    ASSERT_NE(mon, nullptr);
    const scalar bedMass = n0*sphereMass(2500, 3e-3);

    // Kinetic energy per particle at every check before the opening
    scalar lastCheckE = -1;
    label checks = 0;
    while (rel->openedAt() < 0 && cloud.time() < 3)
    {
        cloud.step();
        const scalar e = cloud.kineticEnergy()/cloud.particles().nOwned();
        const bool check =
            cloud.time() >= 0.02 && cloud.stepIndex() % 10 == 0;
        if (rel->openedAt() < 0)
        {
            if (check)
            {
                ++checks;
                EXPECT_GE(e, threshold) << "a check at step "
                    << cloud.stepIndex() << " below the threshold kept the gate";
                lastCheckE = e;
            }
            EXPECT_TRUE(cloud.takeCheckpointRequest().empty());
            EXPECT_FALSE(mon->started());
        }
        else
        {
            // The monitor starts with the gate, the whole bed its packing
            EXPECT_TRUE(mon->started());
            EXPECT_NEAR(mon->initialMass(), bedMass, 1e-12*bedMass);
            // The opening: at a check, below the threshold, at this step
            EXPECT_TRUE(check);
            EXPECT_LT(e, threshold);
            EXPECT_EQ(rel->openedAt(), cloud.time());
            EXPECT_EQ(cloud.takeCheckpointRequest(), "gateOpened");
            EXPECT_TRUE(cloud.takeCheckpointRequest().empty());
        }
    }
    // Not before the beads have landed
    ASSERT_GE(rel->openedAt(), 0.064) << "the bed did not settle in 3 s";
    EXPECT_GT(checks, 10);
    EXPECT_GE(lastCheckE, threshold);
    EXPECT_EQ(cloud.particles().nOwned(), n0);
    const dem::wall& gate = gateOf(cloud);
    EXPECT_FALSE(gate.active(cloud.time()));
    EXPECT_EQ(gate.activeUntil(), rel->openedAt());

    // The bed falls through the open floor and leaves: a free fall of
    // 2.2 cm takes 0.067 s
    const scalar tOpen = cloud.time();
    while (cloud.time() < tOpen + 0.2) cloud.step();
    EXPECT_EQ(cloud.particles().nOwned(), 0);

    // Restart: a new cloud given the function's state has its gate gone
    // at the same time
    const dictionary state(rel->state());
    dem::demCloud restarted(dict, g);
    dem::insertionManager::addFunctions
    (
        restarted, dict, fileName::null, tempDir()
    );
    dem::wallRelease* rel2 = releaseOf(restarted);
    ASSERT_NE(rel2, nullptr);
    EXPECT_TRUE(gateOf(restarted).active(tOpen + 1));
    rel2->readState(state);
    EXPECT_EQ(rel2->openedAt(), rel->openedAt());
    EXPECT_EQ(gateOf(restarted).activeUntil(), rel->openedAt());
}


TEST(wallRelease, activeUntilStaysADeadline)
{
    const std::string gate =
        "activeUntil 0.03;"
        " openWhen { kineticEnergyPerParticle 1e-6; checkInterval 1; }";
    gateCloud c(gate);
    dem::demCloud& cloud = c.cloud;
    dem::wallRelease* rel = c.release;
    ASSERT_NE(rel, nullptr);
    // Nearly at rest after the first step (1e-9 J < 1e-6 J): the first
    // check opens the gate
    cloud.step();
    EXPECT_EQ(rel->openedAt(), cloud.time());
    EXPECT_EQ(gateOf(cloud).activeUntil(), cloud.time());

    // Beads falling at 1 m/s (1.8e-5 J) never settle: the deadline opens
    // the gate, the criterion never does
    // (the particles before the functions: the ledger books them then)
    const dictionary dict(gateCase(gate));
    dem::demCloud falling(dict, g);
    for (int i = 0; i < 3; ++i)
    {
        falling.addParticle(point(0.005 + 0.005*i, 0.01, 0.05), vector(0, 0, -1), 3e-3, 1);
    }
    dem::insertionManager::addFunctions(falling, dict, fileName::null, tempDir());
    dem::wallRelease* relF = releaseOf(falling);
    while (falling.time() < 0.06) falling.step();
    EXPECT_LT(relF->openedAt(), 0);
    EXPECT_EQ(gateOf(falling).activeUntil(), 0.03);
    EXPECT_FALSE(gateOf(falling).active(falling.time()));
}


TEST(wallRelease, anEmptyHopperIsNotSettled)
{
    // (the step from the phases' size distributions)
    gateCloud c("openWhen { kineticEnergyPerParticle 1e-9; checkInterval 1; }", false);
    for (int s = 0; s < 50; ++s) c.cloud.step();
    EXPECT_LT(c.release->openedAt(), 0);
    EXPECT_TRUE(gateOf(c.cloud).active(c.cloud.time()));
}


TEST(wallRelease, badEntriesAreErrors)
{
    for
    (
        const std::string& bad
      : {
            std::string("openWhen { kineticEnergyPerParticle 0; }"),
            std::string("openWhen { kineticEnergyPerParticle -1e-9; }"),
            std::string("openWhen { kineticEnergy 1e-9; }"),
            std::string("openWhen { kineticEnergyPerParticle 1e-9; checkInterval 0; }"),
            std::string("openWhen { kineticEnergyPerParticle 1e-9; checkInterval 2.5; }"),
            std::string("openWhen { kineticEnergyPerParticle 1e-9; afterTime 1; }")
        }
    )
    {
        const dictionary dict(gateCase(bad));
        EXPECT_ANY_THROW
        (
            {
                dem::demCloud cloud(dict, g);
                dem::insertionManager::addFunctions
                (
                    cloud, dict, fileName::null, tempDir()
                );
            }
        ) << bad;
    }
}


TEST(wallRelease, monitorStartWithNamesAWall)
{
    for
    (
        const std::string& m
      : {
            std::string("startWith lid;"),
            std::string("startWith gate; startTime 0.1;")
        }
    )
    {
        const dictionary dict
        (
            demTest::dictFrom
            (
                materials
                (
                    "walls { gate { type plane; point (0 0 0); normal (0 0 1);"
                    " material steel; } }"
                    "monitors { discharge { type discharge; fines fines; "
                  + m + " } }"
                )
            )
        );
        EXPECT_ANY_THROW
        (
            {
                dem::demCloud cloud(dict, g);
                dem::insertionManager::addFunctions
                (
                    cloud, dict, fileName::null, tempDir()
                );
            }
        ) << m;
    }
}
