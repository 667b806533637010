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


Foam::scalar Foam::dem::linearSpringDashpot::forceZero
(
    const scalar gamma,
    const scalar w0,
    const scalar F0,
    const scalar q
)
{
    // F(s) exp(gamma s) = F0 C + q S, C and S the cosine and sine (over w)
    // of w = sqrt(w0^2 - gamma^2) or their hyperbolic forms; F0 > 0
    const scalar w2 = w0*w0 - gamma*gamma;
    if (std::abs(w2) < 1e-12*w0*w0)
    {
        return q < 0 ? -F0/q : GREAT;
    }
    if (w2 > 0)
    {
        const scalar w = std::sqrt(w2);
        return std::atan2(F0*w, -q)/w;
    }
    const scalar w = std::sqrt(-w2);
    if (q >= 0 || F0*w >= -q)
    {
        return GREAT;
    }
    return std::atanh(-F0*w/q)/w;
}


void Foam::dem::linearSpringDashpot::onsetSteps
(
    const contactGeometry& g,
    contactHistory& h,
    const scalar eta,
    const scalar k,
    const scalar dt,
    scalar& f
)
{
    const scalar m = g.mEff, gamma = 0.5*eta/m, w0 = std::sqrt(k/m);
    const scalar c = m/(dt*dt);
    scalar d1, d2, d3, u;
    if (h.state == contactHistory::newContact)
    {
        // First step: the next overlap on the two-body solution from the
        // onset sigma before this step, unless the second step's force
        // would then pull (a strongly damped contact that began about a
        // step ago): then the overlap after next, with no second force
        // (kept as -sigma)
        const scalar v = g.vn, sigma = g.delta/v;
        onsetMotion(gamma, w0, sigma + dt, d1, u);
        onsetMotion(gamma, w0, sigma + 2*dt, d2, u);
        h.state = contactHistory::firstStepDone;
        if (2*d1 - sigma - d2 >= 0)
        {
            f = c*(g.delta + v*dt - v*d1);
            h.dv = sigma;
        }
        else
        {
            f = 0.5*c*(g.delta + 2*v*dt - v*d2);
            h.dv = -sigma;
        }
        return;
    }
    // Second step: the impact speed from this overlap; the force that
    // puts the next overlap on the solution, and sets the third step's,
    // the solution's own (its second difference)
    const scalar sigma = mag(h.dv);
    onsetMotion(gamma, w0, sigma + dt, d1, u);
    onsetMotion(gamma, w0, sigma + 2*dt, d2, u);
    onsetMotion(gamma, w0, sigma + 3*dt, d3, u);
    h.state = contactHistory::secondStepDone;
    if (h.dv > 0)
    {
        const scalar v = g.delta/d1;
        f = c*(2*g.delta - v*sigma - v*d2);
        h.dv = max(c*v*(2*d2 - d1 - d3), scalar(0))*dt/m;
    }
    else
    {
        // This overlap is halfway between the first's and the next
        const scalar v = 2*g.delta/(sigma + d2);
        f = 0;
        h.dv = max(c*(v*d2 + g.delta - v*sigma - v*d3), scalar(0))*dt/m;
    }
}


