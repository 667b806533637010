#include "linearSpringDashpot.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(linearSpringDashpot, 0);
    addToRunTimeSelectionTable(contactLaw, linearSpringDashpot, dictionary);
}
}

Foam::dem::linearSpringDashpot::linearSpringDashpot(const dictionary& coeffs)
:
    contactLaw(coeffs),
    etaTRatio_
    (
        readScalarInRangeOrDefault(coeffs, "tangentialDampingRatio", 0.5, 0, 1)
    )
{}


void Foam::dem::linearSpringDashpot::onsetMotion
(
    const scalar gamma,
    const scalar w0,
    const scalar s,
    scalar& delta,
    scalar& u
)
{
    // delta = exp(-gamma s) S, u = exp(-gamma s)(C - gamma S) with S, C
    // the sine and cosine of w = sqrt(w0^2 - gamma^2), or their hyperbolic
    // forms for w^2 < 0
    const scalar w2 = w0*w0 - gamma*gamma;
    const scalar x = w2*s*s;
    scalar S, C;
    if (std::abs(x) < 1e-6)
    {
        S = s*(1 - x/6*(1 - x/20));
        C = 1 - x/2*(1 - x/12);
    }
    else if (x > 0)
    {
        const scalar w = std::sqrt(w2);
        S = std::sin(w*s)/w;
        C = std::cos(w*s);
    }
    else
    {
        const scalar w = std::sqrt(-w2);
        S = std::sinh(w*s)/w;
        C = std::cosh(w*s);
    }
    const scalar decay = std::exp(-gamma*s);
    delta = decay*S;
    u = decay*(C - gamma*S);
}


Foam::scalar Foam::dem::linearSpringDashpot::restitution
(
    const scalar zeta,
    scalar* forceTime,
    scalar* overlapTime
)
{
    // Dimensionless (omega0 = 1, impact speed 1): the force
    // delta + 2 zeta delta' vanishes at t
    scalar t = constant::mathematical::pi;
    if (zeta > 0)
    {
        const scalar w2 = 1 - zeta*zeta;
        if (std::abs(w2) < 1e-12)
        {
            t = 2;
        }
        else if (w2 > 0)
        {
            const scalar w = std::sqrt(w2);
            t = std::atan2(2*zeta*w, 2*zeta*zeta - 1)/w;
        }
        else
        {
            const scalar w = std::sqrt(-w2);
            t = std::atanh(2*zeta*w/(2*zeta*zeta - 1))/w;
        }
    }
    scalar delta, u;
    onsetMotion(max(zeta, scalar(0)), 1, t, delta, u);
    const scalar e = -u;
    if (forceTime) *forceTime = t;
    if (overlapTime) *overlapTime = t + delta/e;
    return e;
}


Foam::scalar Foam::dem::linearSpringDashpot::dampingRatio(const scalar e)
{
    if (e >= 1)
    {
        return 0;
    }
    scalar lo = 0, hi = 1;
    while (restitution(hi) > e && hi < 1e6)
    {
        hi *= 2;
    }
    for (label it = 0; it < 200 && hi - lo > 1e-15*hi; ++it)
    {
        const scalar mid = 0.5*(lo + hi);
        (restitution(mid) > e ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


void Foam::dem::linearSpringDashpot::otherLinearStep
(
    const contactGeometry& g,
    const pairCoeffs& c,
    contactHistory& h,
    const scalar dt,
    normalResult& r
) const
{
    const scalar etaN = c.damping*std::sqrt(g.mEff);
    const scalar etaT = c.etaTRatio*etaN;
    if (etaN <= 0 || !startsInStep(g, h, dt))
    {
        otherStep(g, h, c.kn*g.delta, c.kn, etaN, 0, dt, c.kt, etaT, r);
        return;
    }
    const scalar v = g.vn, m = g.mEff;
    const scalar gamma = 0.5*etaN/m, w0 = std::sqrt(c.kn/m);
    const scalar sigma = g.delta/v;
    // Speeds at the first step's end and the second's, overlap at the
    // first step's centre (per unit impact speed)
    scalar d, u, u1, u2;
    onsetMotion(gamma, w0, sigma + 0.5*dt, d, u1);
    onsetMotion(gamma, w0, sigma + 1.5*dt, d, u2);
    onsetMotion(gamma, w0, sigma, d, u);
    firstStep
    (
        g, h, m*v*(1 - u1), m*v*(u1 - u2), g.delta - v*d, etaN, dt, c.kt,
        etaT, r
    );
}


void Foam::dem::linearSpringDashpot::prepare
(
    pairCoeffs& c,
    const dictionary& matA,
    const dictionary& matB
) const
{
    if (c.kn <= 0 || c.kt <= 0)
    {
        const dictionary& d = matA.found("kn") ? matB : matA;
        FatalIOErrorInFunction(d)
            << "linearSpringDashpot needs a positive 'kn' [N/m] in every "
            << "material (missing in " << d.name() << ")" << exit(FatalIOError);
    }
    c.damping = 2*dampingRatio(c.e)*std::sqrt(c.kn);
    c.etaTRatio = etaTRatio_;
}


Foam::scalar Foam::dem::linearSpringDashpot::collisionTime
(
    const scalar mEff,
    const scalar rEff,
    const pairCoeffs& c
) const
{
    return constant::mathematical::pi*std::sqrt(mEff/c.kn);
}
