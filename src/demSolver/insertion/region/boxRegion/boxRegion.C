#include "boxRegion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(boxRegion, 0);
    addToRunTimeSelectionTable(region, boxRegion, dictionary);
}
}


Foam::dem::boxRegion::boxRegion(const dictionary& dict, const fileName&)
:
    min_(dict.get<point>("min")),
    max_(dict.get<point>("max"))
{
    for (direction d = 0; d < 3; ++d)
    {
        if (!(max_[d] > min_[d]))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'max' " << max_ << " must exceed entry 'min' "
                << min_ << " in every component" << exit(FatalIOError);
        }
    }
}


bool Foam::dem::boxRegion::contains(const point& x, const scalar r) const
{
    for (direction d = 0; d < 3; ++d)
    {
        if (x[d] < min_[d] + r || x[d] > max_[d] - r) return false;
    }
    return true;
}


Foam::scalar Foam::dem::boxRegion::volume() const
{
    const vector s(max_ - min_);
    return s.x()*s.y()*s.z();
}
