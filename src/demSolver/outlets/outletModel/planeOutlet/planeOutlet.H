/*---------------------------------------------------------------------------*\
Class
    Foam::dem::planeOutlet

Description
    Outlet plane through point \f$ p \f$ [m] with normal \f$ n \f$
    pointing out of the domain: a particle is removed when its centre is
    beyond the plane, \f$ (x - p)\cdot n > 0 \f$.

Usage
    \table
        Property | Description                          | Required | Default
        type     | plane                                | yes      |
        point    | a point of the plane [m]             | yes      |
        normal   | outward normal (normalised), non-zero | yes     |
        checkInterval, openTime, closeTime | see outletModel | no |
    \endtable
    Example:
    \verbatim
    bottom { type plane; point (0 0 -0.01); normal (0 0 -1); }
    \endverbatim

SourceFiles
    planeOutlet.C
\*---------------------------------------------------------------------------*/
#ifndef dem_planeOutlet_H
#define dem_planeOutlet_H

#include "outletModel.H"

namespace Foam
{
namespace dem
{

class planeOutlet
:
    public outletModel
{
    point point_;
    vector normal_;

public:

    TypeName("plane");

    //- Construct from dictionary
    planeOutlet
    (
        const word& name,
        const dictionary& dict,
        const fileName& surfaceDir,
        const std::shared_ptr<massLedger>& ledger
    );

    virtual bool removes(const point& x) const
    {
        return ((x - point_) & normal_) > 0;
    }
};

} // End namespace dem
} // End namespace Foam

#endif
