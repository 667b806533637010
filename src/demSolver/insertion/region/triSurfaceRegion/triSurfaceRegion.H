/*---------------------------------------------------------------------------*\
Class
    Foam::dem::triSurfaceRegion

Description
    Region enclosed by a closed triangulated surface (STL, OBJ, ... read by
    OpenFOAM's triSurface) in constant/triSurface. Inside/outside is the
    octree volume-type test of triSurfaceSearch; a sphere (x, r) is
    contained if x is inside and no triangle is nearer than r. The volume
    follows from the divergence theorem over the triangles,
    \f[
        V = \left| \frac{1}{6} \sum_t x_{t,0} \cdot (x_{t,1} \times x_{t,2})
            \right|  \quad [m^3]
    \f]
    The surface must be closed (every edge shared by exactly two
    triangles), else a FatalIOError.

Usage
    \table
        Property | Description                          | Required | Default
        type     | triSurface                           | yes      |
        file     | surface file, relative to constant/triSurface | yes |
    \endtable
    Example:
    \verbatim
    region { type triSurface; file "hopper.stl"; }
    \endverbatim

SourceFiles
    triSurfaceRegion.C
\*---------------------------------------------------------------------------*/
#ifndef dem_triSurfaceRegion_H
#define dem_triSurfaceRegion_H

#include "region.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

namespace Foam
{
namespace dem
{

class triSurfaceRegion
:
    public region
{
    //- The surface
    autoPtr<triSurface> surf_;

    //- Its search engine
    autoPtr<triSurfaceSearch> search_;

    //- Volume [m^3]
    scalar volume_;

public:

    TypeName("triSurface");

    //- Construct from dictionary; file relative to surfaceDir
    triSurfaceRegion(const dictionary& dict, const fileName& surfaceDir);

    virtual bool contains(const point& x, const scalar r) const;
    virtual boundBox bounds() const;
    virtual scalar volume() const { return volume_; }
};

} // End namespace dem
} // End namespace Foam

#endif
