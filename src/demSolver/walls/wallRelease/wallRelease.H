/*---------------------------------------------------------------------------*\
Class
    Foam::dem::wallRelease

Description
    Removes a wall (a hopper's gate) once the bed has settled: a
    cloudFunction, made for every wall with an openWhen sub-dictionary.
    After every checkInterval-th DEM step from time `after` on it computes
    the kinetic energy per particle of all processors' particles,

        E = sum_i (m_i |U_i|^2 + I_i |omega_i|^2)/2 / N,

    and when E is below kineticEnergyPerParticle the wall disappears at that
    step's end (its activeUntil is set to the step's time), the log says
    when and why, and a checkpoint of the settled bed is asked for (the
    case writes it as checkpoints/<wall>Opened_<time>.h5). A wall's
    own activeUntil stays a deadline: the wall goes at whichever comes
    first (the step that passes the deadline logs the energy it had). No
    particle (an empty hopper before its inflow) is not settled.
    The opening is part of the restart state (the function's state).

Usage
    \table
        Property                | Description                           | Required | Default
        kineticEnergyPerParticle | threshold E [J], > 0                 | yes      |
        after                   | earliest time of a check [s]          | no       | -inf
        checkInterval           | DEM steps between checks, >= 1        | no       | 100
    \endtable
    Example (a glass bead of 1.5 mm at 7 mm/s carries 1e-10 J):
    \verbatim
    walls
    {
        gate
        {
            type plane; point (0 0 0); normal (0 0 1); material steel;
            activeUntil 2.0;
            openWhen { kineticEnergyPerParticle 1e-10; after 0.5; }
        }
    }
    \endverbatim

SourceFiles
    wallRelease.C
\*---------------------------------------------------------------------------*/
#ifndef dem_wallRelease_H
#define dem_wallRelease_H

#include "cloudFunction.H"

namespace Foam
{
namespace dem
{

class wall;

class wallRelease
:
    public cloudFunction
{
    //- The wall it removes (the cloud's: owned there)
    wall& wall_;
    scalar threshold_;
    scalar after_;
    label checkInterval_;
    //- The time the criterion opened the wall (-1: not yet)
    scalar openedAt_;

public:

    //- For wall w, from its openWhen dictionary
    wallRelease(wall& w, const dictionary& dict);

    void postStep(demCloud& cloud) override;

    void writeState(dictionary& d) const override;

    void readState(const dictionary& d) override;

    //- The time the criterion opened the wall (-1: not yet)
    scalar openedAt() const { return openedAt_; }
};

} // End namespace dem
} // End namespace Foam

#endif
