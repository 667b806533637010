// Pair histories are held per contact (pairHistoryList): a rebuild gives
// each new pair the history of its two ids, oriented from its first
// particle, and drops the others; in a packed bed the entries in use are
// exactly the listed pairs in contact.
#include "demTestTools.H"
#include "pairHistoryList.H"
#include <random>

using namespace demTest;

TEST(pairHistory, assignCarriesByIdsAndOrientation)
{
    auto hist = [](const double xi, const label state)
    {
        dem::contactHistory h;
        h.xi = vector(xi, 2*xi, 3*xi);
        h.dv = xi;
        h.state = state;
        return h;
    };
    const label in = dem::contactHistory::inContact;
    dem::pairHistoryList l;
    // Carried, keyed from the smaller id: (1, 2), (3, 7) twice (the last
    // one taken), (4, 5) that is not listed again
    l.setCarried
    (
        {
            {hist(1, in), 1, 2},
            {hist(2, in), 3, 7},
            {hist(3, dem::contactHistory::firstStepDone), 3, 7},
            {hist(4, in), 4, 5}
        }
    );
    l.carry();
    ASSERT_EQ(l.nEntries(), 4);
    // Particles 0..4 of ids 7, 1, 3, 2, 9; pairs of ids (7, 3), (2, 9),
    // (1, 2)
    const dem::pairHistoryList::idType id[] = {7, 1, 3, 2, 9};
    const label pr[] = {0, 2, 3, 4, 1, 3};
    l.assign(3, pr, id);
    ASSERT_EQ(l.nPairs(), 3);
    ASSERT_EQ(l.nEntries(), 2);
    // (7, 3): the second carried (3, 7), seen from 7: the spring negated
    EXPECT_EQ(l.history(0).xi, -vector(3, 6, 9));
    EXPECT_EQ(l.history(0).dv, 3);
    EXPECT_EQ(l.history(0).state, dem::contactHistory::firstStepDone);
    EXPECT_EQ(l.entries()[l.slots()[0]].a, 7);
    EXPECT_EQ(l.entries()[l.slots()[0]].b, 3);
    // (2, 9): none
    EXPECT_EQ(l.slots()[1], -1);
    EXPECT_EQ(l.history(1).state, dem::contactHistory::newContact);
    EXPECT_EQ(l.history(1).xi, vector::zero);
    // (1, 2): as carried
    EXPECT_EQ(l.history(2).xi, vector(1, 2, 3));
    // Entries in pair order
    EXPECT_EQ(l.slots()[0], 0);
    EXPECT_EQ(l.slots()[2], 1);

    // A second rebuild without a step in between keeps them (oriented
    // back and forth: the same doubles)
    l.carry();
    l.assign(3, pr, id);
    EXPECT_EQ(l.history(0).xi, -vector(3, 6, 9));
    EXPECT_EQ(l.history(2).xi, vector(1, 2, 3));

    // An inactive entry is not carried
    const label e = l.slots()[2];
    l.freeEntry(e);
    l.carry();
    EXPECT_EQ(l.nEntries(), 1);
}


TEST(pairHistory, oneEntryPerContact)
{
    // 1000 beads on a lattice of 1 mm, 1.002 mm wide (every neighbour
    // pair and wall overlapping by 2 um) in a closed box, shaken apart by
    // their overlaps: contacts open and close at every step. The entries
    // in use are exactly the overlapping listed pairs; after a rebuild
    // every entry is one of them, with at most half as many spare
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.5)
      + " walls {"
        " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
        " x1 { type plane; point (0.01 0 0); normal (-1 0 0); material steel; }"
        " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
        " y1 { type plane; point (0 0.01 0); normal (0 -1 0); material steel; }"
        " z0 { type plane; point (0 0 0); normal (0 0 1); material steel; }"
        " z1 { type plane; point (0 0 0.01); normal (0 0 -1); material steel; }"
        " }",
        vector(0, 0, -9.81)
    );
    std::mt19937_64 gen(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
    for (int k = 0; k < 10; ++k)
    {
        cloud->addParticle
        (
            vector(1e-3*(i + 0.5), 1e-3*(j + 0.5), 1e-3*(k + 0.5)),
            0.01*vector(u(gen), u(gen), u(gen)), 1.002e-3, 0
        );
    }
    auto count = [&cloud](label& contacts, label& used)
    {
        const dem::particleStore& p = cloud->particles();
        const label* pr = cloud->search().pairs();
        const label* slot = cloud->pairHistories().slots();
        contacts = 0;
        used = 0;
        label mismatch = 0;
        for (label k = 0; k < cloud->search().nPairs(); ++k)
        {
            const label i = pr[2*k], j = pr[2*k + 1];
            const scalar r = 0.5*(p.d()[i] + p.d()[j]);
            const bool touching = magSqr(p.x()[i] - p.x()[j]) < r*r;
            contacts += touching;
            used += (slot[k] >= 0);
            mismatch += (touching != (slot[k] >= 0));
        }
        return mismatch;
    };
    label contacts = 0, used = 0, opened = 0;
    label before = 0;
    for (label s = 0; s < 3000; ++s)
    {
        cloud->step();
        if (s % 100 == 0)
        {
            EXPECT_EQ(count(contacts, used), 0) << "step " << s;
            opened += std::abs(contacts - before);
            before = contacts;
        }
    }
    // Meaningful only with contacts that change
    EXPECT_GT(opened, 100);
    EXPECT_GT(contacts, 500);

    cloud->prepareCheckpoint();
    EXPECT_EQ(count(contacts, used), 0);
    const dem::pairHistoryList& h = cloud->pairHistories();
    EXPECT_EQ(h.nEntries(), contacts);
    EXPECT_LE
    (
        h.entryBytes(),
        (contacts + contacts/2 + 64)*sizeof(dem::pairHistoryList::entry)
    );
}
