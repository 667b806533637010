/*---------------------------------------------------------------------------*\
Class
    Foam::dem::outletModel

Description
    Abstract base of the run-time selectable outlets: a cloudFunction that,
    after every checkInterval-th DEM step while the outlet is open
    (\f$ t_{open} \le t \le t_{close} \f$), removes every owned particle
    whose centre satisfies the model's criterion (removes()). Each removed
    particle is recorded in the shared massLedger (time [s], id, phase,
    diameter [m], mass [kg]) before it is removed. Removal is one batch
    per check, in descending index order (particleStore::remove swaps the
    last particle into the hole, so no index is skipped).

Usage
    \table
        Property      | Description                        | Required | Default
        type          | plane or outsideRegion             | yes      |
        checkInterval | steps between checks, >= 1         | no       | 1
        openTime      | time the outlet opens [s]          | no       | -inf
        closeTime     | time the outlet closes [s]         | no       | inf
    \endtable
    Example:
    \verbatim
    outlets
    {
        bottom { type plane; point (0 0 0); normal (0 0 -1); checkInterval 10; }
    }
    \endverbatim

SourceFiles
    outletModel.C
    outletModelNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_outletModel_H
#define dem_outletModel_H

#include "cloudFunction.H"
#include "massLedger.H"
#include "dictionary.H"
#include "point.H"
#include "runTimeSelectionTables.H"
#include <memory>

namespace Foam
{
namespace dem
{

class demCloud;

class outletModel
:
    public cloudFunction
{
    //- Shared mass book-keeping
    std::shared_ptr<massLedger> ledger_;

    label checkInterval_;
    scalar openTime_;
    scalar closeTime_;

    //- Number of particles removed by this outlet
    label nRemoved_;

public:

    //- Runtime type information
    TypeName("outletModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        outletModel,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const fileName& surfaceDir,
            const std::shared_ptr<massLedger>& ledger
        ),
        (name, dict, surfaceDir, ledger)
    );

    //- Construct from name, dictionary and ledger
    outletModel
    (
        const word& name,
        const dictionary& dict,
        const std::shared_ptr<massLedger>& ledger
    );

    //- Select from dictionary (keyword type)
    static autoPtr<outletModel> New
    (
        const word& name,
        const dictionary& dict,
        const fileName& surfaceDir,
        const std::shared_ptr<massLedger>& ledger
    );

    virtual ~outletModel() = default;

    // Member Functions

        //- True if a particle at centre x is to be removed
        virtual bool removes(const point& x) const = 0;

        //- True if the outlet removes, at its next check at or after t, a
        //- particle at x (it is not closed for good): such a particle is
        //- the outlet's, not lost (domainGuard)
        bool claims(const point& x, const scalar t) const
        {
            return t <= closeTime_ && removes(x);
        }

        //- Remove the particles now (regardless of checkInterval)
        void removeNow(demCloud& cloud);

        label nRemoved() const { return nRemoved_; }

        virtual void postStep(demCloud& cloud);
};

} // End namespace dem
} // End namespace Foam

#endif
