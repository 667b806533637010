/*---------------------------------------------------------------------------*\
Class
    Foam::dem::outsideRegion

Description
    Outlet that removes every particle whose centre is outside a region
    (box, cylinder, triSurface; see region): the domain of the particles.

Usage
    \table
        Property | Description                          | Required | Default
        type     | outsideRegion                        | yes      |
        region   | region dictionary                    | yes      |
        checkInterval, openTime, closeTime | see outletModel | no |
    \endtable
    Example:
    \verbatim
    domain
    {
        type    outsideRegion;
        region  { type box; min (-0.1 -0.1 -0.1); max (0.1 0.1 0.5); }
        checkInterval 20;
    }
    \endverbatim

SourceFiles
    outsideRegion.C
\*---------------------------------------------------------------------------*/
#ifndef dem_outsideRegion_H
#define dem_outsideRegion_H

#include "outletModel.H"
#include "region.H"

namespace Foam
{
namespace dem
{

class outsideRegion
:
    public outletModel
{
    autoPtr<region> region_;

public:

    TypeName("outsideRegion");

    //- Construct from dictionary
    outsideRegion
    (
        const word& name,
        const dictionary& dict,
        const fileName& surfaceDir,
        const std::shared_ptr<massLedger>& ledger
    );

    virtual bool removes(const point& x) const
    {
        return !region_->inside(x);
    }
};

} // End namespace dem
} // End namespace Foam

#endif
