/*---------------------------------------------------------------------------*\
Class
    Foam::dem::linearSpringDashpot

Description
    Linear spring-dashpot normal law, never attractive, with MFIX-DEM's
    tangential defaults.

    \f[
        F_n = \max(0,\ k_n \delta + \eta_n \dot\delta), \quad
        \eta_n = 2 \zeta \sqrt{m^* k_n}
    \f]
    With \f$ \omega_0 = \sqrt{k_n/m^*} \f$ and \f$ \omega = \omega_0
    \sqrt{1 - \zeta^2} \f$ the force vanishes, and the contact ends, at
    \f$ \omega t_F = \mathrm{atan2}(2\zeta\sqrt{1 - \zeta^2},\ 2\zeta^2 - 1)
    \f$, with restitution
    \f$ e = -e^{-\zeta\omega_0 t_F}(\cos\omega t_F
        - \zeta/\sqrt{1 - \zeta^2}\,\sin\omega t_F) \f$
    (Schwager & Poeschel 2007); for zeta >= 1 the same solution in its
    hyperbolic and critical forms (e < exp(-2) needs zeta > 1). zeta is
    solved from the pair's e by bisection, so e is exact for every
    effective mass m* [kg], particle-particle and particle-wall. After the
    force has vanished the bodies separate at e times the impact speed; the
    overlap closes at \f$ t_F + \delta(t_F)/(e v_0) \f$. Tangential
    stiffness \f$ k_t \f$ (default 2/7 k_n) and damping
    \f$ \eta_t = \f$ tangentialDampingRatio \f$ \eta_n \f$ (default 1/2):
    the defaults of MFIX-DEM (KT_FAC = 2/7, DES_ETAT_FAC = 1/2).
    The time-step collision time is \f$ \pi\sqrt{m^{*}/k_n} \f$.
    The pair's damping coefficient (pairCoeffs::damping) is
    \f$ 2\zeta\sqrt{k_n} \f$, so that \f$ \eta_n \f$ is its product
    with \f$ \sqrt{m^*} \f$.

    The first three steps of a contact use the closed-form two-body
    solution from the onset,
    \f$ \delta = v_0 e^{-\gamma s} \sin(\omega s)/\omega \f$,
    \f$ \gamma = \eta_n/2m^* \f$, and the step in which the force
    vanishes the same solution through the last two overlaps (see
    contactLaw).

    Materials need kn [N/m] (and optionally kt or ktRatio).

Usage
    \table
        Property               | Description                | Required | Default
        tangentialDampingRatio | eta_t/eta_n, in [0, 1]      | no       | 0.5
    \endtable
    \verbatim
    contactModel linearSpringDashpot;
    linearSpringDashpotCoeffs { tangentialDampingRatio 0.5; }
    \endverbatim

SourceFiles
    linearSpringDashpot.C
\*---------------------------------------------------------------------------*/
#ifndef dem_linearSpringDashpot_H
#define dem_linearSpringDashpot_H

#include "contactLaw.H"

namespace Foam
{
namespace dem
{

class linearSpringDashpot
:
    public contactLaw
{
    scalar etaTRatio_;

    //- Lag coefficient of the ordinary steps' dashpot and weight of its
    //- own lag in a strongly damped pair (see contactLaw)
    static constexpr scalar lag = 5.0/12.0;
    static constexpr scalar own = 5.0/6.0;

    //- A step that is not ordinary (see contactLaw)
    void otherLinearStep
    (
        const contactGeometry& g,
        const pairCoeffs& c,
        contactHistory& h,
        const scalar dt,
        normalResult& r
    ) const;

    //- Time after which F0 C(s) + q S(s) vanishes, C and S the free
    //- motions from (1, 0) and (0, 1) divided by exp(-gamma s) (GREAT:
    //- never), F0 > 0
    static scalar forceZero
    (
        const scalar gamma,
        const scalar w0,
        const scalar F0,
        const scalar q
    );

    //- Force f [N] of the first or second step of a contact (the second
    //- sets the third's) from the two-body solution, eta [kg/s], k [N/m]
    static void onsetSteps
    (
        const contactGeometry& g,
        contactHistory& h,
        const scalar eta,
        const scalar k,
        const scalar dt,
        scalar& f
    );

    //- Force [N] of a damped step in contact that is not ordinary, from
    //- the two-body solution through this overlap and the last (see
    //- contactLaw); keeps this overlap in a dampedContact
    static scalar endStep
    (
        const contactGeometry& g,
        contactHistory& h,
        const scalar eta,
        const scalar k,
        const scalar dt
    );

public:

    TypeName("linearSpringDashpot");

    explicit linearSpringDashpot(const dictionary& coeffs);

    //- Restitution of damping ratio zeta (the clipped force); optionally
    //- the dimensionless durations omega0 t of the force and the overlap
    static scalar restitution
    (
        const scalar zeta,
        scalar* forceTime = nullptr,
        scalar* overlapTime = nullptr
    );

    //- Damping ratio zeta giving restitution e
    static scalar dampingRatio(const scalar e);

    //- Free motion from the onset of a contact (overlap 0, speed 1) after
    //- time s [s], gamma = eta/2m* [1/s], w0 = sqrt(kn/m*) [1/s]: overlap
    //- per unit speed [s] and speed [-]
    static void onsetMotion
    (
        const scalar gamma,
        const scalar w0,
        const scalar s,
        scalar& delta,
        scalar& u
    );

    void prepare
    (
        pairCoeffs& c,
        const dictionary& matA,
        const dictionary& matB
    ) const override;

    void evaluate
    (
        const contactGeometry& g,
        const pairCoeffs& c,
        contactHistory& h,
        const scalar dt,
        normalResult& r
    ) const override
    {
        const scalar etaN = c.damping*std::sqrt(g.mEff);
        const scalar fe = c.kn*g.delta;
        const scalar fu = fe + etaN*g.vn;
        if (ordinaryStep(h, fu, etaN, c.kn, g.vn, dt))
        {
            const scalar f =
                ordinaryForce(fu, g.vn, c.kn, etaN, g.mEff, dt, lag);
            r = {f, f, c.kt, c.etaTRatio*etaN};
            return;
        }
        if
        (
            h.state == contactHistory::dampedContact
         && ordinaryForceLevel(fu, etaN, c.kn, g.vn, dt)
        )
        {
            const scalar f = max
            (
                dampedForce
                (
                    fu, g.vn, c.kn, etaN, g.mEff, dt, lag, own, g.delta - h.dv
                ),
                scalar(0)
            );
            h.dv = g.delta;
            r = {f, f, c.kt, c.etaTRatio*etaN};
            return;
        }
        otherLinearStep(g, c, h, dt, r);
    }

    scalar collisionTime
    (
        const scalar mEff,
        const scalar rEff,
        const pairCoeffs& c
    ) const override;

    scalar elasticEnergy
    (
        const scalar delta,
        const scalar rEff,
        const pairCoeffs& c
    ) const override
    {
        return 0.5*c.kn*delta*delta;
    }
};

} // End namespace dem
} // End namespace Foam

#endif
