/*---------------------------------------------------------------------------*\
Class
    Foam::dem::tangentialSpring

Description
    Incremental tangential spring with a Coulomb limit, shared by every
    contact law and by particle-particle and particle-wall contacts.

    The history xi [m] belongs to the contact. Each step it is first
    rotated into the current tangent plane (projected and rescaled to its
    old length), then incremented by vt dt:
    \f[
        \xi \leftarrow \frac{|\xi|}{|\xi_p|}\xi_p + v_t \Delta t, \quad
        \xi_p = \xi - (\xi\cdot n) n, \quad
        F_t = -k_t \xi - \eta_t v_t
    \f]
    The rescale \f$ |\xi|/|\xi_p| = (1 - q)^{-1/2} \f$,
    \f$ q = (\xi\cdot n)^2/|\xi|^2 \f$, is its series
    \f$ 1 + q/2 + 3q^2/8 \f$ where q < qSeries = 1e-6 (a turn of the normal
    below a milliradian in the step; the first term left out, 5q^3/16, is
    below the rounding): no division or root waits for n.
    F_n is the law's normal force of the step (fnLimit: never attractive,
    the force that gives the normal impulse; see contactLaw), so a sliding
    contact transmits exactly mu times its normal impulse.
    If \f$ |F_t| > \mu F_n \f$ the force is scaled to the limit and the
    spring set consistent with it, \f$ \xi = -(F_t + \eta_t v_t)/k_t \f$
    (sliding), or to zero when the damping alone exceeds the limit (a
    spring loaded against the friction force would make a sliding contact
    stick when the limit rises, as early in a contact).

SourceFiles
    tangentialSpring.H
\*---------------------------------------------------------------------------*/
#ifndef dem_tangentialSpring_H
#define dem_tangentialSpring_H

#include "contactGeometry.H"

namespace Foam
{
namespace dem
{

struct tangentialSpring
{
    //- Below this q the rotation's rescale is its series to q^2
    static constexpr scalar qSeries = 1e-6;

    //- Tangential force on i [N]; updates the history xi
    static inline vector force
    (
        vector& xi,
        const contactGeometry& g,
        const scalar fn,
        const scalar kt,
        const scalar etaT,
        const scalar mu,
        const scalar dt
    )
    {
        const scalar xiMag2 = magSqr(xi);
        if (xiMag2 > 0)
        {
            const scalar xn = xi & g.n;
            const scalar q = xn*xn*(1/xiMag2);
            const vector xp = xi - xn*g.n;
            if (q < qSeries)
            {
                xi = xp*(1 + q*(0.5 + 0.375*q));
            }
            else
            {
                const scalar xpMag2 = magSqr(xp);
                xi = (xpMag2 > VSMALL) ? xp*std::sqrt(xiMag2/xpMag2) : Zero;
            }
        }
        xi += g.vt*dt;
        vector ft = -kt*xi - etaT*g.vt;
        const scalar fMax = mu*fn;
        const scalar ftMag2 = magSqr(ft);
        if (ftMag2 > fMax*fMax)
        {
            ft *= (ftMag2 > 0 ? fMax/std::sqrt(ftMag2) : 0);
            xi = (kt > 0) ? -(ft + etaT*g.vt)/kt : vector::zero;
            // Damping alone above the limit: no spring load against ft
            if ((xi & ft) > 0) xi = Zero;
        }
        return ft;
    }
};

} // End namespace dem
} // End namespace Foam

#endif
