#include "triSurfaceRegion.H"
#include "stlCheck.H"
#include "OSspecific.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(triSurfaceRegion, 0);
    addToRunTimeSelectionTable(region, triSurfaceRegion, dictionary);
}
}


Foam::dem::triSurfaceRegion::triSurfaceRegion
(
    const dictionary& dict,
    const fileName& surfaceDir
)
:
    volume_(0)
{
    fileName file(dict.get<fileName>("file"));
    file.expand();
    if (!file.isAbsolute() && !surfaceDir.empty())
    {
        file = surfaceDir/file;
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'file': region surface file " << file << " not found"
            << exit(FatalIOError);
    }
    checkStlFile(file, dict, "Region");
    surf_.reset(new triSurface(file));
    const triSurface& s = surf_();
    if (s.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'file': surface " << file << " has no triangles"
            << exit(FatalIOError);
    }
    for (const labelList& ef : s.edgeFaces())
    {
        if (ef.size() != 2)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'file': surface " << file << " is not closed (an "
                << "edge has " << ef.size() << " triangles, not 2)"
                << exit(FatalIOError);
        }
    }
    const pointField& pts = s.points();
    scalar v = 0;
    for (const labelledTri& t : s)
    {
        v += pts[t[0]] & (pts[t[1]] ^ pts[t[2]]);
    }
    volume_ = mag(v)/6;
    search_.reset(new triSurfaceSearch(s));
}


bool Foam::dem::triSurfaceRegion::contains(const point& x, const scalar r) const
{
    if (!search_->calcInside(pointField(1, x))[0])
    {
        return false;
    }
    if (r <= 0)
    {
        return true;
    }
    return !search_->tree().findNearest(x, sqr(r)).hit();
}


Foam::boundBox Foam::dem::triSurfaceRegion::bounds() const
{
    return boundBox(surf_->points(), false);
}
