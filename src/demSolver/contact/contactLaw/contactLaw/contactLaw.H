/*---------------------------------------------------------------------------*\
Class
    Foam::dem::contactLaw

Description
    Base class of the normal contact laws (run-time selectable by the
    keyword contactModel of demProperties). A law gives the normal force
    of a contact over one DEM step, including damping, and the stiffness
    and damping that the shared tangential spring (tangentialSpring) uses.
    The same law serves particle-particle and particle-wall contacts.

    Coulomb convention: the normal force is never attractive. A law's force
    is its spring plus dashpot force clipped at zero, so a damped contact
    ends when that force vanishes, before the overlap closes. This one
    force fn gives the normal impulse, the Coulomb limit mu fn of the
    tangential spring and the rolling torque: a sliding contact transmits
    exactly mu times its normal impulse (Walton's sliding relations; the
    position correction of a contact's first two steps below, a pair of
    opposite impulses, is left out of the limit). The
    normal damping is derived from the pair's restitution in prepare() for
    this clipped force, so that every contact rebounds with the requested
    e whatever the effective mass.

    Integration over a step (h = dt/2; the force of step n acts on
    velocity Verlet's interval [t_n - h, t_n + h]):
    - The dashpot uses the relative normal velocity that the second half
      kick will give, v* = v + h (fn_old - fn_new)/m*, from the predicted
      velocity v and the force of the last step fn_old kept in the
      contact's history (contactHistory): with fn_new = f_e + eta v* this
      is solved for v*, the dashpot is implicit in its own force.
    - The first step of a contact (no history, approaching, overlap delta
      < 1.5 v dt: it began at sigma = delta/v before the step's centre) gives
      the impulse of the two-body solution from the onset to t_n + h, plus
      m* eps/dt, eps the overlap the bodies gained in [t_n - sigma, t_n]
      without force (the excess of v sigma over the two-body overlap); the
      next step returns m* eps/dt and adds eps/dt to v*. Onset and
      position are then those of the two-body solution, whatever the
      phase of the onset within the step.
    - A step in which the force reaches zero (the end of a contact) takes
      the mean over the step of the force linearised in time, cut at zero
      and where q = f_e/eta + v (linearised) vanishes; when the bodies will
      be apart at the next step, the mean extends to t_n + 3h.
    Particles that touch only within a step and are apart at the steps'
    centres are never evaluated.

SourceFiles
    contactLaw.C
    contactLawNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_contactLaw_H
#define dem_contactLaw_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "pairCoeffs.H"

namespace Foam
{
namespace dem
{

//- What a law returns for one contact
struct normalResult
{
    //- Normal force of the step [N], >= 0 (repulsive)
    scalar fn;
    //- fn less the first step's position correction (a pair of opposite
    //- impulses in a contact's first two steps): the force of the Coulomb
    //- limit and of the rolling torque [N]
    scalar fnLimit;
    //- Tangential stiffness [N/m]
    scalar kt;
    //- Tangential damping coefficient [kg/s]
    scalar etaT;
};


class contactLaw
{
protected:

    const dictionary coeffs_;

    //- Integral over [lo, hi] of max(0, f0 + f1 s), divided by dt
    static inline scalar clippedLinearImpulse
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

    //- Whether the contact began within the last step: new, approaching,
    //- overlap below 3/2 v dt (v dt from a step apart, and the difference
    //- of the predicted approach speed and the drift's)
    static inline bool startsInStep
    (
        const contactGeometry& g,
        const contactHistory& h,
        const scalar dt
    )
    {
        return h.fn < 0 && g.vn > 0 && g.delta < 1.5*g.vn*dt;
    }

    //- Force of the first step from the two-body impulse J [N s] from the
    //- onset to the step's end and the overlap excess eps [m]
    static inline scalar startForce
    (
        const contactGeometry& g,
        contactHistory& h,
        const scalar J,
        const scalar eps,
        const scalar dt,
        scalar& fLimit
    )
    {
        h.dv = eps/dt;
        fLimit = max(J/dt, scalar(0));
        h.fn = max((J + g.mEff*h.dv)/dt, scalar(0));
        return h.fn;
    }

    //- Force of any other step: elastic force fe [N] and its derivative ke
    //- [N/m], damping coefficient eta [kg/s] and its derivative etaD
    //- [kg/s/m] at the current overlap
    static inline scalar stepForce
    (
        const contactGeometry& g,
        contactHistory& h,
        const scalar fe,
        const scalar ke,
        const scalar eta,
        const scalar etaD,
        const scalar dt,
        scalar& fLimit
    )
    {
        const scalar m = g.mEff, hs = 0.5*dt;
        scalar v = g.vn, fc = 0;
        if (h.fn >= 0)
        {
            v = (m*(v + h.dv) + hs*(h.fn - fe))/(m + hs*eta);
            fc = -m*h.dv/dt;
            h.dv = 0;
        }
        const scalar fu = fe + eta*v;
        const scalar rate = (ke + etaD*v)*v - eta*max(fu, scalar(0))/m;
        const bool last = g.delta + v*dt <= 0;
        scalar f = fu;
        if (last || fu <= mag(rate)*hs)
        {
            // The force vanishes where q = fe/eta + v does: q is monotone
            // near the end (the Hertz dashpot force is not; it returns to
            // zero from below as the overlap closes)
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
        fLimit = max(f, scalar(0));
        h.fn = max(f + fc, scalar(0));
        return h.fn;
    }

public:

    TypeName("contactLaw");

    declareRunTimeSelectionTable
    (
        autoPtr,
        contactLaw,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    //- Construct from the law's coefficient dictionary
    explicit contactLaw(const dictionary& coeffs);

    //- Select by demProperties' contactModel; coefficients in
    //- <contactModel>Coeffs (optional)
    static autoPtr<contactLaw> New(const dictionary& demDict);

    virtual ~contactLaw() = default;

    //- Check the materials' entries and derive the pair's damping
    virtual void prepare
    (
        pairCoeffs& c,
        const dictionary& matA,
        const dictionary& matB
    ) const = 0;

    //- Normal force over a step of dt [s] of a contact (delta > 0) and
    //- its tangential coefficients; updates the history's fn and dv
    virtual normalResult evaluate
    (
        const contactGeometry& g,
        const pairCoeffs& c,
        contactHistory& h,
        const scalar dt
    ) const = 0;

    //- Duration of a collision used to choose the DEM time step [s]
    virtual scalar collisionTime
    (
        const scalar mEff,
        const scalar rEff,
        const pairCoeffs& c
    ) const = 0;

    //- Elastic energy stored in the normal spring at overlap delta [J]
    virtual scalar elasticEnergy
    (
        const scalar delta,
        const scalar rEff,
        const pairCoeffs& c
    ) const = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
