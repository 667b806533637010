// massInflow: mass rate rho alpha |U.n| A, totalMass, and the mass ledger
// with a plane outlet downstream, checked exactly at every step
#include "insertionTestTools.H"
#include "insertionManager.H"
#include "massInflow.H"
#include "outletModel.H"

using namespace Foam;
using namespace insTest;

namespace
{

//- Inflow through a disc (radius 1 cm at z = 0.1, normal -z) with a
//  tilted velocity, and a plane outlet at z = 0.08
const std::string inflowCase =
    "injection { feed { type massInflow; seed 2;"
    "  patch { type disc; centre (0 0 0.1); normal (0 0 -1); radius 0.01; }"
    "  phases { fines { U (0.3 0 -1); alpha 0.1; } } } }"
    "outlets { bottom { type plane; point (0 0 0.08); normal (0 0 -1); } }";

} // End anonymous namespace


TEST(massInflow, rateAndExactLedgerEveryStep)
{
    const dictionary dict(demTest::dictFrom(materials(inflowCase)));
    dem::demCloud cloud(dict, Zero);
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    ASSERT_EQ(cloud.functions().size(), 2);
    const auto& inj = dynamic_cast<const dem::massInflow&>(cloud.functions()[0]);

    // rho alpha |U.n| A: |U.n| = 1 (not |U|)
    const scalar expected =
        2500*0.1*1*constant::mathematical::pi*sqr(0.01);
    EXPECT_NEAR(inj.massFlowRate(0), expected, 1e-12*expected);

    const scalar T = 0.3;
    label nUnbalanced = 0;
    while (cloud.time() < T)
    {
        cloud.step();
        if (!ledger->balanced(cloud.particles())) ++nUnbalanced;
    }
    EXPECT_EQ(nUnbalanced, 0);
    EXPECT_GT(ledger->nRemoved(0), 1000);
    EXPECT_GT(cloud.particles().size(), 100);

    // Time-averaged inserted rate within 2 %
    const scalar rate = ledger->massInserted(0)/cloud.time();
    EXPECT_NEAR(rate/expected, 1, 0.02);

    // Particles keep U (no contacts, no gravity): the removed stream
    // carries the same flux once steady (from t = 0.02 / 1 m/s on)
    scalar mLate = 0;
    for (const auto& e : ledger->events())
    {
        if (e.time > 0.1) mLate += e.m;
    }
    EXPECT_NEAR(mLate/(cloud.time() - 0.1)/expected, 1, 0.05);
    EXPECT_LT(cloud.maxOverlapRatio(), 1e-6);
}


TEST(massInflow, totalMassPolygonMassFlowRate)
{
    const std::string c =
        "injection { feed { type massInflow; seed 4; endTime 10;"
        "  patch { type polygon;"
        "   points ((0 0 0) (0.02 0 0) (0.02 0.02 0) (0 0.02 0)); }"
        "  phases { fines { U (0 0 2); massFlowRate 0.2; totalMass 0.01; }"
        "   coarse { U (0 0 2); massFlowRate 0.1; } } } }"
        "outlets { top { type plane; point (0 0 0.03); normal (0 0 1); } }";
    const dictionary dict(demTest::dictFrom(materials(c)));
    dem::demCloud cloud(dict, Zero);
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    while (cloud.time() < 0.1)
    {
        cloud.step();
    }
    // fines stop after 0.01 kg (reached at 0.05 s): within one particle
    EXPECT_NEAR(ledger->massInserted(0), 0.01, sphereMass(2500, 1.5e-3));
    // coarse keep flowing at 0.1 kg/s (within 2 %)
    EXPECT_NEAR(ledger->massInserted(1)/cloud.time()/0.1, 1, 0.02);
    EXPECT_TRUE(ledger->balanced(cloud.particles()));
}


TEST(massLedger, detectsUnbookedRemoval)
{
    const dictionary dict(demTest::dictFrom(materials(inflowCase)));
    dem::demCloud cloud(dict, Zero);
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    for (label s = 0; s < 20; ++s) cloud.step();
    ASSERT_GT(cloud.particles().size(), 0);
    EXPECT_TRUE(ledger->balanced(cloud.particles()));
    cloud.removeParticle(0);
    EXPECT_FALSE(ledger->balanced(cloud.particles()));
}
