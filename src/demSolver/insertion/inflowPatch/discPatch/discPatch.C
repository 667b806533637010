#include "discPatch.H"
#include "region.H"
#include "demDictRead.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(discPatch, 0);
    addToRunTimeSelectionTable(inflowPatch, discPatch, dictionary);
}
}


Foam::dem::discPatch::discPatch(const dictionary& dict)
:
    centre_(dict.get<point>("centre")),
    normal_(dict.get<vector>("normal")),
    radius_(readScalarInRange(dict, "radius", 0, unbounded, true))
{
    if (mag(normal_) <= VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'normal' must be non-zero" << exit(FatalIOError);
    }
    normal_ /= mag(normal_);
    // A tangent: cross with the axis least aligned with the normal
    const vector a =
        mag(normal_.x()) < 0.6 ? vector(1, 0, 0)
      : (mag(normal_.y()) < 0.6 ? vector(0, 1, 0) : vector(0, 0, 1));
    e1_ = normal_ ^ a;
    e1_ /= mag(e1_);
    e2_ = normal_ ^ e1_;
}


Foam::scalar Foam::dem::discPatch::area() const
{
    return constant::mathematical::pi*sqr(radius_);
}


Foam::boundBox Foam::dem::discPatch::bounds() const
{
    vector e;
    for (direction k = 0; k < 3; ++k)
    {
        e[k] = radius_*Foam::sqrt(max(0.0, 1 - sqr(normal_[k])));
    }
    return boundBox(centre_ - e, centre_ + e);
}


Foam::point Foam::dem::discPatch::randomPoint(std::mt19937_64& gen) const
{
    const scalar rr = radius_*Foam::sqrt(region::uniform01(gen));
    const scalar th =
        constant::mathematical::twoPi*region::uniform01(gen);
    return centre_ + rr*(Foam::cos(th)*e1_ + Foam::sin(th)*e2_);
}
