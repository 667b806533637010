/*---------------------------------------------------------------------------*\
Struct
    Foam::dem::pairCoeffs

Description
    Contact coefficients of one pair of materials (phase-phase or
    phase-wall), after mixing rules and explicit overrides. Entries that
    depend on the contact law (damping from restitution) are set by the
    law's prepare().
\*---------------------------------------------------------------------------*/
#ifndef dem_pairCoeffs_H
#define dem_pairCoeffs_H

#include "scalar.H"

namespace Foam
{
namespace dem
{

struct pairCoeffs
{
    //- Normal coefficient of restitution [-]
    scalar e = 1;
    //- Coulomb friction coefficient [-]
    scalar mu = 0;
    //- Rolling friction coefficient [-]
    scalar muR = 0;
    //- Linear normal stiffness [N/m] (linear law)
    scalar kn = 0;
    //- Linear tangential stiffness [N/m] (linear law)
    scalar kt = 0;
    //- Effective Young's modulus E* [Pa] (Hertz law)
    scalar Estar = 0;
    //- Effective shear modulus G* [Pa] (Hertz law)
    scalar Gstar = 0;
    //- Tangential to normal damping ratio [-]
    scalar etaTRatio = 0.5;
    //- Law-specific dimensionless normal damping (set by prepare())
    scalar damping = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
