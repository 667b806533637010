/*---------------------------------------------------------------------------*\
Struct
    Foam::dem::contactHistory

Description
    What a contact carries from one DEM step to the next, particle-particle
    and particle-wall alike: the tangential spring xi [m] (tangentialSpring),
    the normal force of the last step fn [N] (negative: the bodies were not
    in contact at the last step, so the contact is new) and the normal
    velocity correction dv [m/s] that the step after a contact's first step
    owes (see contactLaw). Histories are kept by the cloud, keyed by the
    particles' global ids (and wall and feature for walls).
\*---------------------------------------------------------------------------*/
#ifndef dem_contactHistory_H
#define dem_contactHistory_H

#include "vector.H"

namespace Foam
{
namespace dem
{

struct contactHistory
{
    //- Tangential spring [m]
    vector xi = Zero;
    //- Normal force of the last step [N]; < 0: not in contact then
    scalar fn = -1;
    //- Normal velocity correction for this step [m/s]
    scalar dv = 0;

    //- In contact at the last step
    bool active() const { return fn >= 0; }
};

} // End namespace dem
} // End namespace Foam

#endif
