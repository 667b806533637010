// The non-contact force seam (particleForce, Su - Sp U) in the integrator:
//   stiff drag (response time 1/70 of the step) reaches the terminal
//   velocity Uf + m g/K without overshoot (1e-12);
//   nonlinear (Schiller-Naumann) drag: second order in the time step;
//   buoyancy: exact constant acceleration g (1 - rho_f/rho_p) (1e-12);
//   the forces' impulse field closes the momentum balance of a collision
//   in a drag field to round-off (contacts cancel);
//   a cloud without forces declares no force fields; bad input;
//   a frozen force (frozenState) is summed only when it or the particles
//   changed, with the same trajectories to the bit as when summed at
//   every step.
#include "demTestTools.H"
#include "testDragForce.H"

using namespace demTest;

namespace
{

//- Soft single phase (collision time 2.5 s): the time step is free
std::string soft(const double dt, const std::string& forces)
{
    return
        "contactModel linearSpringDashpot; collisionTimeRatio 1;"
        " timeStep " + std::to_string(dt) + ";"
        " phases { a { density 2500; restitution 0.5; friction 0.3; kn 1e-6; } }"
        " particleForces { " + forces + " }";
}

const vector g(0, 0, -9.81);

//- Velocity of a particle of 1 mm falling from rest in water for time T
vector fallInWater(const double dt, const double T)
{
    auto cloud = makeCloud
    (
        soft(dt, "testDrag { Uf (0.01 0 0); mu 1e-3; rho 1000; }"), g
    );
    cloud->addParticle(Zero, Zero, 1e-3, 0);
    cloud->evolveTo(T);
    return cloud->particles().U()[0];
}

//- A force that depends on the particle's id only: Su = s (id % 3, 1, -2)
//- 1e-7 N, Sp = s (1 + id % 2) 1e-6 kg/s; frozen (its state, changed by
//- setScale) or not; counts the calls of addCoupled
class idForce
:
    public dem::particleForce
{
    const bool frozen_;
    scalar scale_;
    label state_;

public:

    mutable label nSums;

    explicit idForce(const bool frozen)
    :
        dem::particleForce("idForce"),
        frozen_(frozen),
        scale_(1),
        state_(0),
        nSums(0)
    {}

    dem::forceSuSp calcCoupled(const dem::particleStore& p, const label i)
    const override
    {
        const label k = label(p.id()[i]);
        return {scale_*1e-7*vector(k % 3, 1, -2), scale_*1e-6*(1 + k % 2)};
    }

    void addCoupled(const dem::particleStore& p, vector* Su, scalar* Sp)
    const override
    {
        ++nSums;
        dem::particleForce::addCoupled(p, Su, Sp);
    }

    label frozenState() const override { return frozen_ ? state_ : -1; }

    void setScale(const scalar s) { scale_ = s; ++state_; }
};

} // End anonymous namespace


TEST(particleForce, stiffDragReachesTerminalVelocity)
{
    const double dt = 1e-3;
    auto cloud = makeCloud
    (
        soft(dt, "testDrag { Uf (0.1 0 0.2); mu 10; rho 0; }"), g
    );
    cloud->addParticle(Zero, vector(-1, 0.5, 0), 1e-3, 0);
    const dem::particleStore& p = cloud->particles();
    const scalar K = 3*constant::mathematical::pi*10*1e-3;
    ASSERT_LT(p.m()[0]/K, dt/50) << "not a stiff test";
    const vector Uterm = vector(0.1, 0, 0.2) + p.m()[0]/K*g;
    scalar err = GREAT;
    for (label s = 0; s < 20; ++s)
    {
        cloud->step();
        const scalar e = mag(p.U()[0] - Uterm);
        EXPECT_LE(e, err*(1 + 1e-12)) << "step " << s;
        err = e;
    }
    EXPECT_LT(err, 1e-12*mag(Uterm));
}


TEST(particleForce, nonlinearDragIsSecondOrder)
{
    const double T = 0.2;
    const vector ref = fallInWater(1e-5, T);
    // Not in the Stokes regime: Re near 100 at the end
    ASSERT_GT(mag(ref)*1e-3/1e-6, 50);
    const double e1 = mag(fallInWater(0.005, T) - ref);
    const double e2 = mag(fallInWater(0.0025, T) - ref);
    const double e3 = mag(fallInWater(0.00125, T) - ref);
    EXPECT_GT(e1/e2, 3.3) << e1 << ' ' << e2;
    EXPECT_LT(e1/e2, 4.7) << e1 << ' ' << e2;
    EXPECT_GT(e2/e3, 3.3) << e2 << ' ' << e3;
    EXPECT_LT(e2/e3, 4.7) << e2 << ' ' << e3;
    EXPECT_LT(e1, 1e-2*mag(ref));
}


TEST(particleForce, buoyancyGivesReducedGravity)
{
    auto cloud = makeCloud(soft(1e-3, "buoyancy { rhoFluid 1000; }"), g);
    cloud->addParticle(Zero, Zero, 2e-3, 0);
    const label n = cloud->evolveTo(0.1);
    const scalar t = n*1e-3;
    const vector a = (1 - 1000.0/2500)*g;
    const dem::particleStore& p = cloud->particles();
    EXPECT_LT(mag(p.U()[0] - a*t), 1e-12*mag(a*t));
    EXPECT_LT(mag(p.x()[0] - 0.5*a*t*t), 1e-12*mag(0.5*a*t*t));
}


