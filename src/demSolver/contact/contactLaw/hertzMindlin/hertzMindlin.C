#include "hertzMindlin.H"
#include "addToRunTimeSelectionTable.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(hertzMindlin, 0);
    addToRunTimeSelectionTable(contactLaw, hertzMindlin, dictionary);
}
}

Foam::dem::hertzMindlin::hertzMindlin(const dictionary& coeffs)
:
    contactLaw(coeffs),
    etaTRatio_
    (
        readScalarInRangeOrDefault(coeffs, "tangentialDampingRatio", 0.5, 0, 1)
    ),
    impactVelocity_
    (
        readScalarInRangeOrDefault
        (
            coeffs, "impactVelocity", 1, 0, unbounded, true
        )
    )
{}


Foam::scalar Foam::dem::hertzMindlin::restitution(const scalar eta)
{
    // RK4 on (u, v) with u'' = -max(0, u^1.5 + eta u^0.25 v) until the
    // force vanishes while separating (the speed is then constant) or the
    // overlap closes (eta = 0)
    auto acc = [eta](scalar u, scalar v)
    {
        const scalar up = std::max(u, scalar(0));
        const scalar f = up*std::sqrt(up) + eta*std::sqrt(std::sqrt(up))*v;
        return -std::max(f, scalar(0));
    };
    const scalar h = 2e-4;
    scalar u = 0, v = 1;
    for (label step = 0; step < 2000000; ++step)
    {
        const scalar k1u = v, k1v = acc(u, v);
        const scalar k2u = v + 0.5*h*k1v, k2v = acc(u + 0.5*h*k1u, v + 0.5*h*k1v);
        const scalar k3u = v + 0.5*h*k2v, k3v = acc(u + 0.5*h*k2u, v + 0.5*h*k2v);
        const scalar k4u = v + h*k3v, k4v = acc(u + h*k3u, v + h*k3v);
        const scalar un = u + h/6*(k1u + 2*k2u + 2*k3u + k4u);
        const scalar vn = v + h/6*(k1v + 2*k2v + 2*k3v + k4v);
        if (un < 0 && step > 0)
        {
            // Linear interpolation of v to the zero crossing
            const scalar s = u/(u - un);
            return -(v + s*(vn - v));
        }
        if (vn < 0 && acc(un, vn) == 0)
        {
            return -vn;
        }
        u = un;
        v = vn;
    }
    return 0;
}


