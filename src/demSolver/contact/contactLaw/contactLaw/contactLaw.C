#include "contactLaw.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(contactLaw, 0);
    defineRunTimeSelectionTable(contactLaw, dictionary);
}
}

Foam::dem::contactLaw::contactLaw(const dictionary& coeffs)
:
    coeffs_(coeffs)
{}


Foam::scalar Foam::dem::contactLaw::clippedLinearImpulse
(
    const scalar f0,
    const scalar f1,
    scalar lo,
    scalar hi,
    const scalar dt
)
{
    if (f1 > 0) lo = max(lo, -f0/f1);
    else if (f1 < 0) hi = min(hi, -f0/f1);
    else if (f0 <= 0) return 0;
    return (hi > lo) ? (hi - lo)*(f0 + 0.5*f1*(lo + hi))/dt : 0;
}


void Foam::dem::contactLaw::firstStep
(
    const contactGeometry& g,
    contactHistory& h,
    const scalar J,
    const scalar J2,
    const scalar eps,
    const scalar eta,
    const scalar dt,
    const scalar kt,
    const scalar etaT,
    normalResult& r
)
{
    // The position correction m eps/dt is returned by the second step,
    // which also takes off the dashpot's response to the half of it that
    // the third step's predicted velocity carries
    const scalar m = g.mEff, dv = eps/dt;
    const scalar f = max((J + m*dv)/dt, scalar(0));
    const scalar f2 = J2/dt - (m/dt + 0.5*eta)*dv;
    h.state = contactHistory::firstStepDone;
    h.dv = max(f2, scalar(0))*dt/m;
    r = {f, f, kt, etaT};
}


void Foam::dem::contactLaw::otherStep
(
    const contactGeometry& g,
    contactHistory& h,
    const scalar fe,
    const scalar ke,
    const scalar eta,
    const scalar etaD,
    const scalar lag,
    const scalar own,
    const bool damped,
    const scalar dt,
    const scalar kt,
    const scalar etaT,
    normalResult& r
)
{
    const scalar m = g.mEff, hs = 0.5*dt, v = g.vn;
    const label in =
        damped ? contactHistory::dampedContact : contactHistory::inContact;
    if (h.state > contactHistory::inContact)
    {
        // The force the last step set (firstStepDone of the Hertz law,
        // secondStepDone and lastStepDue of the linear law)
        const scalar f = m*h.dv/dt;
        h.state = in;
        h.dv = damped ? g.delta : 0;
        r = {f, f, kt, etaT};
        return;
    }
    // The last overlap, where kept (dampedContact)
    const scalar last = h.state == contactHistory::dampedContact ? h.dv : 0;
    h.state = in;
    h.dv = damped ? g.delta : 0;
    const scalar fu = fe + eta*v;
    const scalar rate = (ke + etaD*v)*v - eta*max(fu, scalar(0))/m;
    const bool end = g.delta + v*dt <= 0;
    scalar f = fu;
    if (eta <= 0)
    {
        // Undamped: velocity Verlet's symplectic sampling (energy)
        f = max(fu, scalar(0));
    }
    else if (end || fu <= mag(rate)*hs)
    {
        // The force vanishes where q = fe/eta + v does: q is monotone near
        // the end (the Hertz dashpot force is not; it returns to zero from
        // below as the overlap closes)
        scalar lo = -hs, hi = end ? 3*hs : hs;
        const scalar q = fu/eta;
        const scalar qRate = (ke - fe*etaD/eta)*v/eta - max(fu, scalar(0))/m;
        if (qRate < 0) hi = min(hi, -q/qRate);
        else if (qRate > 0) lo = max(lo, -q/qRate);
        else if (q <= 0) hi = lo;
        f = clippedLinearImpulse(fu, rate, lo, hi, dt);
    }
    else if (last > 0)
    {
        f = dampedForce(fu, v, ke, eta, m, dt, lag, own, g.delta - last);
    }
    else
    {
        f = ordinaryForce(fu, v, ke, eta, m, dt, lag);
    }
    f = max(f, scalar(0));
    r = {f, f, kt, etaT};
}
