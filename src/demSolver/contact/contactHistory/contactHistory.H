/*---------------------------------------------------------------------------*\
Struct
    Foam::dem::contactHistory

Description
    What a contact carries from one DEM step to the next, particle-particle
    and particle-wall alike: the tangential spring xi [m] (tangentialSpring),
    the normal state (newContact: the bodies were apart at the last step;
    firstStepDone: the contact's first step is done and has set the second
    step's normal force, kept as the normal velocity change dv [m/s] it
    gives in a step; inContact; see contactLaw).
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
    enum : label { newContact = -1, firstStepDone = 1, inContact = 0 };

    //- Tangential spring [m]
    vector xi = Zero;
    //- Normal velocity change of the second step's force [m/s]
    scalar dv = 0;
    //- Normal state
    label state = newContact;

    //- In contact at the last step
    bool active() const { return state != newContact; }
};

} // End namespace dem
} // End namespace Foam

#endif
