#include "polygonPatch.H"
#include "region.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(polygonPatch, 0);
    addToRunTimeSelectionTable(inflowPatch, polygonPatch, dictionary);
}
}


Foam::dem::polygonPatch::polygonPatch(const dictionary& dict)
:
    points_(dict.get<pointField>("points")),
    centre_(Zero),
    normal_(Zero),
    area_(0)
{
    const label n = points_.size();
    if (n < 3)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'points' needs at least 3 vertices, not " << n
            << exit(FatalIOError);
    }
    vector A(Zero);
    for (label k = 0; k < n; ++k)
    {
        A += 0.5*(points_[k] ^ points_[(k + 1) % n]);
        centre_ += points_[k]/n;
    }
    area_ = mag(A);
    const scalar size = mag(boundBox(points_, false).span());
    if (area_ <= SMALL*sqr(size) || area_ <= VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'points': the polygon has no area" << exit(FatalIOError);
    }
    normal_ = A/area_;
    cumArea_.setSize(n);
    scalar cum = 0;
    for (label k = 0; k < n; ++k)
    {
        const point& a = points_[k];
        const point& b = points_[(k + 1) % n];
        if (mag((a - centre_) & normal_) > 1e-6*size)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'points': vertex " << a << " is not in the plane "
                << "of the polygon" << exit(FatalIOError);
        }
        const scalar tri = 0.5*((a - centre_) ^ (b - centre_)) & normal_;
        const vector e1(b - a);
        const vector e2(points_[(k + 2) % n] - b);
        if (((e1 ^ e2) & normal_) < -1e-12*sqr(size) || tri <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'points': the polygon is not convex at vertex "
                << b << exit(FatalIOError);
        }
        cum += tri;
        cumArea_[k] = cum;
    }
    for (scalar& c : cumArea_) c /= cum;
}


Foam::point Foam::dem::polygonPatch::randomPoint(std::mt19937_64& gen) const
{
    const scalar u = region::uniform01(gen);
    label k = 0;
    while (k < cumArea_.size() - 1 && cumArea_[k] <= u) ++k;
    scalar a = region::uniform01(gen);
    scalar b = region::uniform01(gen);
    if (a + b > 1)
    {
        a = 1 - a;
        b = 1 - b;
    }
    const label n = points_.size();
    return centre_
        + a*(points_[k] - centre_) + b*(points_[(k + 1) % n] - centre_);
}
