// Tangential history belongs to the contact: it survives a forced
// neighbour-list rebuild and a particle reorder (same forces, 1e-10).
#include "demTestTools.H"
#include <random>

using namespace demTest;

namespace
{
// A frictional pile on a floor, sheared by sideways gravity
std::unique_ptr<dem::demCloud> pile()
{
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.5)
      + " reorderInterval 0;"
        " walls { floor { type plane; point (0 0 0); normal (0 0 1);"
        " material steel; } }",
        vector(3, 0, -9.81)
    );
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 4; ++k)
    {
        cloud->addParticle
        (
            vector(1.15e-3*i, 1.15e-3*j, 0.6e-3 + 1.15e-3*k),
            Zero, 1e-3*(1 + 0.1*u(gen)), 0
        );
    }
    return cloud;
}
}


TEST(tangentialHistory, survivesRebuildAndReorder)
{
    auto a = pile();
    auto b = pile();
    for (label s = 0; s < 20000; ++s) { a->step(); b->step(); }

    // Histories must be active for the test to mean anything
    double xiSum = 0;
    for (label k = 0; k < b->search().nPairs(); ++k)
    {
        xiSum += mag(b->pairHistory(k).xi);
    }
    ASSERT_GT(xiSum, 0);
    ASSERT_GT(b->nWallHistories(), 0);

    b->reorderNow();
    const dem::particleStore& pa = a->particles();
    const dem::particleStore& pb = b->particles();
    // Reordering must have changed the order
    label moved = 0;
    for (label i = 0; i < pb.size(); ++i) moved += (pb.id()[i] != pa.id()[i]);
    EXPECT_GT(moved, 0);

    a->step();
    b->step();
    double fScale = 0;
    for (label i = 0; i < pa.size(); ++i) fScale = max(fScale, mag(pa.f()[i]));
    for (label i = 0; i < pa.size(); ++i)
    {
        const label j = indexOf(pb, pa.id()[i]);
        ASSERT_GE(j, 0);
        EXPECT_LT(mag(pa.f()[i] - pb.f()[j]), 1e-10*fScale);
        EXPECT_LT(mag(pa.t()[i] - pb.t()[j]), 1e-10*fScale*1e-3);
    }
}
