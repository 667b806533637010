// Oblique impacts that slide throughout (Walton's relations for rigid
// spheres): tangential impulse J_t = mu J_n, J_n = (1 + e) m* v_n, so
//   sphere on a wall:  dv_t = -mu (1 + e) v_n, d omega = 5 J_t/(2 m r)
//   equal spheres:     each dv_t = -J_t/m, d omega = 5 J_t/(2 m r)
// Sliding throughout needs tan(theta) > 7/2 mu (1 + e): 70 degrees with
// mu = 0.3 and 45 degrees with mu = 0.1 (45 degrees with mu = 0.3 sticks).
// Stiff contacts (overlap below 0.1 % of r), both laws, 8 contact phases;
// tolerance 1 % of the Walton values.
#include "demTestTools.H"
#include "mathematicalConstants.H"
#include <string>
#include <utility>

using namespace demTest;

namespace
{
struct obliqueCase { std::string law; double angle; double mu; double e; };

class waltonImpact : public ::testing::TestWithParam<obliqueCase> {};

const double d = 2e-3, vImpact = 1.0;

std::string stiff(const obliqueCase& c)
{
    // kn and E 1e4 times the tests' defaults: the overlap stays below
    // 0.1 % of r at 1 m/s and the normal turns by 1e-3 during a contact
    std::string s = materials(c.law, c.e, c.mu);
    for (const auto& r : {std::make_pair("kn 1000", "kn 1e7"), std::make_pair("youngsModulus 5e7", "youngsModulus 5e11")})
    {
        for (size_t k = s.find(r.first); k != std::string::npos; k = s.find(r.first, k))
        {
            s.replace(k, std::string(r.first).size(), r.second);
        }
    }
    return s;
}

struct impulses { double dvn; double dvt; double dOmega; };

//- Sphere (phase a) on the floor, first overlap (2 + phase) steps in
impulses onWall(const obliqueCase& c, const double phase)
{
    const double theta = c.angle*constant::mathematical::pi/180;
    const double vn = vImpact*std::cos(theta), vt = vImpact*std::sin(theta);
    auto cloud = makeCloud
    (
        stiff(c)
      + " walls { floor { type plane; point (0 0 0); normal (0 0 1);"
        " material steel; } }"
    );
    cloud->addParticle(vector(0, 0, 0.5*d + 1), vector(vt, 0, -vn), d, 0);
    cloud->setTimeStep();
    dem::particleStore& p = cloud->particles();
    p.x()[0].z() = 0.5*d + (2 + phase)*cloud->deltaT()*vn;
    cloud->invalidateLists();
    bool touched = false;
    for (label s = 0; s < 100000; ++s)
    {
        cloud->step();
        if (p.x()[0].z() < 0.5*d) touched = true;
        else if (touched) break;
    }
    EXPECT_TRUE(touched);
    return {p.U()[0].z() + vn, p.U()[0].x() - vt, p.omega()[0].y()};
}

//- Two equal spheres (phase a), normal along x, relative tangential
//- velocity vt along y
impulses pair(const obliqueCase& c, const double phase)
{
    const double theta = c.angle*constant::mathematical::pi/180;
    const double vn = vImpact*std::cos(theta), vt = vImpact*std::sin(theta);
    auto cloud = makeCloud(stiff(c));
    cloud->addParticle(vector(0, 0, 0), vector(0.5*vn, 0.5*vt, 0), d, 0);
    cloud->addParticle(vector(1, 0, 0), vector(-0.5*vn, -0.5*vt, 0), d, 0);
    cloud->setTimeStep();
    dem::particleStore& p = cloud->particles();
    const label j = indexOf(p, 1);
    p.x()[j].x() = d + (2 + phase)*cloud->deltaT()*vn;
    cloud->invalidateLists();
    bool touched = false;
    for (label s = 0; s < 100000; ++s)
    {
        cloud->step();
        const label a = indexOf(p, 0), b = indexOf(p, 1);
        if (mag(p.x()[b] - p.x()[a]) < d) touched = true;
        else if (touched) break;
    }
    EXPECT_TRUE(touched);
    const label a = indexOf(p, 0);
    // Sphere 0: normal impulse -J_n along x, tangential -J_t along y, spin
    // -z (its contact point is at +x r)
    return {0.5*vn - p.U()[a].x(), p.U()[a].y() - 0.5*vt, -p.omega()[a].z()};
}
}


TEST_P(waltonImpact, sliding)
{
    const obliqueCase c = GetParam();
    const double theta = c.angle*constant::mathematical::pi/180;
    const double vn = vImpact*std::cos(theta);
    ASSERT_GT(std::tan(theta), 3.5*c.mu*(1 + c.e));
    for (label ph = 0; ph < 8; ++ph)
    {
        // Wall: m* = m; dv_n = (1 + e) vn
        const impulses w = onWall(c, ph/8.0);
        const double dvnW = (1 + c.e)*vn;
        EXPECT_NEAR(w.dvn, dvnW, 0.01*dvnW);
        EXPECT_NEAR(-w.dvt, c.mu*dvnW, 0.01*c.mu*dvnW) << "phase " << ph;
        const double omegaW = 5*c.mu*dvnW/d;
        EXPECT_NEAR(w.dOmega, omegaW, 0.01*omegaW) << "phase " << ph;

        // Equal spheres: m* = m/2, each dv_n = (1 + e) vn/2
        const impulses q = pair(c, ph/8.0);
        const double dvnP = 0.5*(1 + c.e)*vn;
        EXPECT_NEAR(q.dvn, dvnP, 0.01*dvnP);
        EXPECT_NEAR(-q.dvt, c.mu*dvnP, 0.01*c.mu*dvnP) << "phase " << ph;
        const double omegaP = 5*c.mu*dvnP/d;
        EXPECT_NEAR(q.dOmega, omegaP, 0.01*omegaP) << "phase " << ph;
    }
}

INSTANTIATE_TEST_SUITE_P
(
    walton,
    waltonImpact,
    ::testing::Values
    (
        obliqueCase{"linearSpringDashpot", 70, 0.3, 0.5},
        obliqueCase{"linearSpringDashpot", 70, 0.3, 0.1},
        obliqueCase{"linearSpringDashpot", 45, 0.1, 0.5},
        obliqueCase{"linearSpringDashpot", 45, 0.1, 0.9},
        obliqueCase{"hertzMindlin", 70, 0.3, 0.5},
        obliqueCase{"hertzMindlin", 45, 0.1, 0.5}
    ),
    [](const ::testing::TestParamInfo<obliqueCase>& i)
    {
        return i.param.law + "_" + std::to_string(int(i.param.angle))
            + "deg_mu" + std::to_string(int(100*i.param.mu))
            + "_e" + std::to_string(int(100*i.param.e));
    }
);
