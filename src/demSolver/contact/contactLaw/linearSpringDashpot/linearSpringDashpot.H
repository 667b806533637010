/*---------------------------------------------------------------------------*\
Class
    Foam::dem::linearSpringDashpot

Description
    Linear spring-dashpot normal law with MFIX-DEM's defaults.

    \f[
        F_n = k_n \delta + \eta_n \dot\delta, \quad
        \eta_n = 2 \zeta \sqrt{m^* k_n}, \quad
        \zeta = \frac{-\ln e}{\sqrt{\pi^2 + \ln^2 e}}
    \f]
    which gives exactly the restitution e for every effective mass m* [kg]
    (particle-particle and particle-wall). Contact duration
    \f$ t_c = \pi/\sqrt{k_n/m^* - (\eta_n/2m^*)^2} \f$ [s]. Tangential
    stiffness \f$ k_t \f$ (default 2/7 k_n) and damping
    \f$ \eta_t = \f$ tangentialDampingRatio \f$ \eta_n \f$ (default 1/2):
    the defaults of MFIX-DEM (KT_FAC = 2/7, DES_ETAT_FAC = 1/2).
    The time-step collision time is \f$ \pi\sqrt{m^{*}/k_n} \f$.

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

public:

    TypeName("linearSpringDashpot");

    explicit linearSpringDashpot(const dictionary& coeffs);

    //- Damping ratio zeta giving restitution e
    static scalar dampingRatio(const scalar e);

    void prepare
    (
        pairCoeffs& c,
        const dictionary& matA,
        const dictionary& matB
    ) const override;

    normalResult evaluate
    (
        const contactGeometry& g,
        const pairCoeffs& c
    ) const override
    {
        const scalar etaN = 2*c.damping*std::sqrt(g.mEff*c.kn);
        const scalar fe = c.kn*g.delta;
        return {fe + etaN*g.vn, fe, c.kt, c.etaTRatio*etaN};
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
