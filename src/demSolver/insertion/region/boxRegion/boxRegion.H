/*---------------------------------------------------------------------------*\
Class
    Foam::dem::boxRegion

Description
    Axis-aligned box region \f$ x_{min} \le x \le x_{max} \f$ [m], volume
    \f$ V = \prod_k (x_{max,k} - x_{min,k}) \f$ [m^3]. A sphere (x, r) is
    contained if \f$ x_{min} + r \le x \le x_{max} - r \f$.

Usage
    \table
        Property | Description                          | Required | Default
        type     | box                                  | yes      |
        min      | lower corner [m]                     | yes      |
        max      | upper corner [m], > min in each component | yes |
    \endtable
    Example:
    \verbatim
    region { type box; min (0 0 0); max (0.1 0.1 0.2); }
    \endverbatim

SourceFiles
    boxRegion.C
\*---------------------------------------------------------------------------*/
#ifndef dem_boxRegion_H
#define dem_boxRegion_H

#include "region.H"

namespace Foam
{
namespace dem
{

class boxRegion
:
    public region
{
    //- Lower and upper corners [m]
    point min_;
    point max_;

public:

    TypeName("box");

    //- Construct from dictionary
    boxRegion(const dictionary& dict, const fileName& surfaceDir);

    virtual bool contains(const point& x, const scalar r) const;
    virtual boundBox bounds() const { return boundBox(min_, max_); }
    virtual scalar volume() const;
};

} // End namespace dem
} // End namespace Foam

#endif
