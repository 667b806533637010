// Conservation in dense polydisperse systems of 1000 particles:
//   e = 1, mu = 0, in a closed box under gravity: total energy drift
//   below 1e-3 over 1e4 steps;
//   without gravity and walls, with friction and damping: linear and
//   angular momentum conserved to round-off.
#include "demTestTools.H"
#include <random>

using namespace demTest;

namespace
{
// 10^3 particles, diameters uniform in [0.8, 1.2] mm, on a lattice of
// spacing 1.1 mm (dense: many contacts), random velocities of 0.2 m/s
void fill(dem::demCloud& cloud)
{
    std::mt19937_64 gen(12345);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
    for (int k = 0; k < 10; ++k)
    {
        const double d = 1e-3*(1 + 0.2*u(gen));
        cloud.addParticle
        (
            vector(1.1e-3*(i + 0.5), 1.1e-3*(j + 0.5), 1.1e-3*(k + 0.5)),
            0.2*vector(u(gen), u(gen), u(gen)),
            d,
            (i + j + k) % 2
        );
    }
}

const std::string box =
    " walls {"
    " x0 { type plane; point (0 0 0); normal (1 0 0); material steel; }"
    " x1 { type plane; point (0.011 0 0); normal (-1 0 0); material steel; }"
    " y0 { type plane; point (0 0 0); normal (0 1 0); material steel; }"
    " y1 { type plane; point (0 0.011 0); normal (0 -1 0); material steel; }"
    " z0 { type plane; point (0 0 0); normal (0 0 1); material steel; }"
    " z1 { type plane; point (0 0 0.011); normal (0 0 -1); material steel; }"
    " }";
}


TEST(conservation, energyElasticFrictionless)
{
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 1.0, 0.0) + box,
        vector(0, 0, -9.81)
    );
    fill(*cloud);
    cloud->trackEnergy();
    cloud->step();
    auto energy = [&]()
    {
        return cloud->kineticEnergy() + cloud->potentialEnergy()
            + cloud->elasticEnergy();
    };
    const double e0 = energy();
    double maxDrift = 0;
    for (label s = 0; s < 10000; ++s)
    {
        cloud->step();
        maxDrift = max(maxDrift, std::abs(energy() - e0));
    }
    EXPECT_LT(maxDrift/std::abs(e0), 1e-3);
    EXPECT_GT(cloud->search().nBuilds(), 1);
}


TEST(conservation, momentumWithFriction)
{
    auto cloud = makeCloud(materials("linearSpringDashpot", 0.5, 0.5));
    fill(*cloud);
    const dem::particleStore& p = cloud->particles();
    const vector p0 = p.linearMomentum(), L0 = p.angularMomentum();
    double pScale = 0, LScale = 0;
    for (label i = 0; i < p.size(); ++i)
    {
        pScale += p.m()[i]*mag(p.U()[i]);
        LScale += p.m()[i]*mag(p.x()[i])*mag(p.U()[i]);
    }
    for (label s = 0; s < 2000; ++s) cloud->step();
    EXPECT_LT(mag(p.linearMomentum() - p0), 1e-11*pScale);
    EXPECT_LT(mag(p.angularMomentum() - L0), 1e-11*LScale);
    // The test is meaningful only with contacts and rotation
    EXPECT_GT(cloud->search().nPairs(), 1000);
    double spin = 0;
    for (label i = 0; i < p.size(); ++i) spin += mag(p.omega()[i]);
    EXPECT_GT(spin, 0);
}
