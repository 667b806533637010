/*---------------------------------------------------------------------------*\
Class
    Foam::dem::cloudFunction

Description
    Something that acts on the cloud around each DEM step: insertion
    (adds particles before the step), outlets (remove particles after it),
    monitors. The cloud owns its functions and calls them in the order
    they were added.

    Adding particles (and removing them in a parallel run) invalidates the
    neighbour lists, and the next step rebuilds them: functions should act
    in batches (every few steps or at a time interval), not one particle
    per step. A removal in a serial run keeps the lists (the particle's
    pairs and wall candidates are dropped).

SourceFiles
    cloudFunction.H
\*---------------------------------------------------------------------------*/
#ifndef dem_cloudFunction_H
#define dem_cloudFunction_H

#include "dictionary.H"
#include "IOstream.H"

namespace Foam
{
namespace dem
{

class demCloud;

class cloudFunction
{
    word name_;

public:

    explicit cloudFunction(const word& name) : name_(name) {}

    virtual ~cloudFunction() = default;

    const word& name() const { return name_; }

    //- Called before each step, at the time the step starts
    virtual void preStep(demCloud&) {}

    //- Called after each step, at the time the step ended
    virtual void postStep(demCloud&) {}

    //- Called after migration appended particles from other processors
    //- at the owned indices [first, nOwned): within a step or outside one
    //- (a checkpoint's or the gas coupling's list rebuild)
    virtual void particlesReceived(demCloud&, const label) {}

    //- Store the state a restart needs (what was inserted, generators)
    virtual void writeState(dictionary&) const {}

    //- Restore the state written by writeState
    virtual void readState(const dictionary&) {}

    //- The writeState dictionary at full precision: dictionary::add
    //- formats scalars at the default precision, and a restart is exact
    dictionary state() const
    {
        const unsigned prec = IOstream::defaultPrecision(17);
        dictionary d;
        writeState(d);
        IOstream::defaultPrecision(prec);
        return d;
    }
};

} // End namespace dem
} // End namespace Foam

#endif
