/*---------------------------------------------------------------------------*\
Class
    Foam::dem::cylinderRegion

Description
    Finite cylinder region between the centres of its end discs
    \f$ p_1, p_2 \f$ [m] with radius \f$ R \f$ [m]. With the axis
    \f$ a = (p_2 - p_1)/L \f$, \f$ L = |p_2 - p_1| \f$, a sphere (x, r) is
    contained if \f$ r \le (x - p_1)\cdot a \le L - r \f$ and its distance
    from the axis is at most \f$ R - r \f$. Volume \f$ V = \pi R^2 L \f$.

Usage
    \table
        Property | Description                          | Required | Default
        type     | cylinder                             | yes      |
        point1   | centre of the first end [m]          | yes      |
        point2   | centre of the second end [m], != point1 | yes   |
        radius   | radius [m], > 0                      | yes      |
    \endtable
    Example:
    \verbatim
    region { type cylinder; point1 (0 0 0); point2 (0 0 0.3); radius 0.05; }
    \endverbatim

SourceFiles
    cylinderRegion.C
\*---------------------------------------------------------------------------*/
#ifndef dem_cylinderRegion_H
#define dem_cylinderRegion_H

#include "region.H"

namespace Foam
{
namespace dem
{

class cylinderRegion
:
    public region
{
    //- End centres [m]
    point p1_;
    point p2_;

    //- Radius [m]
    scalar radius_;

    //- Unit axis and length [m]
    vector axis_;
    scalar length_;

public:

    TypeName("cylinder");

    //- Construct from dictionary
    cylinderRegion(const dictionary& dict, const fileName& surfaceDir);

    virtual bool contains(const point& x, const scalar r) const;
    virtual boundBox bounds() const;
    virtual scalar volume() const;
};

} // End namespace dem
} // End namespace Foam

#endif
