/*---------------------------------------------------------------------------*\
Class
    Foam::dem::hertzMindlin

Description
    Hertz normal law with Mindlin's tangential stiffness and Tsuji-type
    damping (Tsuji, Tanaka & Ishida 1992), never attractive.

    \f[
        F_n = \max(0,\ K \delta^{3/2}
            + \eta \sqrt{m^* K}\, \delta^{1/4} \dot\delta),
        \quad K = \frac{4}{3} E^* \sqrt{R^*}, \quad
        k_t = 8 G^* \sqrt{R^* \delta}
    \f]
    E*, G* [Pa] from the materials' youngsModulus and poissonsRatio (see
    materialTable). With this damping the restitution depends on the
    dimensionless eta only, whatever the impact velocity and mass; eta is
    found for each pair's e by integrating
    \f$ u'' = -\max(0, u^{3/2} + \eta u^{1/4} u') \f$, u(0) = 0,
    u'(0) = 1, until the force vanishes while separating, and solving
    \f$ -u'(t_{end}) = e \f$ by bisection, so that e is exact
    (the closed forms in the literature are approximations within a few %).
    Tangential damping \f$ \eta_t = \f$ tangentialDampingRatio times the
    normal damping coefficient.

    The first step of a contact (see contactLaw) follows the two-body
    motion from the onset at speed v: the speed as a function of the
    overlap, \f$ u = v - \frac{4}{5}\frac{\eta\sqrt{m^* K}}{m^*}
    x^{5/4} - \frac{2}{5}\frac{K}{m^* v} x^{5/2} \f$ (exact for the
    dashpot, first order for the spring), and the time
    \f$ t(x) = \int_0^x dx'/u \f$ (two-point Gauss) inverted by one
    Newton step. The second step's force (set in the first) takes the
    two-body motion over its interval from the first step's end by four
    RK4 steps.

    The time-step collision time is the undamped Hertz contact time at the
    impact velocity v [m/s]:
    \f$ t_c = 2.9432\, \delta_{max}/v \f$,
    \f$ \delta_{max} = (5 m^* v^2/(4K))^{2/5} \f$.

Usage
    \table
        Property               | Description                | Required | Default
        tangentialDampingRatio | eta_t/eta_n, in [0, 1]      | no       | 0.5
        impactVelocity         | v for the collision time [m/s] | no    | 1
    \endtable
    \verbatim
    contactModel hertzMindlin;
    hertzMindlinCoeffs { impactVelocity 2; }
    \endverbatim

SourceFiles
    hertzMindlin.C
\*---------------------------------------------------------------------------*/
#ifndef dem_hertzMindlin_H
#define dem_hertzMindlin_H

#include "contactLaw.H"

namespace Foam
{
namespace dem
{

class hertzMindlin
:
    public contactLaw
{
    scalar etaTRatio_;
    scalar impactVelocity_;

    //- Lag coefficient of the ordinary steps' dashpot and weight of its
    //- own lag in a strongly damped pair (see contactLaw)
    static constexpr scalar lag = 13.0/24.0;
    static constexpr scalar own = 5.0/12.0;

public:

    TypeName("hertzMindlin");

    explicit hertzMindlin(const dictionary& coeffs);

    //- Restitution of the dimensionless Tsuji damping eta
    static scalar restitution(const scalar eta);

    //- Dimensionless damping giving restitution e
    static scalar dampingForRestitution(const scalar e);

    //- A step that is not ordinary (see contactLaw; K and
    //- C = eta sqrt(m* K) of the pair)
    void otherHertzStep
    (
        const contactGeometry& g,
        const pairCoeffs& c,
        const scalar K,
        const scalar C,
        contactHistory& h,
        const scalar dt,
        normalResult& r
    ) const;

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
        const scalar K = (4.0/3.0)*c.Estar*std::sqrt(g.rEff);
        const scalar C = c.damping*std::sqrt(g.mEff*K);
        const scalar sd = std::sqrt(g.delta);
        const scalar cn = C*std::sqrt(sd);
        const scalar fe = K*g.delta*sd;
        const scalar fu = fe + cn*g.vn;
        const scalar ke = 1.5*K*sd;
        if (h.state == contactHistory::inContact && fu + fu > fe)
        {
            const scalar f = ordinaryForce(fu, g.vn, ke, cn, g.mEff, dt, lag);
            r = {f, f, 8*c.Gstar*std::sqrt(g.rEff*g.delta), c.etaTRatio*cn};
            return;
        }
        otherHertzStep(g, c, K, C, h, dt, r);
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
        return 0.4*(4.0/3.0)*c.Estar*std::sqrt(rEff)*std::pow(delta, 2.5);
    }
};

} // End namespace dem
} // End namespace Foam

#endif
