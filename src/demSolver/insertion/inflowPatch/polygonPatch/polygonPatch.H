/*---------------------------------------------------------------------------*\
Class
    Foam::dem::polygonPatch

Description
    Planar convex polygon inflow patch given by its vertices
    \f$ p_0 \dots p_{N-1} \f$ [m] in order. The vector area is Newell's
    \f$ \mathbf{A} = \tfrac12 \sum_k p_k \times p_{k+1} \f$, the area
    \f$ A = |\mathbf{A}| \f$ [m^2] and the normal \f$ \mathbf{A}/A \f$.
    Random points: a fan triangle from the centroid chosen with
    probability proportional to its area, then a uniform point in it.
    Non-planar (distance from the plane above 1e-6 of the size) or
    non-convex polygons are a FatalIOError.

Usage
    \table
        Property | Description                          | Required | Default
        type     | polygon                              | yes      |
        points   | vertices [m], at least 3, convex, in order | yes |
    \endtable
    Example:
    \verbatim
    patch { type polygon; points ((0 0 0.3) (0.1 0 0.3) (0.1 0.1 0.3) (0 0.1 0.3)); }
    \endverbatim

SourceFiles
    polygonPatch.C
\*---------------------------------------------------------------------------*/
#ifndef dem_polygonPatch_H
#define dem_polygonPatch_H

#include "inflowPatch.H"
#include "pointField.H"

namespace Foam
{
namespace dem
{

class polygonPatch
:
    public inflowPatch
{
    pointField points_;
    point centre_;
    vector normal_;
    scalar area_;

    //- Cumulative area fractions of the fan triangles
    scalarList cumArea_;

public:

    TypeName("polygon");

    //- Construct from dictionary
    explicit polygonPatch(const dictionary& dict);

    virtual point centre() const { return centre_; }
    virtual vector normal() const { return normal_; }
    virtual scalar area() const { return area_; }
    virtual boundBox bounds() const { return boundBox(points_, false); }
    virtual point randomPoint(std::mt19937_64& gen) const;
};

} // End namespace dem
} // End namespace Foam

#endif
