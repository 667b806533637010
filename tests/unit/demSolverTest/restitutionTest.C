// Head-on impacts at 1 m/s, swept over 16 contact phases evenly spread
// within a step (the first overlap 2 + k/16 steps after the start, k = 0
// ... 15): the measured restitution equals the requested e, and the
// linear law's overlap duration equals the analytic one (tolerances in
// phaseSwept, what the laws guarantee, doc/demProperties.md), for both
// laws, e on both sides of contactLaw::dampedRestitution, equal spheres,
// size ratio 3, size ratio 5 with two phases, and a wall, at 10, 20, 30
// and 50 steps per collision time of that contact (the law's collisionTime of
// the pair's effective mass and radius).
#include "demTestTools.H"
#include "hertzMindlin.H"
#include "linearSpringDashpot.H"
#include "mathematicalConstants.H"
#include <cstdio>
#include <functional>
#include <sstream>

using namespace demTest;

namespace
{
const label nPhases = 16;

struct impactCase { std::string law; double e; };

//- Geometry of an impact: diameters, phase of the second body (-1: the
//- floor wall of material steel)
struct body { double d1; double d2; label ph1; label ph2; };

const body geometries[] =
{
    {1e-3, 1e-3, 0, 0},     // equal spheres
    {1e-3, 3e-3, 0, 0},     // size ratio 3
    {1e-3, 5e-3, 0, 1},     // size ratio 5, two phases
    {2e-3, 0, 1, -1}        // sphere on a wall
};
const char* geometryName[] = {"equal", "ratio3", "ratio5", "wall"};

struct impactResult { double e; double duration; };

const std::string floorWall =
    " walls { floor { type plane; point (0 0 0); normal (0 0 1);"
    " material steel; } }";

//- Collision time of the contact of geometry b
double contactTime(const impactCase& c, const body& b)
{
    auto cloud = makeCloud(materials(c.law, c.e, 0.0) + floorWall);
    const double r1 = 0.5*b.d1, r2 = 0.5*b.d2;
    const double rho[2] = {2500, 7800};
    const double pi = constant::mathematical::pi;
    const double m1 = rho[b.ph1]*pi*pow3(b.d1)/6;
    const dem::materialTable& mats = cloud->materials();
    if (b.ph2 < 0)
    {
        const label wm = cloud->walls()[0].material();
        return cloud->law().collisionTime(m1, r1, mats.pair(b.ph1, wm));
    }
    const double m2 = rho[b.ph2]*pi*pow3(b.d2)/6;
    return cloud->law().collisionTime
    (
        m1*m2/(m1 + m2), r1*r2/(r1 + r2), mats.pair(b.ph1, b.ph2)
    );
}

//- Impact at 1 m/s whose first overlap comes at phase (in steps) after a
//- step; restitution from the velocities once apart, overlap duration
//- with start and end interpolated in time
impactResult impact
(
    const impactCase& c,
    const body& b,
    const double ratio,
    const double phase
)
{
    const double dt = contactTime(c, b)/ratio;
    std::ostringstream os;
    os.precision(17);
    os  << " collisionTimeRatio 1; timeStep " << dt << ";";
    auto cloud = makeCloud
    (
        materials(c.law, c.e, 0.0) + os.str() + (b.ph2 < 0 ? floorWall : "")
    );
    // The gap closes at 1 m/s: first overlap (2 + phase) steps from now
    const double gap = (2 + phase)*dt*1.0;
    const dem::particleStore& p = cloud->particles();
    std::function<double()> overlap;
    std::function<double()> speed;
    if (b.ph2 < 0)
    {
        cloud->addParticle(vector(0, 0, 0.5*b.d1 + gap), vector(0, 0, -1), b.d1, b.ph1);
        overlap = [&]() { return 0.5*b.d1 - p.x()[0].z(); };
        speed = [&]() { return p.U()[0].z(); };
    }
    else
    {
        cloud->addParticle(vector(0, 0, 0), vector(0.5, 0, 0), b.d1, b.ph1);
        cloud->addParticle
        (
            vector(0.5*(b.d1 + b.d2) + gap, 0, 0), vector(-0.5, 0, 0),
            b.d2, b.ph2
        );
        overlap = [&]()
        {
            return 0.5*(b.d1 + b.d2) - mag(p.x()[indexOf(p, 1)] - p.x()[indexOf(p, 0)]);
        };
        speed = [&]() { return p.U()[indexOf(p, 1)].x() - p.U()[indexOf(p, 0)].x(); };
    }
    double tStart = -1, prev = overlap(), tPrev = 0;
    for (label s = 0; s < 100000; ++s)
    {
        cloud->step();
        const double now = overlap(), t = cloud->time();
        if (tStart < 0 && now > 0)
        {
            tStart = tPrev + (t - tPrev)*prev/(prev - now);
        }
        else if (tStart >= 0 && now <= 0)
        {
            const double tEnd = tPrev + (t - tPrev)*prev/(prev - now);
            return {speed(), tEnd - tStart};
        }
        prev = now;
        tPrev = t;
    }
    return {-1, -1};
}

//- Overlap duration of the linear law (two-body solution) [s]
double linearDuration(const impactCase& c, const body& b)
{
    // collisionTime = pi/omega0
    double tOverlap = 0;
    dem::linearSpringDashpot::restitution
    (
        dem::linearSpringDashpot::dampingRatio(c.e), nullptr, &tOverlap
    );
    return tOverlap*contactTime(c, b)/constant::mathematical::pi;
}

class restitution : public ::testing::TestWithParam<impactCase> {};
}


