/*---------------------------------------------------------------------------*\
Class
    Foam::dem::constantTorque

Description
    Constant directional rolling-resistance torque (model A of Ai, Chen,
    Rotter & Ooi 2011):
    \f[
        \tau_r = -\mu_r R^* F_n \frac{\omega_{r}}{|\omega_{r}|}, \quad
        \omega_r = \omega_{rel} - (\omega_{rel}\cdot n) n
    \f]
    with \f$ \mu_r \f$ the pair's rollingFriction [-], R* [m] the effective
    radius and F_n [N] the normal force. Below the angular-velocity
    threshold omegaMin [rad/s] the torque is scaled linearly to zero, which
    removes the chatter of the sign function at rest.

Usage
    \table
        Property | Description                     | Required | Default
        omegaMin | regularisation threshold [rad/s] | no       | 1e-6
    \endtable
    \verbatim
    rollingModel constantTorque;
    constantTorqueCoeffs { omegaMin 1e-6; }
    \endverbatim

SourceFiles
    constantTorque.C
\*---------------------------------------------------------------------------*/
#ifndef dem_constantTorque_H
#define dem_constantTorque_H

#include "rollingModel.H"

namespace Foam
{
namespace dem
{

class constantTorque
:
    public rollingModel
{
    scalar omegaMin_;

public:

    TypeName("constantTorque");

    explicit constantTorque(const dictionary& dict);

    vector torque
    (
        const contactGeometry& g,
        const scalar fn,
        const pairCoeffs& c
    ) const override
    {
        const vector wr = g.omegaRel - (g.omegaRel & g.n)*g.n;
        const scalar w = mag(wr);
        if (w <= 0 || c.muR <= 0 || fn <= 0)
        {
            return Zero;
        }
        return -c.muR*g.rEff*fn*wr/std::max(w, omegaMin_);
    }
};

} // End namespace dem
} // End namespace Foam

#endif
