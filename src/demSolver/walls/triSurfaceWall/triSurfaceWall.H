/*---------------------------------------------------------------------------*\
Class
    Foam::dem::triSurfaceWall

Description
    A wall from a triangulated surface: an STL file (ASCII or binary, any
    format OpenFOAM's triSurface reads) in constant/triSurface, the same
    files snappyHexMesh uses. Duplicate STL vertices are merged on reading.

    Each triangle is tested with its closest point to the sphere centre,
    which lies on its face, on one of its edges or on a vertex. A sphere
    touches a shared edge or vertex through every triangle that owns it, so
    contacts are reduced to one per feature:
    - face contacts are all kept (distinct triangles: a concave corner
      gives two genuine contacts);
    - an edge contact is kept once per edge, and dropped if a triangle
      owning the edge already has a face contact;
    - a vertex contact is kept once per vertex, and dropped if a kept face
      or edge owns the vertex.
    A sphere rolling across a shared edge or vertex of a flat surface thus
    feels exactly one contact.

    Triangles are binned in a uniform grid for the candidate search, with
    cells of twice the largest search range the cloud asks for (particle
    radius plus skin), enlarged where needed to keep the grid within
    maxBins cells (memory: one label per cell over the surface's bounding
    box, whatever the particles), or of binSize when given (an error if
    that needs more than maxBins cells). A triangle goes to the cells of
    its bounding box that its plane cuts (a cell's centre within half its
    diagonal of the plane), not to all of them: a slanted cone facet's
    box holds the hopper's interior.

Usage
    \table
        Property | Description                          | Required | Default
        file     | surface file in constant/triSurface  | yes      |
        binSize  | search-grid cell size [m]             | no       | auto
        maxBins  | most search-grid cells, 1 to 1e9      | no       | 1e6
    \endtable
    (plus the entries of wall).
    \verbatim
    hopper { type triSurface; file "hopper.stl"; material steel; }
    \endverbatim

SourceFiles
    triSurfaceWall.C
\*---------------------------------------------------------------------------*/
#ifndef dem_triSurfaceWall_H
#define dem_triSurfaceWall_H

#include "wall.H"
#include "FixedList.H"
#include <vector>

namespace Foam
{
namespace dem
{

class triSurfaceWall
:
    public wall
{
    std::vector<point> points_;
    std::vector<FixedList<label, 3>> tris_;
    std::vector<FixedList<label, 3>> triEdges_;
    label nEdges_;
    boundBox bb_;

    // Search grid
    scalar h_;
    FixedList<label, 3> nCells_;
    std::vector<label> cellStart_;
    std::vector<label> cellTris_;
    mutable std::vector<label> stamp_;
    mutable label stampValue_;

    //- Per triangle its plane: unit normal and offset (n & x = offset on
    //- the plane); a zero normal for a degenerate triangle
    std::vector<FixedList<scalar, 4>> planes_;

    //- A touched feature of contacts(): triangle, feature, closest point
    //- and its distance
    struct hit { label t; label feature; point p; scalar dist; };

    //- contacts()' touched features (kept between calls: no allocation)
    mutable DynamicList<hit> hits_;
    scalar binSize_;
    scalar maxBins_;
    scalar searchRange_;

    void buildTopology();
    void buildPlanes();
    void buildGrid(const scalar binSize);

    //- Search-grid cells over the bounding box with cells of edge h
    scalar nBins(const scalar h) const;
    label cellIndex(const label i, const label j, const label k) const
    {
        return i + nCells_[0]*(j + nCells_[1]*k);
    }

public:

    TypeName("triSurface");

    triSurfaceWall
    (
        const word& name,
        const dictionary& dict,
        const fileName& surfaceDir,
        const materialTable& materials
    );

    label nTriangles() const { return label(tris_.size()); }
    label nEdges() const { return nEdges_; }
    label nPoints() const { return label(points_.size()); }

    boundBox bounds() const override;

    //- Rebuild the search grid with cells of twice the range if the
    //- current cells are much larger (binSize not given)
    void setSearchRange(const scalar range) override;

    void findCandidates
    (
        const point& c,
        const scalar range,
        DynamicList<label>& prims
    ) const override;

    void contacts
    (
        const point& c,
        const scalar r,
        const label* prims,
        const label nPrims,
        DynamicList<wallContactPoint>& out
    ) const override;
};

} // End namespace dem
} // End namespace Foam

#endif
