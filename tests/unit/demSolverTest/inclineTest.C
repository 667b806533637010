// A sphere on a floor under tilted gravity (an incline of angle theta):
//   rolling without slip:   a = 5/7 g sin(theta)          (1 %)
//   sliding, tan > 7/2 mu:  a = g (sin(theta) - mu cos(theta))  (1 %)
#include "demTestTools.H"
#include "mathematicalConstants.H"

using namespace demTest;

namespace
{
double acceleration(const std::string& law, double thetaDeg, double mu)
{
    const double th = thetaDeg*constant::mathematical::pi/180;
    const vector g(9.81*std::sin(th), 0, -9.81*std::cos(th));
    auto cloud = makeCloud
    (
        materials(law, 0.5, mu)
      + " walls { floor { type plane; point (0 0 0); normal (0 0 1);"
        " material steel; } }",
        g
    );
    const double d = 2e-3;
    const double m = 2500*constant::mathematical::pi*d*d*d/6;
    cloud->addParticle
    (
        vector(0, 0, 0.5*d - m*9.81*std::cos(th)/1000), Zero, d, 0
    );
    const dem::particleStore& p = cloud->particles();
    // Least-squares slope of U_x(t) over 0.02-0.1 s
    double st = 0, su = 0, stt = 0, stu = 0;
    label n = 0;
    while (cloud->time() < 0.1)
    {
        cloud->step();
        if (cloud->time() > 0.02)
        {
            const double t = cloud->time(), u = p.U()[0].x();
            st += t; su += u; stt += t*t; stu += t*u; ++n;
        }
    }
    return (n*stu - st*su)/(n*stt - st*st);
}
}


TEST(incline, rollingWithoutSlipLinear)
{
    const double a = acceleration("linearSpringDashpot", 20, 0.5);
    const double ref = 5.0/7.0*9.81*std::sin(20*constant::mathematical::pi/180);
    EXPECT_NEAR(a, ref, 0.01*ref);
}


TEST(incline, rollingWithoutSlipHertz)
{
    const double a = acceleration("hertzMindlin", 20, 0.5);
    const double ref = 5.0/7.0*9.81*std::sin(20*constant::mathematical::pi/180);
    EXPECT_NEAR(a, ref, 0.01*ref);
}


TEST(incline, sliding)
{
    const double th = 40*constant::mathematical::pi/180, mu = 0.1;
    ASSERT_GT(std::tan(th), 3.5*mu);
    const double a = acceleration("linearSpringDashpot", 40, mu);
    const double ref = 9.81*(std::sin(th) - mu*std::cos(th));
    EXPECT_NEAR(a, ref, 0.01*ref);
}
