// Bed monitor: mass quantile height and mean heights per phase against
// hand-computed values, the file written from the manager, bad input
#include "insertionTestTools.H"
#include "insertionManager.H"
#include "bedMonitor.H"
#include "IFstream.H"

using namespace Foam;
using namespace insTest;

TEST(bedMonitor, heightsOfASyntheticBed)
{
    // Heights along (0 0 2) (normalised) from z = 1: 0, 1, 2, 3, 4 with
    // masses 1, 1, 2, 4, 2 (total 10); phases 0 0 1 1 0
    const vector x[5] =
        {{0, 0, 1}, {5, 0, 2}, {0, -3, 3}, {1, 1, 4}, {0, 0, 5}};
    const scalar m[5] = {1, 1, 2, 4, 2};
    const label ph[5] = {0, 0, 1, 1, 0};
    const vector o(0, 0, 1), up(0, 0, 1);
    typedef dem::bedMonitor::statistics stats;
    const stats s = dem::bedMonitor::compute(5, x, m, ph, 3, o, up, 0.95);
    // Mass below: 1, 2, 4, 8, 10: 95 % (9.5) is reached at height 4
    EXPECT_DOUBLE_EQ(s.height, 4);
    EXPECT_DOUBLE_EQ(s.meanHeight, (0 + 1 + 4 + 12 + 8)/10.0);
    ASSERT_EQ(s.phaseMeanHeight.size(), 3u);
    EXPECT_DOUBLE_EQ(s.phaseMeanHeight[0], (0 + 1 + 8)/4.0);
    EXPECT_DOUBLE_EQ(s.phaseMeanHeight[1], (4 + 12)/6.0);
    EXPECT_DOUBLE_EQ(s.phaseMeanHeight[2], 0);
    // Exactly 80 % below height 3; 40 % at 2; every quantile of 100 %
    EXPECT_DOUBLE_EQ
    (
        dem::bedMonitor::compute(5, x, m, ph, 3, o, up, 0.8).height, 3
    );
    EXPECT_DOUBLE_EQ
    (
        dem::bedMonitor::compute(5, x, m, ph, 3, o, up, 0.4).height, 2
    );
    EXPECT_DOUBLE_EQ
    (
        dem::bedMonitor::compute(5, x, m, ph, 3, o, up, 1).height, 4
    );
    // Along x: heights 0, 5, 0, 1, 0; mean (0 + 5 + 0 + 4 + 0)/10
    const stats sx = dem::bedMonitor::compute
    (
        5, x, m, ph, 3, Zero, vector(1, 0, 0), 0.5
    );
    EXPECT_DOUBLE_EQ(sx.meanHeight, 0.9);
    EXPECT_DOUBLE_EQ(sx.height, 0);
}


TEST(bedMonitor, writesFromManager)
{
    const std::string c =
        "injection { bed { type fillRegion; seed 1;"
        "  region { type box; min (0 0 0); max (0.02 0.02 0.02); }"
        "  phases { fines { number 200; } coarse { number 30; } } } }"
        "monitors { heights { type bed; origin (0 0 0.001);"
        "  writeInterval 0; } }";
    const dictionary dict(demTest::dictFrom(materials(c)));
    dem::demCloud cloud(dict, vector(0, 0, -9.81));
    const fileName root = tempDir();
    dem::insertionManager::addFunctions(cloud, dict, fileName::null, root);
    label nSteps = 0;
    while (cloud.time() < 0.01) { cloud.step(); ++nSteps; }
    const dem::particleStore& p = cloud.particles();
    const dem::bedMonitor::statistics s = dem::bedMonitor::compute
    (
        p.nOwned(), p.x(), p.m(), p.phase(), 2,
        vector(0, 0, 0.001), vector(0, 0, 1), 0.95
    );
    // writeInterval 0: a line per step, the last one the current state
    IFstream is(root/"heights"/"0"/"bed.dat");
    ASSERT_TRUE(is.good());
    string line, last;
    label n = 0;
    while (is.getLine(line) && !line.empty())
    {
        if (line[0] != '#') { ++n; last = line; }
    }
    EXPECT_EQ(n, nSteps);
    IStringStream ls(last);
    scalar t, h, mean, h0, h1;
    ls >> t >> h >> mean >> h0 >> h1;
    // Written with 10 significant digits
    EXPECT_NEAR(t, cloud.time(), 1e-9*cloud.time());
    EXPECT_NEAR(h, s.height, 1e-9*mag(s.height));
    EXPECT_NEAR(mean, s.meanHeight, 1e-9*mag(s.meanHeight));
    EXPECT_NEAR(h0, s.phaseMeanHeight[0], 1e-9*mag(s.phaseMeanHeight[0]));
    EXPECT_NEAR(h1, s.phaseMeanHeight[1], 1e-9*mag(s.phaseMeanHeight[1]));
    EXPECT_GT(h, mean);
}


TEST(badInput, bedMonitorEntries)
{
    const char* bad[] =
    {
        "heights { type bed; direction (0 0 0); }",
        "heights { type bed; fraction 0; }",
        "heights { type bed; fraction 1.5; }",
        "heights { type bed; writeInterval -1; }",
        "heights { type bed; fractoin 0.9; }"
    };
    for (const char* m : bad)
    {
        const dictionary dict
        (
            demTest::dictFrom(materials(std::string("monitors { ") + m + " }"))
        );
        dem::demCloud cloud(dict, Zero);
        EXPECT_THROW
        (
            dem::insertionManager::addFunctions
            (
                cloud, dict, fileName::null, tempDir()
            ),
            Foam::error
        ) << m;
    }
}
