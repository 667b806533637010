// Contact durations against the analytic values:
//   linear: the clipped two-body solution's overlap time   (1 %)
//   Hertz (undamped): 2 delta_max/v0 int_0^1 dx/sqrt(1 - x^5/2)  (2 %)
#include "demTestTools.H"
#include "linearSpringDashpot.H"
#include "mathematicalConstants.H"

using namespace demTest;

namespace
{
// Duration of a head-on impact, contact start/end interpolated in time
double duration(const std::string& law, double e, double d, double v)
{
    auto cloud = makeCloud
    (
        materials(law, e, 0.0) + " collisionTimeRatio 400;"
    );
    cloud->addParticle(vector(0, 0, 0), vector(0.5*v, 0, 0), d, 0);
    cloud->addParticle(vector(d + 1e-6, 0, 0), vector(-0.5*v, 0, 0), d, 0);
    const dem::particleStore& p = cloud->particles();
    auto gap = [&]()
    {
        return mag(p.x()[indexOf(p, 1)] - p.x()[indexOf(p, 0)]) - d;
    };
    double tStart = -1, gPrev = gap(), tPrev = 0;
    for (label s = 0; s < 1000000; ++s)
    {
        cloud->step();
        const double gNow = gap(), tNow = cloud->time();
        if (tStart < 0 && gNow < 0)
        {
            tStart = tPrev + (tNow - tPrev)*gPrev/(gPrev - gNow);
        }
        else if (tStart >= 0 && gNow >= 0)
        {
            const double tEnd = tPrev + (tNow - tPrev)*gPrev/(gPrev - gNow);
            return tEnd - tStart;
        }
        gPrev = gNow;
        tPrev = tNow;
    }
    return -1;
}
}


TEST(contactDuration, linearDamped)
{
    // Clipped force: it vanishes at omega0 tF, the overlap closes at
    // tF + delta(tF)/e (linearSpringDashpot::restitution)
    const double d = 1e-3, kn = 1000, e = 0.5;
    const double m = 2500*constant::mathematical::pi*d*d*d/6;
    const double mEff = 0.5*m;
    double tOverlap = 0;
    dem::linearSpringDashpot::restitution
    (
        dem::linearSpringDashpot::dampingRatio(e), nullptr, &tOverlap
    );
    const double tc = tOverlap*std::sqrt(mEff/kn);
    EXPECT_NEAR(duration("linearSpringDashpot", e, d, 1.0), tc, 0.01*tc);
}


TEST(contactDuration, hertzUndamped)
{
    const double d = 1e-3, v = 1.0, E = 5e7, nu = 0.3;
    const double m = 2500*constant::mathematical::pi*d*d*d/6;
    const double mEff = 0.5*m, rEff = 0.25*d;
    const double Estar = 1/(2*(1 - nu*nu)/E);
    const double K = 4.0/3.0*Estar*std::sqrt(rEff);
    const double deltaMax = std::pow(5*mEff*v*v/(4*K), 0.4);
    // int_0^1 (1 - x^2.5)^-1/2 dx = sqrt(pi) Gamma(7/5)/Gamma(9/10)
    const double I =
        std::sqrt(constant::mathematical::pi)*std::tgamma(1.4)/std::tgamma(0.9);
    const double tc = 2*deltaMax/v*I;
    EXPECT_NEAR(duration("hertzMindlin", 1.0, d, v), tc, 0.02*tc);
}


TEST(timeStep, tooLargeIsAnError)
{
    auto cloud = makeCloud
    (
        materials("linearSpringDashpot", 0.5, 0.0) + " timeStep 1e-3;"
    );
    cloud->addParticle(vector(0, 0, 0), Zero, 1e-3, 0);
    EXPECT_THROW(cloud->step(), Foam::error);
}


TEST(timeStep, derivedFromCollisionTime)
{
    auto cloud = makeCloud(materials("linearSpringDashpot", 0.5, 0.0));
    const double d = 1e-3;
    cloud->addParticle(vector(0, 0, 0), Zero, d, 0);
    cloud->setTimeStep();
    const double m = 2500*constant::mathematical::pi*d*d*d/6;
    const double tc = constant::mathematical::pi*std::sqrt(0.5*m/1000);
    EXPECT_NEAR(cloud->deltaT(), tc/50, 1e-12*tc);
}
