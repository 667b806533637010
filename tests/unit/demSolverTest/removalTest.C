// Removing particles from a serial cloud keeps its lists (no rebuild):
//   right after the removal the listed pairs and their histories equal
//   those of a rebuild at the same positions, and the motion that follows
//   equals the rebuilt cloud's to round-off.
#include "demTestTools.H"
#include <map>
#include <random>

using namespace demTest;

namespace
{
// 512 particles of 0.8-1.2 mm on a lattice of 1.1 mm in a closed box,
// random velocities of 0.2 m/s, two phases
void fill(dem::demCloud& cloud)
{
    std::mt19937_64 gen(2024);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
    for (int k = 0; k < 8; ++k)
    {
        cloud.addParticle
        (
            vector(1.1e-3*(i + 0.5), 1.1e-3*(j + 0.5), 1.1e-3*(k + 0.5)),
            0.2*vector(u(gen), u(gen), u(gen)),
            1e-3*(1 + 0.2*u(gen)),
            (i + j + k) % 2
        );
    }
}

const std::string box =
    " walls {"
    " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
    " x1 { type plane; point (0.0088 0 0); normal (-1 0 0); material steel; }"
    " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
    " y1 { type plane; point (0 0.0088 0); normal (0 -1 0); material steel; }"
    " z0 { type plane; point (0 0 0); normal (0 0 1); material steel; }"
    " z1 { type plane; point (0 0 0.0088); normal (0 0 -1); material steel; }"
    " }";

struct pairState
{
    vector xi;
    scalar dv;
    label state;
};

// Every listed pair by its ids (smaller first), the spring as seen from
// the smaller id
std::map<std::pair<label, label>, pairState> listed(const dem::demCloud& c)
{
    std::map<std::pair<label, label>, pairState> m;
    const label* pr = c.search().pairs();
    const auto* id = c.particles().id();
    for (label k = 0; k < c.search().nPairs(); ++k)
    {
        const label a = label(id[pr[2*k]]), b = label(id[pr[2*k + 1]]);
        const dem::contactHistory& h = c.pairHistory(k);
        m[{min(a, b), max(a, b)}] = {a < b ? h.xi : -h.xi, h.dv, h.state};
    }
    return m;
}
}


TEST(removal, keepsListsLikeARebuild)
{
    const std::string dict = materials("linearSpringDashpot", 0.5, 0.5) + box;
    const vector g(0, 0, -9.81);
    auto A = makeCloud(dict, g);
    auto B = makeCloud(dict, g);
    fill(*A);
    fill(*B);
    for (label s = 0; s < 400; ++s)
    {
        A->step();
        B->step();
    }
    // Both lists built at the current positions
    A->prepareCheckpoint();
    B->prepareCheckpoint();
    const label builds = A->nBuilds();
    const label n = A->particles().nOwned();
    for (const label i : {n - 1, 300, 120, 7, 0})
    {
        A->removeParticle(i);
        B->removeParticle(i);
    }
    B->prepareCheckpoint();
    EXPECT_EQ(A->nBuilds(), builds) << "the removal rebuilt the lists";

    const auto la = listed(*A), lb = listed(*B);
    ASSERT_EQ(la.size(), lb.size());
    label active = 0;
    for (const auto& e : lb)
    {
        const auto it = la.find(e.first);
        ASSERT_TRUE(it != la.end())
            << "pair " << e.first.first << " " << e.first.second;
        EXPECT_EQ(it->second.xi, e.second.xi);
        EXPECT_EQ(it->second.dv, e.second.dv);
        EXPECT_EQ(it->second.state, e.second.state);
        active += (e.second.state != dem::contactHistory::newContact);
    }
    // Meaningful only with contacts that carry a history
    EXPECT_GT(active, 100);

    // The same motion to round-off (the pairs are summed in another order)
    for (label s = 0; s < 200; ++s)
    {
        A->step();
        B->step();
    }
    const dem::particleStore& pa = A->particles();
    const dem::particleStore& pb = B->particles();
    ASSERT_EQ(pa.nOwned(), n - 5);
    ASSERT_EQ(pb.nOwned(), n - 5);
    double dx = 0, du = 0;
    for (label i = 0; i < pa.nOwned(); ++i)
    {
        ASSERT_EQ(pa.id()[i], pb.id()[i]);
        dx = max(dx, mag(pa.x()[i] - pb.x()[i]));
        du = max(du, mag(pa.U()[i] - pb.U()[i]));
    }
    EXPECT_LT(dx, 1e-12);
    EXPECT_LT(du, 1e-9);
    EXPECT_EQ(A->nWallHistories(), B->nWallHistories());
}
