#include "buoyancy.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(buoyancy, 0);
    addToRunTimeSelectionTable(particleForce, buoyancy, dictionary);
}
}


Foam::dem::buoyancy::buoyancy
(
    const word& name,
    const dictionary& dict,
    const vector& g
)
:
    particleForce(name),
    rhoFluid_(readScalarInRange(dict, "rhoFluid", 0, 1e5)),
    g_(g)
{}


Foam::dem::forceSuSp Foam::dem::buoyancy::calcCoupled
(
    const particleStore& p,
    const label i
) const
{
    const scalar d = p.d()[i];
    return {-rhoFluid_*constant::mathematical::pi*d*d*d/6.0*g_, 0};
}
