/*---------------------------------------------------------------------------*\
Class
    Foam::dem::particleForce

Description
    Base class of the non-contact forces on the particles (drag, pressure
    gradient, buoyancy, ...), after OpenFOAM's ParticleForce: a force gives,
    for each particle, an explicit part Su [N] and an implicit coefficient
    Sp [kg/s],
    \f[
        F = S_u - S_p U,
    \f]
    (for a drag law Su = K U_gas, Sp = K). The cloud sums them over its
    forces and integrates the linear part analytically within each half
    step (demCloud), so a particle whose response time m/Sp is far below
    the DEM step stays stable.

    Forces are run-time selectable in demProperties:
    \verbatim
    particleForces
    {
        buoyancy { rhoFluid 1.2; }
    }
    \endverbatim
    (the keyword is the type), or added by a gas-coupling model with
    demCloud::addForce(). They see the current particle state (the
    predicted velocity within a step) and, for coupled forces, fluid
    fields frozen over the fluid step. A force frozen between fluid steps
    says so (frozenState()), and the cloud then sums it only when it or
    the particles changed.

SourceFiles
    particleForce.C
    particleForceNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_particleForce_H
#define dem_particleForce_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "particleStore.H"

namespace Foam
{
namespace dem
{

//- Explicit force and implicit coefficient of one particle
struct forceSuSp
{
    //- Explicit part [N]
    vector Su;
    //- Implicit coefficient [kg/s]: the force is Su - Sp U
    scalar Sp;
};


class particleForce
{
    const word name_;

public:

    TypeName("particleForce");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleForce,
        dictionary,
        (const word& name, const dictionary& dict, const vector& g),
        (name, dict, g)
    );

    explicit particleForce(const word& name) : name_(name) {}

    //- Select by type (the keyword of its entry in particleForces)
    static autoPtr<particleForce> New
    (
        const word& type,
        const dictionary& dict,
        const vector& g
    );

    virtual ~particleForce() = default;

    const word& name() const { return name_; }

    //- Force on owned particle i
    virtual forceSuSp calcCoupled(const particleStore& p, const label i) const = 0;

    //- Add the force on every owned particle to Su and Sp (override for
    //- a loop without a virtual call per particle)
    virtual void addCoupled(const particleStore& p, vector* Su, scalar* Sp) const;

    //- -1 (default): the contribution may change at any step. A force
    //- whose Su and Sp do not depend on the particles' state (position,
    //- velocity) returns a number that it changes whenever its values
    //- change (e.g. once per fluid step): while every force returns an
    //- unchanged number and no particle was added, removed, reordered or
    //- migrated (particleStore::layoutVersion), the cloud keeps its sums
    virtual label frozenState() const { return -1; }
};

} // End namespace dem
} // End namespace Foam

#endif
