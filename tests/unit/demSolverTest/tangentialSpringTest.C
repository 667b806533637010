// The tangential spring's rotation into the new tangent plane: the series
// of the rescale (small turns) and the exact rescale (large turns) keep
// the spring's length and put it in the plane, and the step's force is
// the analytic -kt xi - etaT vt below the Coulomb limit.
#include "demTestTools.H"
#include "tangentialSpring.H"
#include <cmath>

using namespace demTest;

namespace
{
// A contact with normal n, tangential velocity vt, every other field zero
dem::contactGeometry contactAlong(const vector& n, const vector& vt)
{
    dem::contactGeometry g{};
    g.n = n;
    g.vt = vt;
    return g;
}
}


TEST(tangentialSpring, rotationKeepsLengthAtEveryTurn)
{
    const vector xi0(1e-6, 0, 0);
    // Turns of the normal from 1e-9 to 1 rad, on both sides of the
    // series' bound (q = sin^2 of the turn; bound 1e-6 near 1e-3 rad)
    for (const scalar theta : {1e-9, 1e-6, 1e-4, 9e-4, 1.1e-3, 1e-2, 0.3, 1.0})
    {
        const vector n(std::sin(theta), 0, std::cos(theta));
        vector xi = xi0;
        const vector ft = dem::tangentialSpring::force
        (
            xi, contactAlong(n, Zero), 1e3, 100, 0, 0.5, 1e-6
        );
        // Length kept to the rounding, no normal part left
        EXPECT_NEAR(mag(xi)/mag(xi0), 1, 4e-16) << "turn " << theta;
        EXPECT_LT(mag(xi & n), 1e-15*mag(xi0)) << "turn " << theta;
        // Direction: the exact projection of xi0, rescaled
        const vector xp = xi0 - (xi0 & n)*n;
        EXPECT_LT(mag(xi - xp*(mag(xi0)/mag(xp))), 4e-16*mag(xi0))
            << "turn " << theta;
        // Sticking: the spring's force
        EXPECT_LT(mag(ft + 100*xi), 1e-15*mag(ft)) << "turn " << theta;
    }
}


TEST(tangentialSpring, incrementAndDampingBelowTheLimit)
{
    const vector n(0, 0, 1);
    const vector vt(2e-3, -1e-3, 0);
    const scalar kt = 50, etaT = 0.2, dt = 1e-5;
    vector xi(3e-7, 1e-7, 0);
    const vector xiExpected = xi + vt*dt;
    const vector ft = dem::tangentialSpring::force
    (
        xi, contactAlong(n, vt), 10, kt, etaT, 0.5, dt
    );
    EXPECT_LT(mag(xi - xiExpected), 1e-15*mag(xiExpected));
    EXPECT_LT(mag(ft - (-kt*xiExpected - etaT*vt)), 1e-15*mag(ft));
}
