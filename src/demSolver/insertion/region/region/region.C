#include "region.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(region, 0);
    defineRunTimeSelectionTable(region, dictionary);
}
}


bool Foam::dem::region::randomPoint
(
    std::mt19937_64& gen,
    const scalar r,
    point& x,
    const label maxTries
) const
{
    const boundBox bb(bounds());
    const vector lo(bb.min() + vector::uniform(r));
    const vector span(bb.span() - vector::uniform(2*r));
    if (span.x() < 0 || span.y() < 0 || span.z() < 0)
    {
        return false;
    }
    for (label k = 0; k < maxTries; ++k)
    {
        const scalar a = uniform01(gen);
        const scalar b = uniform01(gen);
        const scalar c = uniform01(gen);
        x = lo + vector(a*span.x(), b*span.y(), c*span.z());
        if (contains(x, r))
        {
            return true;
        }
    }
    return false;
}
