/*---------------------------------------------------------------------------*\
Struct
    Foam::dem::contactHistory

Description
    What a contact carries from one DEM step to the next, particle-particle
    and particle-wall alike: the tangential spring xi [m] (tangentialSpring),
    the normal state and the one number that goes with it, dv (see
    contactLaw):
    - newContact: the bodies were apart at the last step (dv unused);
    - firstStepDone: the first step of a contact is done; dv is the time
      [s] from the onset to that step (linear law), or the normal velocity
      change [m/s] of the second step's force (Hertz);
    - secondStepDone: dv is the normal velocity change [m/s] of the third
      step's force (linear law);
    - lastStepDue: the force vanishes within the last step; dv is the
      normal velocity change [m/s] of the step after it;
    - inContact: dv unused (0);
    - dampedContact: in contact, a strongly damped pair (e below
      contactLaw::dampedRestitution) whose ordinary steps take the
      dashpot's own lag; dv is the overlap at the last step [m].
    Histories are kept by the cloud, keyed by the particles' global ids
    (and wall and feature for walls).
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
    //- Normal states
    enum : label
    {
        dampedContact = -2,
        newContact = -1,
        inContact = 0,
        firstStepDone = 1,
        secondStepDone = 2,
        lastStepDue = 3
    };

    //- Tangential spring [m]
    vector xi = Zero;
    //- The normal state's number (see above)
    scalar dv = 0;
    //- Normal state
    label state = newContact;

    //- In contact at the last step
    bool active() const { return state != newContact; }
};

} // End namespace dem
} // End namespace Foam

#endif
