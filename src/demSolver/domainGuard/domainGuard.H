/*---------------------------------------------------------------------------*\
Class
    Foam::dem::domainGuard

Description
    Removes at once every particle that left the simulated domain away
    from an outlet, and books it in the massLedger as lost (not as
    discharged: lost particles are in no discharge or segregation record),
    so that inserted = in domain + discharged + lost holds exactly.

    After every DEM step a particle whose centre is outside the domain box
    and that no outlet claims (outletModel::claims: an outlet that is not
    closed for good would remove it) is lost. An application with a mesh
    also calls removeLost() with its own test (the centre is in no cell),
    at each fluid step. Each step that loses particles prints a warning
    (time, count, the first few ids, phases and positions, the total so
    far); after maxWarnings warnings only the summary counts them.

    A one-sided wall (a plane) bounds the domain too: after every DEM step
    a particle wholly behind an active plane wall (its centre at least its
    radius behind it: no contact pushes it back, e.g. one pushed through a
    too soft wall) is lost in the same way. Particles that are already
    behind a plane wall when it becomes active (activeFrom) are not:
    they are exempt until it is deactivated (a restart after activeFrom
    exempts the particles behind it at the restart).

    Before every step, each particle placed since the last step (by an
    injection, initialPacking or a restart) must be inside the domain, not
    wholly behind an active plane wall, and clear of every active wall
    (particles present when the guard is set up, from initialPacking or a
    restart, are not checked for wall contact: a settled bed touches its
    walls), else a FatalError names it and its position: a fill region, an
    inflow slab or a packing offset that lies partly outside the domain,
    behind a plane wall or across a wall is an input error, not a loss.
    Particles that migration brings from another processor were checked
    there: after the first check they count as checked, before it (a
    restart's first list build) as present.

    The guard exists if demProperties has a domain box; dpmHopperFoam
    gives it the mesh's bounding box when demProperties has none.

Usage
    \table
        Property | Description                       | Required | Default
        min      | lower corner of the domain box [m] | yes     |
        max      | upper corner [m], > min in every direction | yes |
    \endtable
    \verbatim
    domain { min (-0.065 -0.065 -0.02); max (0.065 0.065 0.176); }
    \endverbatim

SourceFiles
    domainGuard.C
\*---------------------------------------------------------------------------*/
#ifndef dem_domainGuard_H
#define dem_domainGuard_H

#include "cloudFunction.H"
#include "massLedger.H"
#include "boundBox.H"
#include "particleStore.H"
#include <functional>
#include <memory>
#include <unordered_set>
#include <vector>

namespace Foam
{
namespace dem
{

class outletModel;
class wall;

class domainGuard
:
    public cloudFunction
{
    //- The domain box
    boundBox box_;

    //- The box as the warning names it
    std::string where_;

    //- Shared mass book-keeping
    std::shared_ptr<massLedger> ledger_;

    //- The cloud's outlets (owned by the cloud)
    std::vector<const outletModel*> outlets_;

    //- Warnings printed so far
    label nWarnings_;

    //- Particles below this index were checked after insertion
    label nChecked_;

    //- Whether preStep has checked once
    bool checkedOnce_;

    //- Particles present at construction (packing, restart): checked
    //- for the domain only (a settled bed touches its walls)
    label nPresent_;

    //- The application's inside test of a point (a mesh), if any
    std::function<bool(const point&)> inside_;

    //- Per wall: active at the last check (-1: not yet checked)
    std::vector<int> wallActive_;

    //- Per wall: ids of the particles that were behind it when it became
    //- active (not lost while it stays active)
    std::vector<std::unordered_set<particleStore::idType>> exempt_;

    //- Exempt the particles behind the one-sided walls that became active
    //- since the last check; particles below nPresent also behind those
    //- active at the start that have a finite activeFrom (a restart)
    void updateWalls(demCloud& cloud);

    //- The active one-sided wall that particle i is wholly behind (and
    //- not exempt from), or nullptr
    const wall* behindWall(const demCloud& cloud, const label i) const;

public:

    //- Warnings printed before only the summary counts losses
    static const label maxWarnings = 20;

    //- Construct from the domain dictionary, the ledger and the outlets,
    //- for the particles of a cloud
    domainGuard
    (
        const dictionary& dict,
        const particleStore& particles,
        const std::shared_ptr<massLedger>& ledger,
        const std::vector<const outletModel*>& outlets
    );

    //- The guard among the cloud's functions, or nullptr
    static domainGuard* find(demCloud& cloud);

    const boundBox& box() const { return box_; }

    //- Set the application's test of a point being inside the domain
    void setInsideTest(const std::function<bool(const point&)>& inside)
    {
        inside_ = inside;
    }

    //- True if an outlet claims a particle at x at time t
    bool claimed(const point& x, const scalar t) const;

    //- Remove, as lost, every particle i for which outside(i) holds and
    //- that no outlet claims; where names the domain in the warning.
    //- outside(i) is evaluated before any particle at index <= i moves.
    //- Returns the number removed
    label removeLost
    (
        demCloud& cloud,
        const std::function<bool(label)>& outside,
        const std::string& where
    );

    //- FatalError if a particle placed since the last check (by an
    //- injection, initialPacking or a restart) is outside the domain (the
    //- box or the inside test), wholly behind an active plane wall or
    //- overlaps an active wall, unless an outlet claims it
    virtual void preStep(demCloud& cloud);

    //- Remove the particles outside the box or wholly behind an active
    //- plane wall
    virtual void postStep(demCloud& cloud);

    //- Particles from other processors at [first, nOwned) were checked
    //- where they were placed (present ones before the first check)
    virtual void particlesReceived(demCloud& cloud, const label first);
};

} // End namespace dem
} // End namespace Foam

#endif
