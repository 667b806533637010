// The multi-level Verlet list equals the brute-force pair set for a
// polydisperse system of size ratio 10, lists each pair once, and keeps
// the candidate count linear in N.
#include "demTestTools.H"
#include "neighbourSearch.H"
#include <random>
#include <set>
#include <algorithm>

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


TEST(neighbourSearch, localityOrderIsAPermutationAlongACurve)
{
    // Particles added in random order on a 16^3 lattice: the Morton order
    // is a permutation and puts consecutive particles next to each other
    dem::particleStore p;
    std::vector<label> cells(4096);
    for (label i = 0; i < 4096; ++i) cells[i] = i;
    std::shuffle(cells.begin(), cells.end(), std::mt19937_64(5));
    for (const label c : cells)
    {
        p.add
        (
            1e-3*vector(c % 16, (c/16) % 16, c/256), Zero, Zero, 0.9e-3, 0, 2500
        );
    }
    dem::neighbourSearch ns(1e-4);
    const labelList order(ns.localityOrder(p));
    std::vector<bool> seen(p.size(), false);
    for (const label i : order) seen[i] = true;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), p.size());

    auto meanStep = [&](const labelList& o)
    {
        double s = 0;
        for (label k = 1; k < o.size(); ++k)
        {
            s += mag(p.x()[o[k]] - p.x()[o[k - 1]]);
        }
        return s/(o.size() - 1);
    };
    labelList identity(p.size());
    for (label i = 0; i < p.size(); ++i) identity[i] = i;
    // Z-order on a full lattice: mean step a few spacings; random ~8 mm
    EXPECT_LT(meanStep(order), 2.5e-3);
    EXPECT_GT(meanStep(identity), 5e-3);
}
