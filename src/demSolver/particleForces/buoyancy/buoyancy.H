/*---------------------------------------------------------------------------*\
Class
    Foam::dem::buoyancy

Description
    Archimedes' force of a fluid at rest of uniform density around the
    particles:
    \f[
        F = -\rho_f V_p g, \quad V_p = \pi d^3/6
    \f]
    with gravity g [m/s^2]. For a granular run in still air (or a liquid);
    a gas-coupled run takes the pressure-gradient force of its
    formulation instead.

Usage
    \table
        Property | Description                         | Required | Default
        rhoFluid | fluid density [kg/m^3], in [0, 1e5]  | yes      |
    \endtable
    \verbatim
    particleForces
    {
        buoyancy { rhoFluid 1.2; }
    }
    \endverbatim

SourceFiles
    buoyancy.C
\*---------------------------------------------------------------------------*/
#ifndef dem_buoyancy_H
#define dem_buoyancy_H

#include "particleForce.H"

namespace Foam
{
namespace dem
{

class buoyancy
:
    public particleForce
{
    const scalar rhoFluid_;
    const vector g_;

public:

    TypeName("buoyancy");

    buoyancy(const word& name, const dictionary& dict, const vector& g);

    forceSuSp calcCoupled(const particleStore& p, const label i) const override;
};

} // End namespace dem
} // End namespace Foam

#endif
