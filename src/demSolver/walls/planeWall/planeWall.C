#include "planeWall.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(planeWall, 0);
    addToRunTimeSelectionTable(wall, planeWall, dictionary);
}
}

Foam::dem::planeWall::planeWall
(
    const word& name,
    const dictionary& dict,
    const fileName& surfaceDir,
    const materialTable& materials
)
:
    wall(name, dict, materials),
    p0_(dict.get<point>("point")),
    n_(dict.get<vector>("normal"))
{
    const scalar m = mag(n_);
    if (m < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": zero normal" << exit(FatalIOError);
    }
    n_ /= m;
}


Foam::boundBox Foam::dem::planeWall::bounds() const
{
    // An infinite plane: the box of all space (no caller adds it to a
    // finite box; VGREAT keeps it clear of every coordinate in use)
    return boundBox(point::uniform(-VGREAT), point::uniform(VGREAT));
}


void Foam::dem::planeWall::findBehind
(
    const point* c,
    const scalar* d,
    const label n,
    DynamicList<label>& out
) const
{
    // s = (c - displacement - p0) & n <= -d/2, as behind()
    const point o(displacement_ + p0_);
    for (label i = 0; i < n; ++i)
    {
        if (((c[i] - o) & n_) <= -0.5*d[i]) out.append(i);
    }
}


void Foam::dem::planeWall::findCandidates
(
    const point& c,
    const scalar range,
    DynamicList<label>& prims
) const
{
    const scalar s = (c - displacement_ - p0_) & n_;
    if (s < range && s > -range)
    {
        prims.append(0);
    }
}


void Foam::dem::planeWall::contacts
(
    const point& c,
    const scalar r,
    const label* prims,
    const label nPrims,
    DynamicList<wallContactPoint>& out
) const
{
    const scalar s = (c - displacement_ - p0_) & n_;
    if (nPrims > 0 && s < r && s > -r)
    {
        // Behind the plane the distance is negative: overlap r - s > r
        out.append({c - s*n_, -n_, s, 0});
    }
}
