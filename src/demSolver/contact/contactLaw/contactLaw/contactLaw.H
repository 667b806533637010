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
    contact at the last step, the force above half its elastic part and,
    linear law, not vanishing within 3/2 steps at the spring's rate)
    takes the law's force fu = f_e + eta v at the current overlap and
    predicted velocity v, as velocity Verlet does, with the dashpot
    corrected for the lag of the prediction behind the step (ordinaryForce):
    f_e + eta v (1 - lag k_e dt^2/m*), k_e the elastic stiffness. Hertz:
    lag = 13/24 (the prediction lags the velocity at the step's centre by
    dt^2 j/2, and the force's mean over the interval exceeds its centre
    value by dt^2 eta j/24, with the spring's jerk j = -k_e v/m*). Linear
    law: lag = 5/12, the term in a = k_e dt^2/m* of the weights that make
    the map of an isolated contact's ordinary steps, (delta_n, v_h,
    f_{n-1}), v_h the last step's mean speed, have the exact flow's
    eigenvalues exp((-gamma +- i omega_d) dt) (less velocity Verlet's own
    frequency error, so that e = 1 keeps velocity Verlet's force). Its
    term in b = eta dt/m*, own b (v_h - v) (the dashpot's own lag; own =
    5/6, Hertz at half that weight, 5/12), needs v_h, the last overlap
    kept in the history, in every step: only strongly damped pairs, e
    below dampedRestitution = 0.3, take it (dampedForce); their contacts
    go on after the onset steps in the state dampedContact (the test of
    the state that selects an ordinary step fails for them, and a second
    test takes their ordinary step), so the other pairs' ordinary steps do
    not change. The term is O(b^2) in
    e: for e >= 0.3 (b <= 2 pi zeta/20 = 0.16 at collisionTimeRatio 20)
    it changes the linear law's phase-swept e by less than 0.05 %, for
    e = 0.1 it brings the worst error at ratio 20 from 0.53 % to 0.12 %,
    at ratio 50 from 0.41 % to 0.04 % (at ratio 30, in a two-body model of
    the law, from 0.66 % to 0.08 %). The jerk of
    the contact's own dashpot taken through its force would stiffen a
    contact that carries a steady load (a resting bed) by 13/24 (eta
    dt/m*)^2, 8 % for e = 0.1 at collisionTimeRatio 20; the speeds above
    vanish at rest, so that a resting contact is exactly as stiff as
    requested. The others, a few per contact:
    - The first steps of a contact (new, approaching, overlap delta
      < 1.5 v dt: it began at sigma = delta/v before the step's centre).
      Linear law: the first three steps take the forces that put the
      overlaps of the next three steps on the two-body solution from the
      onset (the third step's force is the solution's own second
      difference, the state the ordinary steps' map continues); when the
      second step's force would pull (a strongly damped contact that
      began about a step before the first), the first step takes the
      force that puts the overlap after next on the solution and the
      second none. Hertz:
      the first step gives the impulse of the two-body solution from the
      onset to t_n + h, plus m* eps/dt, eps the overlap the bodies gained
      in [t_n - sigma, t_n] without force (the excess of v sigma over the
      two-body overlap), and sets the second step's force: the two-body
      impulse over [t_n + h, t_n + 3h], less m* eps/dt, and less
      eta eps/(2 dt), the dashpot's response to the half of eps/dt that
      the third step's predicted velocity carries.
    - The end of a contact. Linear law: the two-body solution through the
      current overlap and the last one (kept in a dampedContact, else from
      the predicted speed less the half step of the contact's own force at
      the last step, that force estimated from the current one and its
      rate) gives the time at which the force vanishes; when
      that is within the step, the step's force puts the next overlap on
      that solution and the next step's force gives its final speed (one
      step when the bodies will be apart at the next step). Before its
      closed forms (exp, sincos, atan2) a series of the solution's force
      now and at the next step, to second order in a and b with a bound
      on the remainder, shows most lightly loaded contacts of a resting
      bed positive over the step: they take the ordinary force, as the
      closed forms would give them. Hertz: the
      mean over the step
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

    //- Whether the force fu [N] of a step of the linear law in contact is
    //- that of an ordinary step: above half its elastic part fe = fu - eta
    //- v (far from its end, where the dashpot's pull cancels the spring)
    //- and not vanishing within 3/2 steps at the spring's rate ke v
    static inline bool ordinaryForceLevel
    (
        const scalar fu,
        const scalar eta,
        const scalar ke,
        const scalar v,
        const scalar dt
    )
    {
        return fu + std::min(eta*v, 1.5*dt*ke*v) > 0;
    }

    //- Whether a step of the linear law is an ordinary one: in contact at
    //- the last step and an ordinary force level
    static inline bool ordinaryStep
    (
        const contactHistory& h,
        const scalar fu,
        const scalar eta,
        const scalar ke,
        const scalar v,
        const scalar dt
    )
    {
        return
            h.state == contactHistory::inContact
         && ordinaryForceLevel(fu, eta, ke, v, dt);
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

    //- Force of an ordinary step from the force fu [N] at the current
    //- overlap and predicted speed v [m/s], the elastic stiffness ke
    //- [N/m], the damping eta [kg/s] and the lag coefficient of the
    //- predicted speed: fu - lag eta v ke dt^2/m* (fu when undamped; see
    //- the class description), the division apart from v's chain
    static inline scalar ordinaryForce
    (
        const scalar fu,
        const scalar v,
        const scalar ke,
        const scalar eta,
        const scalar m,
        const scalar dt,
        const scalar lag
    )
    {
        return fu - (lag*dt*dt*ke*eta/m)*v;
    }

    //- Force of an ordinary step of a strongly damped pair
    //- (dampedContact): ordinaryForce and the dashpot's own lag,
    //- fu + eta (own b (v_h - v) - lag a v), a = ke dt^2/m*, b = eta dt/m*,
    //- from the last step's mean speed v_h = D/dt, D the overlap's change
    //- over the last step [m] (own: the law's weight)
    static inline scalar dampedForce
    (
        const scalar fu,
        const scalar v,
        const scalar ke,
        const scalar eta,
        const scalar m,
        const scalar dt,
        const scalar lag,
        const scalar own,
        const scalar D
    )
    {
        const scalar vdt = v*dt;
        return fu + eta*(own*eta*(D - vdt) - lag*ke*dt*vdt)/m;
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
    //- derivative etaD [kg/s/m] at the current overlap, the law's lag and
    //- own-lag weights (ordinaryForce, dampedForce), whether the pair is
    //- strongly damped (the contact then goes on as dampedContact)
    static void otherStep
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
    );

public:

    TypeName("contactLaw");

    //- Pairs whose restitution is below this keep the dashpot's own lag
    //- in their ordinary steps (dampedContact; see the class description)
    static constexpr scalar dampedRestitution = 0.3;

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
