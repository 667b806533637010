#include "particleForce.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(particleForce, 0);
    defineRunTimeSelectionTable(particleForce, dictionary);
}
}


void Foam::dem::particleForce::addCoupled
(
    const particleStore& p,
    vector* Su,
    scalar* Sp
) const
{
    for (label i = 0; i < p.nOwned(); ++i)
    {
        const forceSuSp f = calcCoupled(p, i);
        Su[i] += f.Su;
        Sp[i] += f.Sp;
    }
}
