// The multi-level Verlet list equals the brute-force pair set for
// polydisperse systems of size ratio 10, 50 and 100, lists each pair once,
// keeps the candidate count linear in N, with cells indexed directly or
// searched in sorted keys, works past the old 21-bit cell
// keys and stops with a message naming the limit beyond the 64-bit ones;
// the cloud rebuilds it when a particle may have moved half the skin.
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


namespace
{

//- Pairs within range by brute force, and the list's pairs (each once)
void checkAgainstBruteForce
(
    const dem::particleStore& p,
    const dem::neighbourSearch& ns,
    const double skin,
    const size_t minPairs
)
{
    const label n = p.size();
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
    EXPECT_GT(ref.size(), minPairs);
}

} // End anonymous namespace


TEST(neighbourSearch, sizeRatios10To100MatchBruteForce)
{
    // Diameters log-uniform over [1 mm/ratio, 1 mm] plus a tenth of the
    // particles at the largest size, at random (overlapping) positions at
    // solids fraction 0.3: pairs of every pair of levels
    for (const double ratio : {10.0, 50.0, 100.0})
    {
        dem::particleStore p;
        std::mt19937_64 gen{std::uint64_t(ratio)};
        std::uniform_real_distribution<double> u(0, 1);
        const label n = 4000;
        const double dMax = 1e-3;
        std::vector<double> ds(n);
        double vol = 0;
        for (label i = 0; i < n; ++i)
        {
            ds[i] = i % 10 == 0 ? dMax : dMax/std::pow(ratio, u(gen));
            vol += std::pow(ds[i], 3)*3.14159265/6;
        }
        const double L = std::cbrt(vol/0.3);
        for (label i = 0; i < n; ++i)
        {
            p.add(vector(u(gen), u(gen), u(gen))*L, Zero, Zero, ds[i], 0, 2500);
        }
        const double skin = 0.3*dMax/ratio;
        dem::neighbourSearch ns(skin);
        ns.build(p);
        SCOPED_TRACE("size ratio " + std::to_string(ratio));
        // h_l = 2^l (d_min + s) up to d_max + s
        const double dMin = *std::min_element(ds.begin(), ds.end());
        EXPECT_EQ
        (
            ns.nLevels(),
            label(std::ceil(std::log2((dMax + skin)/(dMin + skin)))) + 1
        );
        checkAgainstBruteForce(p, ns, skin, 1000);
        EXPECT_LT(ns.nCandidates(), 60*n);
    }
}


TEST(neighbourSearch, cellsOfEveryKindMatchBruteForce)
{
    // One cluster of 1500 particles (0.5-1 mm) in a box: the levels'
    // cells half the cutoff, indexed directly; the same particles spread
    // over a box 3 times as wide (27 times the cells): the cutoff,
    // indexed; the cluster with a copy 10 m away: sorted keys
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(0, 1);
    const label n = 1500;
    std::vector<vector> xs(n);
    std::vector<double> ds(n);
    for (label i = 0; i < n; ++i)
    {
        xs[i] = vector(u(gen), u(gen), u(gen))*10e-3;
        ds[i] = 5e-4*(1 + u(gen));
    }
    const double skin = 1e-4;
    for (const label kind : {0, 1, 2})
    {
        SCOPED_TRACE("kind " + std::to_string(kind));
        dem::particleStore p;
        for (label i = 0; i < n; ++i)
        {
            p.add(xs[i]*(kind == 1 ? 3 : 1), Zero, Zero, ds[i], 0, 2500);
            if (kind == 2)
            {
                p.add(xs[i] + vector(10, 0, 0), Zero, Zero, ds[i], 0, 2500);
            }
        }
        dem::neighbourSearch ns(skin);
        ns.build(p);
        ASSERT_EQ(ns.nLevels(), 2);
        // Level 1 holds all but the smallest: its cutoff 2 r_max + s
        const double cut = *std::max_element(ds.begin(), ds.end()) + skin;
        EXPECT_NEAR(ns.cellSize(1), kind == 0 ? 0.5*cut : cut, 1e-15);
        EXPECT_EQ(ns.indexed(1), kind != 2);
        checkAgainstBruteForce(p, ns, skin, kind == 1 ? 20 : 1000);
    }
}


TEST(neighbourSearch, columnBeyond21BitKeys)
{
    // Touching pairs at both ends of a column 2^23 finest cells long (the
    // former 21-bit keys wrapped there) and one 0.3 skin apart (listed)
    dem::particleStore p;
    const double d = 1e-3, skin = 1e-4, L = 9.3e3;
    for (const double x0 : {0.0, L})
    {
        p.add(vector(x0, 0, 0), Zero, Zero, d, 0, 2500);
        p.add(vector(x0 + d, 0, 0), Zero, Zero, d, 0, 2500);
        p.add(vector(x0, 0, d + 0.3*skin), Zero, Zero, d, 0, 2500);
        p.add(vector(x0, d + 2*skin, 0), Zero, Zero, d, 0, 2500);
    }
    dem::neighbourSearch ns(skin);
    ns.build(p);
    checkAgainstBruteForce(p, ns, skin, 3);
    EXPECT_EQ(ns.nPairs(), 4);
}


TEST(neighbourSearch, boxBeyondKeysStopsNamingTheLimit)
{
    // An escaped particle 1e9 m away on every axis: 1e12 cells per axis
    dem::particleStore p;
    p.add(vector(0, 0, 0), Zero, Zero, 1e-3, 0, 2500);
    p.add(vector(1e-3, 0, 0), Zero, Zero, 1e-3, 0, 2500);
    p.add(vector(1e9, 1e9, 1e9), Zero, Zero, 1e-3, 0, 2500);
    dem::neighbourSearch ns(1e-4);
    std::string msg;
    try
    {
        ns.build(p);
    }
    catch (const Foam::error& err)
    {
        msg = err.message();
    }
    EXPECT_NE(msg.find("2^63 cells"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Particle 2"), std::string::npos) << msg;
}


TEST(neighbourSearch, cloudRebuildsAtHalfTheSkin)
{
    // Two particles far apart at 0.9 m/s, no gravity: each step moves them
    // 0.9 um, so the bound on the displacement passes s/2 = 50 um at step
    // ceil(50/0.9) = 56, and not before
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.5)
      + " timeStep 1e-6; skin 1e-4;"
    );
    cloud->addParticle(vector(0, 0, 0), vector(0.9, 0, 0), 1e-3, 0);
    cloud->addParticle(vector(0, 0.01, 0), vector(0, -0.9, 0), 1e-3, 0);
    for (label s = 0; s < 55; ++s) cloud->step();
    EXPECT_EQ(cloud->nBuilds(), 1);
    cloud->step();
    EXPECT_EQ(cloud->nBuilds(), 2);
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
