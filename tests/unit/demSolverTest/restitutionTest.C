// Head-on impacts: the measured restitution equals the requested e
// (tolerance 1 %) for both laws, unequal diameters and phases, and walls.
#include "demTestTools.H"
#include "hertzMindlin.H"

using namespace demTest;

namespace
{
struct impactCase { std::string law; double e; };

class restitution : public ::testing::TestWithParam<impactCase> {};

// Two particles of diameters d1, d2 and phases a, b approaching at 1 m/s
double pairRestitution(const impactCase& c, double d1, double d2, label ph2)
{
    auto cloud = makeCloud(materials(c.law, c.e, 0.0) + " collisionTimeRatio 100;");
    const double gap = 1e-5;
    cloud->addParticle(vector(0, 0, 0), vector(0.5, 0, 0), d1, 0);
    cloud->addParticle
    (
        vector(0.5*(d1 + d2) + gap, 0, 0), vector(-0.5, 0, 0), d2, ph2
    );
    const dem::particleStore& p = cloud->particles();
    bool touched = false;
    for (label s = 0; s < 200000; ++s)
    {
        cloud->step();
        const label i = indexOf(p, 0), j = indexOf(p, 1);
        const scalar dist = mag(p.x()[j] - p.x()[i]);
        if (dist < 0.5*(d1 + d2)) touched = true;
        else if (touched)
        {
            return (p.U()[j].x() - p.U()[i].x())/1.0;
        }
    }
    return -1;
}

double wallRestitution(const impactCase& c, double d)
{
    auto cloud = makeCloud
    (
        materials(c.law, c.e, 0.0)
      + " collisionTimeRatio 100;"
        " walls { floor { type plane; point (0 0 0); normal (0 0 1);"
        " material steel; } }"
    );
    cloud->addParticle(vector(0, 0, 0.5*d + 1e-5), vector(0, 0, -1), d, 1);
    const dem::particleStore& p = cloud->particles();
    bool touched = false;
    for (label s = 0; s < 200000; ++s)
    {
        cloud->step();
        if (p.x()[0].z() < 0.5*d) touched = true;
        else if (touched) return p.U()[0].z();
    }
    return -1;
}
}


TEST_P(restitution, equalSpheres)
{
    const impactCase c = GetParam();
    EXPECT_NEAR(pairRestitution(c, 1e-3, 1e-3, 0), c.e, 0.01*c.e);
}

TEST_P(restitution, sizeRatio5UnequalPhases)
{
    const impactCase c = GetParam();
    EXPECT_NEAR(pairRestitution(c, 1e-3, 5e-3, 1), c.e, 0.01*c.e);
}

TEST_P(restitution, wall)
{
    const impactCase c = GetParam();
    EXPECT_NEAR(wallRestitution(c, 2e-3), c.e, 0.01*c.e);
}

INSTANTIATE_TEST_SUITE_P
(
    laws,
    restitution,
    ::testing::Values
    (
        impactCase{"linearSpringDashpot", 0.1},
        impactCase{"linearSpringDashpot", 0.5},
        impactCase{"linearSpringDashpot", 0.9},
        impactCase{"linearSpringDashpot", 1.0},
        impactCase{"hertzMindlin", 0.1},
        impactCase{"hertzMindlin", 0.5},
        impactCase{"hertzMindlin", 0.9},
        impactCase{"hertzMindlin", 1.0}
    ),
    [](const ::testing::TestParamInfo<impactCase>& i)
    {
        return i.param.law + "_e" + std::to_string(int(100*i.param.e));
    }
);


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