TEST_P(restitution, phaseSwept)
{
    const impactCase c = GetParam();
    const bool linear = c.law == "linearSpringDashpot";
    for (const double ratio : {10.0, 20.0, 30.0, 50.0})
    {
        // Worst relative errors of e over the phases and geometries
        // (measured, then the tolerance), ratio 20, 30, 50: linear 0.116,
        // 0.081, 0.036 % (0.15, 0.1, 0.05 %) for every e; Hertz, e < 0.3
        // (the pairs with the dashpot's own lag) 0.414, 0.106, 0.047 %
        // (0.5, 0.15, 0.06 %), e >= 0.3 0.160, 0.079, 0.025 % (0.2, 0.15,
        // 0.06 %). Linear law's overlap duration: 0.50, 0.16, 0.056 %
        // (0.6, 0.2, 0.075 %)
        const bool low = c.e < dem::contactLaw::dampedRestitution;
        // Ratio 10 (measured, then the tolerance): linear e >= 0.5 0.30 %
        // (0.4 %), duration 0.44 % (0.5 %); e < 0.5 5.2 % at e = 0.1
        // (5.5 %), duration 4.3 % (4.5 %); Hertz e >= 0.5 0.75 % (0.8 %),
        // e = 0.3 1.5 % (1.6 %), e < 0.3 29 % at e = 0.1 (30 %): a
        // strongly damped contact lasts too few steps at 10
        const double eTol =
            ratio < 15
          ? (
                linear
              ? (c.e < 0.5 ? 0.055 : 0.004)
              : (low ? 0.3 : (c.e < 0.5 ? 0.016 : 0.008))
            )
          : linear
          ? (ratio < 25 ? 0.0015 : (ratio < 40 ? 0.001 : 0.0005))
          : (ratio < 25 ? (low ? 0.005 : 0.002) : (ratio < 40 ? 0.0015 : 0.0006));
        const double tTol =
            ratio < 15 ? (c.e < 0.5 ? 0.045 : 0.005)
          : ratio < 25 ? 0.006 : (ratio < 40 ? 0.002 : 0.00075);
        for (int k = 0; k < 4; ++k)
        {
            const body& b = geometries[k];
            const double tRef = linear ? linearDuration(c, b) : 0;
            double eMin = GREAT, eMax = -GREAT, worstT = 0;
            for (label ph = 0; ph < nPhases; ++ph)
            {
                const impactResult r = impact(c, b, ratio, scalar(ph)/nPhases);
                eMin = min(eMin, r.e);
                eMax = max(eMax, r.e);
                if (linear) worstT = max(worstT, std::abs(r.duration/tRef - 1));
            }
            const double worst = max(eMax - c.e, c.e - eMin)/c.e;
            std::printf
            (
                "[ phases   ] %s e %.2f ratio %2.0f %-6s: e in [%.5f, %.5f], "
                "worst %.3f %%, duration %.3f %%\n",
                c.law.c_str(), c.e, ratio, geometryName[k], eMin, eMax,
                100*worst, 100*worstT
            );
            EXPECT_LT(worst, eTol) << geometryName[k] << " ratio " << ratio;
            if (linear)
            {
                EXPECT_LT(worstT, tTol) << geometryName[k] << " ratio " << ratio;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P
(
    laws,
    restitution,
    ::testing::Values
    (
        impactCase{"linearSpringDashpot", 0.1},
        impactCase{"linearSpringDashpot", 0.2},
        impactCase{"linearSpringDashpot", 0.25},
        impactCase{"linearSpringDashpot", 0.3},
        impactCase{"linearSpringDashpot", 0.5},
        impactCase{"linearSpringDashpot", 0.75},
        impactCase{"linearSpringDashpot", 0.9},
        impactCase{"linearSpringDashpot", 1.0},
        impactCase{"hertzMindlin", 0.1},
        impactCase{"hertzMindlin", 0.2},
        impactCase{"hertzMindlin", 0.25},
        impactCase{"hertzMindlin", 0.3},
        impactCase{"hertzMindlin", 0.5},
        impactCase{"hertzMindlin", 0.75},
        impactCase{"hertzMindlin", 0.9},
        impactCase{"hertzMindlin", 1.0}
    ),
    [](const ::testing::TestParamInfo<impactCase>& i)
    {
        return i.param.law + "_e" + std::to_string(lround(100*i.param.e));
    }
);


TEST(linearDamping, clippedSolution)
{
    // The inverse map reproduces e to 1e-12 on both sides of critical
    // damping (e = exp(-2)); undamped: e = 1, force and overlap last pi
    for (const double e : {0.05, 0.1, std::exp(-2.0), 0.3, 0.7, 0.95})
    {
        const double zeta = dem::linearSpringDashpot::dampingRatio(e);
        EXPECT_NEAR(dem::linearSpringDashpot::restitution(zeta), e, 1e-12);
    }
    EXPECT_GT(dem::linearSpringDashpot::dampingRatio(0.1), 1);
    EXPECT_LT(dem::linearSpringDashpot::dampingRatio(0.2), 1);
    double tF = 0, tO = 0;
    EXPECT_NEAR(dem::linearSpringDashpot::restitution(0, &tF, &tO), 1, 1e-12);
    EXPECT_NEAR(tF, constant::mathematical::pi, 1e-12);
    EXPECT_NEAR(tO, constant::mathematical::pi, 1e-12);
    // Critical damping: delta = t exp(-t), the force delta + 2 delta'
    // vanishes at t = 2, e = exp(-2), overlap 2 + delta(2)/e = 4
    EXPECT_NEAR(dem::linearSpringDashpot::restitution(1, &tF, &tO), std::exp(-2.0), 1e-12);
    EXPECT_NEAR(tF, 2, 1e-12);
    EXPECT_NEAR(tO, 4, 1e-12);
}


TEST(hertzDamping, dimensionlessSolution)
{
    // The inverse map reproduces e to 1e-6 and is monotone
    for (const double e : {0.05, 0.3, 0.7, 0.95})
    {
        const double eta = dem::hertzMindlin::dampingForRestitution(e);
        EXPECT_NEAR(dem::hertzMindlin::restitution(eta), e, 1e-6);
    }
    EXPECT_GT
    (
        dem::hertzMindlin::dampingForRestitution(0.3),
        dem::hertzMindlin::dampingForRestitution(0.7)
    );
}


TEST(restitution, dampedPairsKeepTheLastOverlap)
{
    // Equal spheres at 1 m/s, ratio 20: past its onset steps a contact of
    // a pair below dampedRestitution (0.3) goes on as dampedContact,
    // keeping the overlap of its last evaluation (this step's) for the
    // next step, any other as inContact with dv 0
    for (const std::string law : {"linearSpringDashpot", "hertzMindlin"})
    {
        for (const double e : {0.29, 0.31})
        {
            const impactCase c{law, e};
            const body& b = geometries[0];
            std::ostringstream os;
            os.precision(17);
            os  << " collisionTimeRatio 1; timeStep "
                << contactTime(c, b)/20 << ";";
            auto cloud = makeCloud(materials(law, e, 0.0) + os.str());
            cloud->addParticle(vector(0, 0, 0), vector(0.5, 0, 0), b.d1, 0);
            cloud->addParticle(vector(b.d1 + 1e-6, 0, 0), vector(-0.5, 0, 0), b.d2, 0);
            const dem::particleStore& p = cloud->particles();
            auto overlap = [&]()
            {
                return b.d1 - mag(p.x()[indexOf(p, 1)] - p.x()[indexOf(p, 0)]);
            };
            label inContact = 0;
            while (inContact < 5)
            {
                cloud->step();
                inContact += overlap() > 0;
            }
            ASSERT_EQ(cloud->search().nPairs(), 1);
            const dem::contactHistory& h = cloud->pairHistory(0);
            if (e < dem::contactLaw::dampedRestitution)
            {
                EXPECT_EQ(h.state, dem::contactHistory::dampedContact) << law;
                EXPECT_NEAR(h.dv, overlap(), 1e-12*b.d1) << law;
            }
            else
            {
                EXPECT_EQ(h.state, dem::contactHistory::inContact) << law;
                EXPECT_EQ(h.dv, 0) << law;
            }
        }
    }
}
