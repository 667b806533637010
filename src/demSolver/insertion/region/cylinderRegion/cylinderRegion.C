#include "cylinderRegion.H"
#include "demDictRead.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(cylinderRegion, 0);
    addToRunTimeSelectionTable(region, cylinderRegion, dictionary);
}
}


Foam::dem::cylinderRegion::cylinderRegion
(
    const dictionary& dict,
    const fileName&
)
:
    p1_(dict.get<point>("point1")),
    p2_(dict.get<point>("point2")),
    radius_(readScalarInRange(dict, "radius", 0, unbounded, true)),
    axis_(p2_ - p1_),
    length_(mag(axis_))
{
    if (length_ <= VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'point1' and 'point2' must differ (both " << p1_
            << ")" << exit(FatalIOError);
    }
    axis_ /= length_;
}


bool Foam::dem::cylinderRegion::contains(const point& x, const scalar r) const
{
    const vector dx(x - p1_);
    const scalar s = dx & axis_;
    if (s < r || s > length_ - r) return false;
    return magSqr(dx - s*axis_) <= sqr(radius_ - r) && r <= radius_;
}


Foam::boundBox Foam::dem::cylinderRegion::bounds() const
{
    // Extent of a disc of normal a in direction k: R sqrt(1 - a_k^2)
    vector e;
    for (direction k = 0; k < 3; ++k)
    {
        e[k] = radius_*Foam::sqrt(max(0.0, 1 - sqr(axis_[k])));
    }
    boundBox bb(p1_ - e, p1_ + e);
    bb.add(p2_ - e);
    bb.add(p2_ + e);
    return bb;
}


Foam::scalar Foam::dem::cylinderRegion::volume() const
{
    return constant::mathematical::pi*sqr(radius_)*length_;
}
