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
    const scalar eps,
    const scalar dt,
    const scalar kt,
    const scalar etaT,
    normalResult& r
)
{
    h.state = contactHistory::firstStepDone;
    h.dv = eps/dt;
    r = {max((J + g.mEff*h.dv)/dt, scalar(0)), max(J/dt, scalar(0)), kt, etaT};
}


void Foam::dem::contactLaw::otherStep
(
    const contactGeometry& g,
    contactHistory& h,
    const scalar fe,
    const scalar ke,
    const scalar eta,
    const scalar etaD,
    const scalar dt,
    const scalar kt,
    const scalar etaT,
    normalResult& r
)
{
    const scalar m = g.mEff, hs = 0.5*dt;
    scalar v = g.vn, fc = 0;
    if (h.state == contactHistory::firstStepDone)
    {
        v += 1.5*h.dv;
        fc = -m*h.dv/dt;
        h.dv = 0;
    }
    h.state = contactHistory::inContact;
    const scalar fu = fe + eta*v;
    const scalar rate = (ke + etaD*v)*v - eta*max(fu, scalar(0))/m;
    const bool last = g.delta + v*dt <= 0;
    scalar f = fu;
    if (eta <= 0)
    {
        // Undamped: velocity Verlet's symplectic sampling (energy)
        f = max(fu, scalar(0));
    }
    else if (last || fu <= mag(rate)*hs)
    {
        // The force vanishes where q = fe/eta + v does: q is monotone near
        // the end (the Hertz dashpot force is not; it returns to zero from
        // below as the overlap closes)
        scalar lo = -hs, hi = last ? 3*hs : hs;
        if (eta > 0)
        {
            const scalar q = fu/eta;
            const scalar qRate =
                (ke - fe*etaD/eta)*v/eta - max(fu, scalar(0))/m;
            if (qRate < 0) hi = min(hi, -q/qRate);
            else if (qRate > 0) lo = max(lo, -q/qRate);
            else if (q <= 0) hi = lo;
        }
        f = clippedLinearImpulse(fu, rate, lo, hi, dt);
    }
    r = {max(f + fc, scalar(0)), max(f, scalar(0)), kt, etaT};
}
