// Insertion at a 50:1 size ratio (diameters uniform over 0.04-2 mm, the
// multi-level placementGrid): fillRegion and massInflow place without
// overlaps and with the exact mass of the ledger, and the target mass.
#include "insertionTestTools.H"
#include "insertionManager.H"
#include "fillRegion.H"
#include "massInflow.H"
#include "placementGrid.H"
#include <random>

using namespace Foam;
using namespace insTest;

namespace
{

const scalar dMin = 4e-5, dMax = 2e-3;

//- One phase 'wide' over 50:1; very soft springs so that the automatic
//  step is large (the particles never touch)
std::string wideMaterials(const std::string& extra)
{
    const std::string c = " restitution 0.5; friction 0.3; kn 1e-4; ";
    return
        "contactModel linearSpringDashpot; collisionTimeRatio 5;"
        "phases { wide { density 2500;" + c
      + "   sizeDistribution { type uniform; minDiameter 4e-5;"
        "   maxDiameter 2e-3; } } }"
        "wallMaterials { steel {" + c + "} }" + extra;
}

//- Mass of the store's particles [kg]
scalar storeMass(const dem::particleStore& p)
{
    scalar m = 0;
    for (label i = 0; i < p.size(); ++i) m += p.m()[i];
    return m;
}

} // End anonymous namespace


TEST(placementGrid, ratio50MatchesBruteForceOverlap)
{
    // Random spheres over 50:1 stored, random queries over 50:1: the
    // multi-level answer equals the all-pairs one
    std::mt19937_64 gen(11);
    std::uniform_real_distribution<double> u(0, 1);
    dem::placementGrid grid(dMax);
    std::vector<vector> xs;
    std::vector<scalar> rs;
    for (label i = 0; i < 3000; ++i)
    {
        const scalar r = 0.5*(dMin + (dMax - dMin)*std::pow(u(gen), 3));
        const vector x(vector(u(gen), u(gen), u(gen))*0.02);
        grid.add(x, r);
        xs.push_back(x);
        rs.push_back(r);
    }
    EXPECT_GE(grid.nLevels(), 6);
    label nOverlap = 0;
    for (label q = 0; q < 5000; ++q)
    {
        const scalar r = 0.5*(dMin + (dMax - dMin)*std::pow(u(gen), 3));
        const vector x(vector(u(gen), u(gen), u(gen))*0.02);
        bool ref = false;
        for (size_t j = 0; j < xs.size() && !ref; ++j)
        {
            ref = magSqr(x - xs[j]) < sqr(r + rs[j]);
        }
        EXPECT_EQ(grid.overlaps(x, r), ref) << "query " << q;
        nOverlap += ref;
    }
    // Both answers occur often
    EXPECT_GT(nOverlap, 500);
    EXPECT_LT(nOverlap, 4500);
}


TEST(fillRegion, ratio50NoOverlapExactMass)
{
    auto cloud = demTest::makeCloud(wideMaterials(""));
    auto ledger = std::make_shared<dem::massLedger>(1);
    autoPtr<dem::injectionModel> inj = dem::injectionModel::New
    (
        "fill",
        demTest::dictFrom
        (
            "type fillRegion; seed 5;"
            " region { type box; min (0 0 0); max (0.03 0.03 0.03); }"
            " phases { wide { mass 0.02; } }"
        ),
        *cloud, fileName::null, ledger
    );
    dynamic_cast<dem::fillRegion&>(inj()).execute(*cloud);
    const dem::particleStore& p = cloud->particles();
    ASSERT_GT(p.size(), 5000);
    // Both ends of the distribution are there
    label nSmall = 0, nLarge = 0;
    for (label i = 0; i < p.size(); ++i)
    {
        nSmall += p.d()[i] < 2*dMin;
        nLarge += p.d()[i] > 0.9*dMax;
    }
    EXPECT_GT(nSmall, 50);
    EXPECT_GT(nLarge, 200);
    EXPECT_LT(maxOverlapRatio(p), 1e-12);
    // The target within half the largest particle, the ledger exact
    EXPECT_NEAR(storeMass(p), 0.02, 0.5*sphereMass(2500, dMax));
    EXPECT_TRUE(ledger->balanced(p));
}


TEST(massInflow, ratio50NoOverlapExactMass)
{
    const std::string c =
        "injection { feed { type massInflow; seed 6;"
        "  patch { type disc; centre (0 0 0.1); normal (0 0 -1);"
        "   radius 0.01; }"
        "  phases { wide { U (0 0 -1); alpha 0.2; } } } }"
        "outlets { bottom { type plane; point (0 0 0.08); normal (0 0 -1); } }";
    const dictionary dict(demTest::dictFrom(wideMaterials(c)));
    dem::demCloud cloud(dict, Zero);
    auto ledger = dem::insertionManager::addFunctions
    (
        cloud, dict, fileName::null, tempDir()
    );
    const auto& inj =
        dynamic_cast<const dem::massInflow&>(cloud.functions()[0]);
    const scalar expected = 2500*0.2*1*constant::mathematical::pi*sqr(0.01);
    label nUnbalanced = 0;
    while (cloud.time() < 0.2)
    {
        cloud.step();
        if (!ledger->balanced(cloud.particles())) ++nUnbalanced;
    }
    EXPECT_EQ(nUnbalanced, 0);
    EXPECT_NEAR(inj.massFlowRate(0), expected, 1e-12*expected);
    EXPECT_NEAR(ledger->massInserted(0)/cloud.time()/expected, 1, 0.03);
    // Same velocity for all, no gravity: relative positions are those of
    // the insertion, so any overlap would be the placement's
    const dem::particleStore& p = cloud.particles();
    ASSERT_GT(p.size(), 500);
    EXPECT_LT(maxOverlapRatio(p), 1e-12);
    label nSmall = 0;
    for (label i = 0; i < p.size(); ++i) nSmall += p.d()[i] < 2*dMin;
    EXPECT_GT(nSmall, 10);
}
