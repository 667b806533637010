/*---------------------------------------------------------------------------*\
Class
    Foam::dem::planeWall

Description
    An infinite analytic plane through point with unit normal (normalised
    on input). Particles live on the side the normal points to; a sphere
    whose centre is within its radius of the plane (on either side) is in
    contact and is pushed along the normal. A sphere wholly behind the
    plane (its centre at least its radius behind) feels no contact and is
    outside the domain: dem::domainGuard refuses one placed there and
    removes one that gets there as lost.

Usage
    \table
        Property | Description               | Required | Default
        point    | a point of the plane [m]  | yes      |
        normal   | normal, towards particles | yes      |
    \endtable
    (plus the entries of wall)
    \verbatim
    floor { type plane; point (0 0 0); normal (0 0 1); material steel; }
    \endverbatim

SourceFiles
    planeWall.C
\*---------------------------------------------------------------------------*/
#ifndef dem_planeWall_H
#define dem_planeWall_H

#include "wall.H"

namespace Foam
{
namespace dem
{

class planeWall
:
    public wall
{
    point p0_;
    vector n_;

public:

    TypeName("plane");

    planeWall
    (
        const word& name,
        const dictionary& dict,
        const fileName& surfaceDir,
        const materialTable& materials
    );

    boundBox bounds() const override;

    bool oneSided() const override { return true; }

    //- The centre at least r behind the plane (signed distance <= -r)
    bool behind(const point& c, const scalar r) const override
    {
        return ((c - displacement_ - p0_) & n_) <= -r;
    }

    void findBehind
    (
        const point* c,
        const scalar* d,
        const label n,
        DynamicList<label>& out
    ) const override;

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