Foam::scalar Foam::dem::hertzMindlin::dampingForRestitution(const scalar e)
{
    if (e >= 1)
    {
        return 0;
    }
    scalar lo = 0, hi = 1;
    while (restitution(hi) > e)
    {
        hi *= 2;
    }
    for (label it = 0; it < 60 && hi - lo > 1e-10*hi; ++it)
    {
        const scalar mid = 0.5*(lo + hi);
        (restitution(mid) > e ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


void Foam::dem::hertzMindlin::prepare
(
    pairCoeffs& c,
    const dictionary& matA,
    const dictionary& matB
) const
{
    if (c.Estar <= 0 || c.Gstar <= 0)
    {
        const dictionary& d = matA.found("youngsModulus") ? matB : matA;
        FatalIOErrorInFunction(d)
            << "hertzMindlin needs positive 'youngsModulus' [Pa] and "
            << "'poissonsRatio' in every material (missing in " << d.name()
            << ")" << exit(FatalIOError);
    }
    // Pairs often share e: cache the last few solutions
    static thread_local scalar lastE = -1, lastEta = 0;
    if (c.e != lastE)
    {
        lastE = c.e;
        lastEta = dampingForRestitution(c.e);
    }
    c.damping = lastEta;
    c.etaTRatio = etaTRatio_;
}


void Foam::dem::hertzMindlin::otherHertzStep
(
    const contactGeometry& g,
    const pairCoeffs& c,
    const scalar K,
    const scalar C,
    contactHistory& h,
    const scalar dt,
    normalResult& r
) const
{
    const scalar sd = std::sqrt(g.delta);
    const scalar cn = C*std::sqrt(sd);
    const scalar kt = 8*c.Gstar*std::sqrt(g.rEff*g.delta);
    const scalar etaT = c.etaTRatio*cn;
    if (C <= 0 || !startsInStep(g, h, dt))
    {
        const scalar fe = K*g.delta*sd, fu = fe + cn*g.vn, ke = 1.5*K*sd;
        if (h.state == contactHistory::dampedContact && fu + fu > fe)
        {
            const scalar f = max
            (
                dampedForce
                (
                    fu, g.vn, ke, cn, g.mEff, dt, lag, own, g.delta - h.dv
                ),
                scalar(0)
            );
            h.dv = g.delta;
            r = {f, f, kt, etaT};
            return;
        }
        otherStep
        (
            g, h, fe, ke, cn, 0.25*cn/g.delta, lag, own,
            c.e < dampedRestitution, dt, kt, etaT, r
        );
        return;
    }
    // Onset at sigma before the step's centre. Near the onset the speed
    // as a function of the overlap x is u = v - b x^5/4 - c x^5/2 (the
    // dashpot's exact first integral, the spring's first order); the time
    // t(x) = int dx/u (two-point Gauss) is inverted by one Newton step
    const scalar v = g.vn, m = g.mEff;
    const scalar b = C/(1.25*m), cs = K/(2.5*m*v);
    auto speed = [&](const scalar x)
    {
        return v - b*x*std::sqrt(std::sqrt(x)) - cs*x*x*std::sqrt(x);
    };
    auto overlapAt = [&](const scalar t)
    {
        const scalar x = v*t;
        const scalar tx =
            0.5*x
           *(
                1/max(speed(0.2113248654*x), 0.1*v)
              + 1/max(speed(0.7886751346*x), 0.1*v)
            );
        return max(x - (tx - t)*speed(x), scalar(0));
    };
    const scalar sigma = g.delta/v;
    const scalar eps = g.delta - overlapAt(sigma);
    // The second step's interval, [sigma + dt/2, sigma + 3dt/2] after the
    // onset: four RK4 steps of the two-body motion from the first step's
    // end (far enough from the onset for x^1/4 to be smooth)
    scalar x = overlapAt(sigma + 0.5*dt), u = speed(x);
    const scalar u1 = u;
    auto acc = [&](const scalar y, const scalar w)
    {
        const scalar q = std::sqrt(std::sqrt(max(y, scalar(0))));
        return -max(K*y*q*q + C*q*w, scalar(0))/m;
    };
    const scalar H = 0.25*dt;
    for (label k = 0; k < 4; ++k)
    {
        const scalar a1 = acc(x, u);
        const scalar a2 = acc(x + 0.5*H*u, u + 0.5*H*a1);
        const scalar a3 = acc(x + 0.5*H*(u + 0.5*H*a1), u + 0.5*H*a2);
        const scalar a4 = acc(x + H*(u + 0.5*H*a2), u + H*a3);
        x += H*(u + H/6*(a1 + a2 + a3));
        u += H/6*(a1 + 2*a2 + 2*a3 + a4);
    }
    // Damping at the overlap where the third step's interval begins
    const scalar eta3 = C*std::sqrt(std::sqrt(x));
    firstStep(g, h, m*(v - u1), m*(u1 - u), eps, eta3, dt, kt, etaT, r);
}


Foam::scalar Foam::dem::hertzMindlin::collisionTime
(
    const scalar mEff,
    const scalar rEff,
    const pairCoeffs& c
) const
{
    const scalar K = (4.0/3.0)*c.Estar*std::sqrt(rEff);
    const scalar v = impactVelocity_;
    const scalar deltaMax = std::pow(1.25*mEff*v*v/K, 0.4);
    return 2.9432*deltaMax/v;
}