Foam::scalar Foam::dem::linearSpringDashpot::endStep
(
    const contactGeometry& g,
    contactHistory& h,
    const scalar eta,
    const scalar k,
    const scalar dt
)
{
    // The two-body solution through this overlap and the last one: the
    // last kept (dampedContact) or from the predicted speed less the half
    // step of the contact's own force at the last step (estimated from
    // this one and its rate)
    const scalar m = g.mEff, delta = g.delta, v = g.vn, fu = k*delta + eta*v;
    const bool damped = h.state == contactHistory::dampedContact;
    scalar last = h.dv;
    if (damped)
    {
        h.dv = delta;
    }
    else
    {
        const scalar fLast = max(fu - dt*(k*v - eta*fu/m), scalar(0));
        last = delta - (v + 0.5*dt*fLast/m)*dt;
    }
    const scalar D = delta - last;
    // Its force now and at the next step, F0 and F1, in units m*/dt^2:
    // series in a = k dt^2/m* and b = eta dt/m* to second order, their
    // remainders below (a + b)^3 (delta + |D|) for a + b < 0.6. F0 below
    // zero: the force has vanished (as below, 0). Both positive: it does
    // not vanish within the step (it has at most one zero in less than
    // half a period), the ordinary force
    const scalar im = 1/m, a = k*dt*dt*im, b = eta*dt*im, s = a + b;
    if (s < 0.6)
    {
        const scalar tol = s*s*s*(delta + mag(D));
        const scalar F0s = delta*a*(1 - 0.5*b) + D*b*(1 - 0.5*b + a/6);
        if (F0s < -tol)
        {
            return 0;
        }
        if
        (
            F0s > tol
         && delta*a*(1 - a - 1.5*b) + D*(a + b - (4.0/3.0)*a*b - 1.5*b*b)
          > tol
        )
        {
            return
                damped
              ? dampedForce(fu, v, k, eta, m, dt, lag, own, D)
              : ordinaryForce(fu, v, k, eta, m, dt, lag);
        }
    }
    const scalar gamma = 0.5*eta/m, w0 = std::sqrt(k/m);
    scalar S, Su;
    onsetMotion(gamma, w0, -dt, S, Su);
    const scalar u0 = (last - delta*(Su + 2*gamma*S))/S;
    const scalar F0 = k*delta + eta*u0;
    if (F0 <= 0)
    {
        return 0;
    }
    // Its force vanishes after te (F obeys the same equation, with
    // dF/dt = k u0 - eta F0/m)
    const scalar te = forceZero(gamma, w0, F0, F0*gamma + k*u0 - eta*F0/m);
    if (te >= dt)
    {
        return
            damped
          ? dampedForce(fu, v, k, eta, m, dt, lag, own, D)
          : ordinaryForce(fu, v, k, eta, m, dt, lag);
    }
    onsetMotion(gamma, w0, te, S, Su);
    const scalar ue = u0*Su - delta*w0*w0*S;
    const scalar xNext = delta*(Su + 2*gamma*S) + u0*S + ue*(dt - te);
    const scalar vh = D/dt;
    if (xNext <= 0)
    {
        // Apart at the next step: the final speed now
        return m*(vh - ue)/dt;
    }
    const scalar vNext = (xNext - delta)/dt;
    h.state = contactHistory::lastStepDue;
    h.dv = max(vNext - ue, scalar(0));
    return m*(vh - vNext)/dt;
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
    scalar f = 0;
    if
    (
        etaN > 0
     && (startsInStep(g, h, dt) || h.state == contactHistory::firstStepDone)
    )
    {
        onsetSteps(g, h, etaN, c.kn, dt, f);
    }
    else if
    (
        etaN > 0
     && (
            h.state == contactHistory::inContact
         || h.state == contactHistory::dampedContact
        )
    )
    {
        const scalar fu = c.kn*g.delta + etaN*g.vn;
        if
        (
            h.state == contactHistory::dampedContact
         && ordinaryForceLevel(fu, etaN, c.kn, g.vn, dt)
        )
        {
            f = dampedForce
            (
                fu, g.vn, c.kn, etaN, g.mEff, dt, lag, own, g.delta - h.dv
            );
            h.dv = g.delta;
        }
        else
        {
            f = endStep(g, h, etaN, c.kn, dt);
        }
    }
    else
    {
        otherStep
        (
            g, h, c.kn*g.delta, c.kn, etaN, 0, lag, own,
            c.e < dampedRestitution, dt, c.kt, etaT, r
        );
        return;
    }
    f = max(f, scalar(0));
    r = {f, f, c.kt, etaT};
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