TEST(particleForce, impulseClosesTheMomentumBalance)
{
    // Two spheres collide in a drag field, with gravity; the contact
    // impulses cancel, so the momentum change is gravity's plus the
    // forces' impulse field
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.3)
      + " particleForces { testDrag { Uf (0.05 0 0.02); mu 1e-3; rho 1000; } }",
        g
    );
    cloud->addParticle(vector(-0.55e-3, 0, 0), vector(0.1, 0, 0), 1e-3, 0);
    cloud->addParticle(vector(0.55e-3, 0, 0), vector(-0.1, 0, 0), 1e-3, 1);
    const dem::particleStore& p = cloud->particles();
    vector P0(p.linearMomentum());
    cloud->resetForceImpulse();
    const scalar t0 = cloud->time();
    scalar maxOverlap = 0;
    for (label s = 0; s < 3000; ++s)
    {
        cloud->step();
        maxOverlap = max(maxOverlap, cloud->maxOverlapRatio());
    }
    ASSERT_GT(maxOverlap, 1e-4) << "no collision";
    const dem::particleField<vector>& J =
        const_cast<dem::particleStore&>(p).field<vector>("forceImpulse");
    vector sumJ(Zero);
    scalar M = 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        sumJ += J.values()[i];
        M += p.m()[i];
    }
    const vector dP = p.linearMomentum() - P0;
    const vector expected = sumJ + M*g*(cloud->time() - t0);
    EXPECT_LT(mag(dP - expected), 1e-12*M*0.1) << "momentum balance";
    // The drag did something
    EXPECT_GT(mag(sumJ), 1e-3*M*0.1);
}


TEST(particleForce, noForceFieldsWithoutForces)
{
    auto cloud = makeCloud(materials("linearSpringDashpot", 0.5, 0.3));
    const dem::particleStore& p = cloud->particles();
    EXPECT_EQ(p.findField("forceSu"), nullptr);
    EXPECT_EQ(p.findField("forceImpulse"), nullptr);
    auto coupled = makeCloud(soft(1e-3, "buoyancy { rhoFluid 1.2; }"));
    EXPECT_NE(coupled->particles().findField("forceSu"), nullptr);
    EXPECT_TRUE(coupled->particles().findField("forceSp")->info().has(dem::fieldFlag::restart));
}


TEST(particleForce, badInput)
{
    auto errorOf = [](const std::string& s)
    {
        try { makeCloud(s); } catch (const Foam::error& e) { return std::string(e.message()); }
        return std::string();
    };
    std::string msg = errorOf(soft(1e-3, "magnus { }"));
    EXPECT_NE(msg.find("Unknown particle force magnus"), std::string::npos) << msg;
    EXPECT_NE(msg.find("buoyancy"), std::string::npos) << msg;
    msg = errorOf(soft(1e-3, "buoyancy { rhoFluid -1; }"));
    EXPECT_NE(msg.find("rhoFluid"), std::string::npos) << msg;
    msg = errorOf(soft(1e-3, "buoyancy { }"));
    EXPECT_NE(msg.find("rhoFluid"), std::string::npos) << msg;
}


TEST(particleForce, frozenSumsKeptUntilChanged)
{
    // The same cloud twice, the force frozen in one: the sums are kept
    // between the changes of the force or of the particles (insertion,
    // removal, reordering), and the trajectories are the same to the bit
    std::unique_ptr<dem::demCloud> cloud[2];
    idForce* force[2];
    for (label c = 0; c < 2; ++c)
    {
        cloud[c] = makeCloud(materials("linearSpringDashpot", 0.5, 0.3), g);
        force[c] = new idForce(c == 0);
        cloud[c]->addForce(autoPtr<dem::particleForce>(force[c]));
        for (label i = 0; i < 6; ++i)
        {
            cloud[c]->addParticle
            (
                vector(1.05e-3*i, 0.2e-3*(i % 2), 0), vector(0.01*(i % 3), 0, 0),
                1e-3, i % 2
            );
        }
    }
    auto same = [&](const std::string& when)
    {
        const dem::particleStore& a = cloud[0]->particles();
        const dem::particleStore& b = cloud[1]->particles();
        ASSERT_EQ(a.nOwned(), b.nOwned()) << when;
        for (label i = 0; i < a.nOwned(); ++i)
        {
            EXPECT_EQ(a.id()[i], b.id()[i]) << when;
            EXPECT_EQ(a.x()[i], b.x()[i]) << when << ", particle " << i;
            EXPECT_EQ(a.U()[i], b.U()[i]) << when << ", particle " << i;
        }
    };
    auto steps = [&](const label n)
    {
        for (label s = 0; s < n; ++s)
        {
            for (label c = 0; c < 2; ++c) cloud[c]->step();
        }
    };
    // Once at the start (the first kick reuses it)
    steps(50);
    same("frozen");
    EXPECT_EQ(force[0]->nSums, 1);
    EXPECT_EQ(force[1]->nSums, 51);
    for (label c = 0; c < 2; ++c) force[c]->setScale(3);
    steps(50);
    same("after a change of the force");
    EXPECT_EQ(force[0]->nSums, 2);
    for (label c = 0; c < 2; ++c)
    {
        cloud[c]->addParticle(vector(0, 0, 2e-3), Zero, 1e-3, 0);
    }
    steps(20);
    same("after an insertion");
    EXPECT_EQ(force[0]->nSums, 3);
    for (label c = 0; c < 2; ++c) cloud[c]->removeParticle(1);
    steps(20);
    same("after a removal");
    EXPECT_EQ(force[0]->nSums, 4);
    for (label c = 0; c < 2; ++c) cloud[c]->reorderNow();
    steps(20);
    same("after a reorder");
    EXPECT_EQ(force[0]->nSums, 5);
    EXPECT_EQ(force[1]->nSums, 161);
    // The force acted: the particles' impulse from it
    const dem::particleField<vector>& J =
        cloud[0]->particles().field<vector>("forceImpulse");
    EXPECT_GT(mag(J.values()[0]), 0);
}
