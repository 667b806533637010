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
    opposite impulses, cancels in that sum). The normal damping is derived
    from the pair's restitution in prepare() for this clipped force, so
    that every contact rebounds with the requested e whatever the
    effective mass.

    Integration over a step (h = dt/2; the force of step n acts on
    velocity Verlet's interval [t_n - h, t_n + h]). An ordinary step (in
    contact at the last step, the force above half its elastic part and
    not vanishing within 3/2 steps at the spring's rate) takes the law's
    elastic force f_e at the current overlap plus the dashpot eta applied
    to a weighted mean of two normal speeds (ordinaryForce): the predicted
    one v, as velocity Verlet takes it, and the mean speed of the last
    step v_h = (delta_n - delta_{n-1})/dt from the overlap the history
    keeps. For an isolated linear contact the steps are then a linear map
    of (delta_n, v_h, f_{n-1}); the weights, a series in a = k_e dt^2/m*
    and b = eta dt/m* (k_e the elastic stiffness), make its two principal
    eigenvalues those of the exact flow, exp((-gamma +- i omega_d) dt),
    less velocity Verlet's own frequency error (the part of the weights
    that remains at b = 0), so that e = 1 keeps velocity Verlet's force;
    the series to second order in b and first in a (the terms of the
    third order change e by less than 0.1 % at collisionTimeRatio 20).
    Both speeds vanish at rest: a contact that carries a steady load is
    exactly as stiff as requested. The others, a few per contact:
    - The first steps of a contact (new, approaching, overlap delta
      < 1.5 v dt: it began at sigma = delta/v before the step's centre).
      Linear law: the first three steps take the forces that put the
      overlaps of the next three steps on the two-body solution from the
      onset; the map then continues it (the third step's force is the
      two-body solution's, which makes the map's state its own). Hertz:
      the first step gives the impulse of the two-body solution from the
      onset to t_n + h, plus m* eps/dt, eps the overlap the bodies gained
      in [t_n - sigma, t_n] without force (the excess of v sigma over the
      two-body overlap), and sets the second step's force: the two-body
      impulse over [t_n + h, t_n + 3h], less m* eps/dt, and less
      eta eps/(2 dt), the dashpot's response to the half of eps/dt that
      the third step's predicted velocity carries.
    - The end of a contact. Linear law: the two-body solution through the
      last two overlaps gives the time at which the force vanishes; when
      that is within the step, the step's force puts the next overlap on
      that solution and the next step's force gives its final speed (one
      step when the bodies will be apart at the next step). Hertz, and
      a linear contact without a previous overlap: the mean over the step
      of the force linearised in time, cut at zero and where q = f_e/eta
      + v (linearised) vanishes; when the bodies will be apart at the
      next step, the mean extends to t_n + 3h.
    Undamped contacts (e = 1) keep velocity Verlet's sampling throughout:
    it is symplectic, conserves energy over many contacts, and its
    restitution is 1 within 0.05 % at 20 steps per collision time.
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
    //- Force of the Coulomb limit and of the rolling torque [N]: both
    //- laws set fn (see the Coulomb convention above)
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
    static scalar clippedLinearImpulse
    (
        const scalar f0,
        const scalar f1,
        scalar lo,
        scalar hi,
        const scalar dt
    );

    //- Whether a step is an ordinary one: in contact at the last step,
    //- the force fu above half its elastic part fe (far from its end,
    //- where the dashpot's pull cancels the spring) and not vanishing
    //- within 3/2 steps at the spring's rate ke v
    static inline bool ordinaryStep
    (
        const contactHistory& h,
        const scalar fu,
        const scalar fe,
        const scalar ke,
        const scalar v,
        const scalar dt
    )
    {
        return
            h.state == contactHistory::inContact && fu + fu > fe
         && fu + 1.5*dt*ke*v > 0;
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
        return
            h.state == contactHistory::newContact
         && g.vn > 0 && g.delta < 1.5*g.vn*dt;
    }

    //- Force of an ordinary step from the elastic force fe [N] and
    //- stiffness ke [N/m] at the overlap delta [m], the predicted speed
    //- v [m/s] and the damping eta [kg/s] (fe when undamped): with
    //- a = ke dt^2/m*, b = eta dt/m* and the last step's mean speed v_h
    //- from the overlap the history keeps (v when it has none), the
    //- dashpot eta (v (1 - 5a/12) + 5b/6 (v_h - v)), the matched weights
    //- of the class description to second order in b and first in a.
    //- Keeps delta for the next step
    static inline scalar ordinaryForce
    (
        const scalar fe,
        const scalar v,
        const scalar ke,
        const scalar eta,
        const scalar m,
        const scalar dt,
        const scalar delta,
        contactHistory& h
    )
    {
        // In units of a step: v dt and (v_h - v) dt
        const scalar vdt = v*dt;
        const scalar dd = (h.dv > 0 ? delta - h.dv : vdt) - vdt;
        h.dv = delta;
        return max
        (
            fe + eta*(v + ((5.0/6.0)*eta*dd - (5.0/12.0)*ke*dt*vdt)/m),
            scalar(0)
        );
    }

    //- The first step's force from the two-body impulses J from the
    //- onset to the step's end and J2 over the second step's interval
    //- [N s], the overlap excess eps [m] and the damping eta [kg/s];
    //- sets the second step's force
    static void firstStep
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
    );

    //- Any other step that is not ordinary (the force a previous step set,
    //- the linearised end, or an ordinary force): elastic force fe [N]
    //- and its derivative ke [N/m], damping coefficient eta [kg/s] and its
    //- derivative etaD [kg/s/m] at the current overlap
    static void otherStep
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
    );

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
    //- its tangential coefficients into r; updates the history's normal
    //- state
    virtual void evaluate
    (
        const contactGeometry& g,
        const pairCoeffs& c,
        contactHistory& h,
        const scalar dt,
        normalResult& r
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
