// The per-particle field list of particleStore: a declared field follows
// the particles through add, remove and reorder; ghost and migration
// buffers carry exactly the flagged fields; copying between stores by
// field name; the flag lists the checkpoint and writers iterate over.
#include "demTestTools.H"
#include <algorithm>
#include <set>

using namespace demTest;

namespace
{
//- A store of n particles, particle i with d = (1 + i) mm, phase i % 2
void fillStore(dem::particleStore& p, const label n)
{
    for (label i = 0; i < n; ++i)
    {
        p.add
        (
            vector(i, 2*i, 3*i), vector(-i, 0, 1), vector(0, i, 0),
            1e-3*(1 + i), i % 2, 2500
        );
    }
}

std::set<std::string> names(const std::vector<const dem::particleFieldBase*>& fs)
{
    std::set<std::string> s;
    for (const auto* f : fs) s.insert(f->name());
    return s;
}
}


TEST(particleStore, declaredFieldFollowsParticles)
{
    dem::particleStore p;
    fillStore(p, 5);
    // Declared after particles exist: they get the default
    dem::particleField<scalar>& tag = p.addField<scalar>("tag", "", 0, -1);
    ASSERT_EQ(tag.size(), 5u);
    EXPECT_EQ(tag.values()[3], -1);
    for (label i = 0; i < 5; ++i) tag.values()[i] = 10*p.id()[i];
    fillStore(p, 3);
    EXPECT_EQ(tag.values()[6], -1);
    for (label i = 5; i < 8; ++i) tag.values()[i] = 10*p.id()[i];

    p.remove(1);
    p.remove(4);
    labelList order(p.nOwned());
    for (label k = 0; k < order.size(); ++k) order[k] = order.size() - 1 - k;
    p.reorder(order);
    ASSERT_EQ(tag.size(), size_t(p.nOwned()));
    for (label i = 0; i < p.nOwned(); ++i)
    {
        EXPECT_EQ(tag.values()[i], 10*p.id()[i]) << i;
    }
    EXPECT_EQ(&p.field<scalar>("tag"), &tag);
}


TEST(particleStore, migrationAndGhostBuffers)
{
    dem::particleStore a(0, 2), b(1, 2);
    fillStore(a, 4);
    for (label i = 0; i < 4; ++i) a.f()[i] = vector(i, i, i);
    for (label i = 0; i < 4; ++i) a.fOld()[i] = vector(7, 7, 7);
    auto& qa = a.addField<label>("cell", "", dem::fieldFlag::migrate);
    b.addField<label>("cell", "", dem::fieldFlag::migrate);
    for (label i = 0; i < 4; ++i) qa.values()[i] = 100 + i;
    auto& scratch = a.addField<scalar>("scratch", "", 0);
    b.addField<scalar>("scratch", "", 0, -1);
    for (label i = 0; i < 4; ++i) scratch.values()[i] = 5;

    // Migrate particles 1 and 3 from a to b
    std::vector<char> buf;
    a.pack(1, dem::fieldFlag::migrate, buf);
    a.pack(3, dem::fieldFlag::migrate, buf);
    EXPECT_EQ(buf.size(), 2*a.packedSize(dem::fieldFlag::migrate));
    const char* pos = buf.data();
    const label i1 = b.unpackOwned(pos);
    const label i3 = b.unpackOwned(pos);
    EXPECT_EQ(pos, buf.data() + buf.size());
    EXPECT_EQ(b.nOwned(), 2);
    for (const auto& [k, i] : {std::pair<label, label>{i1, 1}, {i3, 3}})
    {
        EXPECT_EQ(b.id()[k], a.id()[i]);
        EXPECT_EQ(b.x()[k], a.x()[i]);
        EXPECT_EQ(b.U()[k], a.U()[i]);
        EXPECT_EQ(b.omega()[k], a.omega()[i]);
        EXPECT_EQ(b.f()[k], a.f()[i]);
        EXPECT_EQ(b.d()[k], a.d()[i]);
        EXPECT_EQ(b.m()[k], a.m()[i]);
        EXPECT_EQ(b.I()[k], a.I()[i]);
        EXPECT_EQ(b.phase()[k], a.phase()[i]);
        EXPECT_EQ(b.field<label>("cell").values()[k], 100 + i);
        // The previous force travels (a particle may migrate between the
        // drift and the kick); a field without the flag gets its default
        EXPECT_EQ(b.fOld()[k], a.fOld()[i]);
        EXPECT_EQ(b.field<scalar>("scratch").values()[k], -1);
    }

    // Ghosts: appended after the owned ones, refreshed in place, cleared
    buf.clear();
    a.pack(0, dem::fieldFlag::ghost, buf);
    pos = buf.data();
    const label g = b.unpackGhost(pos);
    EXPECT_EQ(g, 2);
    EXPECT_EQ(b.size(), 3);
    EXPECT_EQ(b.nOwned(), 2);
    EXPECT_EQ(b.x()[g], a.x()[0]);
    EXPECT_EQ(b.field<label>("cell").values()[g], 0) << "cell is not ghosted";
    a.x()[0] = vector(9, 9, 9);
    buf.clear();
    a.pack(0, dem::fieldFlag::ghost, buf);
    pos = buf.data();
    b.unpackInto(g, dem::fieldFlag::ghost, pos);
    EXPECT_EQ(b.x()[g], vector(9, 9, 9));
    b.clearGhosts();
    EXPECT_EQ(b.size(), 2);
    for (const auto& f : b.fields()) EXPECT_EQ(f->size(), 2u) << f->name();
}


TEST(particleStore, copyByNameAndFlagLists)
{
    dem::particleStore src;
    fillStore(src, 3);
    src.addField<vector>("charge", "C", dem::fieldFlag::restart).values()[2] = vector(1, 2, 3);
    dem::particleStore dst;
    dst.addField<vector>("charge", "C", dem::fieldFlag::restart);
    dst.addField<scalar>("only", "", 0, 5);
    const label k = dst.addFrom(src, 2);
    EXPECT_EQ(dst.id()[k], src.id()[2]);
    EXPECT_EQ(dst.x()[k], src.x()[2]);
    EXPECT_EQ(dst.field<vector>("charge").values()[k], vector(1, 2, 3));
    EXPECT_EQ(dst.field<scalar>("only").values()[k], 5);
    EXPECT_GT(dst.nextId(), src.id()[2]);

    const dem::particleStore p;
    EXPECT_EQ
    (
        names(p.fields(dem::fieldFlag::restart)),
        (std::set<std::string>{"x", "U", "omega", "f", "t", "d", "phase", "id"})
    );
    EXPECT_EQ
    (
        names(p.fields(dem::fieldFlag::output)),
        (std::set<std::string>{"U", "omega", "d", "mass", "phase", "id"})
    );
    EXPECT_EQ
    (
        names(p.fields(dem::fieldFlag::ghost)),
        (std::set<std::string>{"x", "U", "omega", "d", "mass", "I", "phase", "id"})
    );

    std::string msg;
    try { dst.addField<scalar>("charge", "", 0); }
    catch (const Foam::error& e) { msg = e.message(); }
    EXPECT_NE(msg.find("already declared"), std::string::npos) << msg;
}
