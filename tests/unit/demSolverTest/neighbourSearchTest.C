// The multi-level Verlet list equals the brute-force pair set for a
// polydisperse system of size ratio 10, lists each pair once, and keeps
// the candidate count linear in N.
#include "demTestTools.H"
#include "neighbourSearch.H"
#include <random>
#include <set>

using namespace demTest;

TEST(neighbourSearch, polydisperseRatio10MatchesBruteForce)
{
    dem::particleStore p;
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> u(0, 1);
    const label n = 3000;
    for (label i = 0; i < n; ++i)
    {
        // log-uniform diameters in [0.1, 1] mm, dense-ish box
        const double d = 1e-4*std::pow(10.0, u(gen));
        p.add
        (
            vector(u(gen), u(gen), u(gen))*8e-3, Zero, Zero, d, 0, 2500
        );
    }
    const double skin = 2e-5;
    dem::neighbourSearch ns(skin);
    ns.build(p);
    EXPECT_GT(ns.nLevels(), 3);

    std::set<std::pair<label, label>> ref;
    for (label i = 0; i < n; ++i)
    for (label j = i + 1; j < n; ++j)
    {
        const double cut = 0.5*(p.d()[i] + p.d()[j]) + skin;
        if (magSqr(p.x()[i] - p.x()[j]) < cut*cut) ref.insert({i, j});
    }
    std::set<std::pair<label, label>> got;
    for (label k = 0; k < ns.nPairs(); ++k)
    {
        label i = ns.pairs()[2*k], j = ns.pairs()[2*k + 1];
        if (i > j) std::swap(i, j);
        EXPECT_TRUE(got.insert({i, j}).second) << "pair listed twice";
    }
    EXPECT_EQ(got, ref);
    EXPECT_GT(ref.size(), 100u);
    // A single grid with cells of the largest diameter would test
    // O(27 N rho d_max^3) candidates; the levels keep it near-linear
    EXPECT_LT(ns.nCandidates(), 40*n);
}


TEST(neighbourSearch, rebuildCriterionHalfSkin)
{
    dem::particleStore p;
    p.add(vector(0, 0, 0), Zero, Zero, 1e-3, 0, 2500);
    p.add(vector(2e-3, 0, 0), Zero, Zero, 1e-3, 0, 2500);
    dem::neighbourSearch ns(1e-4);
    ns.build(p);
    EXPECT_FALSE(ns.needsRebuild(p));
    p.x()[0].x() += 0.49e-4;
    EXPECT_FALSE(ns.needsRebuild(p));
    p.x()[0].x() += 0.02e-4;
    EXPECT_TRUE(ns.needsRebuild(p));
}
