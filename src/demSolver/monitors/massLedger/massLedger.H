/*---------------------------------------------------------------------------*\
Class
    Foam::dem::massLedger

Description
    Book-keeping of the particle mass per phase, shared (std::shared_ptr)
    by the injection models, outlets and monitors of a cloud:

    \f[
        M_{inserted,p} = M_{domain,p} + M_{removed,p} + M_{lost,p}
    \f]

    holds exactly at every step. Counts are integers; masses are summed
    in fixed point, as integers in units of \f$ 2^{-100} \f$ kg (a 128-bit
    integer, range \f$ \pm 1.3\times 10^{8} \f$ kg), so the sums are
    associative and the identity is exact, not only to round-off. Particle
    masses below \f$ 2^{-48} \f$ kg (3.6e-15 kg, a 15 micron glass bead)
    lose their lowest bits, identically in every sum.

    Every removal by an outlet (a discharge) is recorded in discharge
    order as an event (time [s], global id, phase, diameter [m], mass
    [kg]), which the discharge monitor reads. A particle that left the
    domain away from any outlet (domainGuard) is booked as lost: counted
    and weighed separately, not an event, so it is in no discharge or
    segregation record.

    Particles present when the ledger is set up (addExisting) count as
    inserted. Only owned particles are counted (serial runs).

SourceFiles
    massLedger.C
\*---------------------------------------------------------------------------*/
#ifndef dem_massLedger_H
#define dem_massLedger_H

#include "particleStore.H"
#include <vector>

namespace Foam
{
namespace dem
{

class massLedger
{
public:

    //- Fixed-point mass: integer multiple of 2^-100 kg
    __extension__ typedef __int128 exactMass;

    //- A removed particle
    struct event
    {
        scalar time;
        particleStore::idType id;
        label phase;
        scalar d;
        scalar m;
    };

private:

    label nPhases_;
    std::vector<label> nInserted_;
    std::vector<label> nRemoved_;
    std::vector<exactMass> mInserted_;
    std::vector<exactMass> mRemoved_;
    std::vector<label> nLost_;
    std::vector<exactMass> mLost_;

    //- Removals in discharge order
    std::vector<event> events_;

    //- The state of the last sync() (the same on every processor):
    //  counts, masses (inserted, removed, lost) and the number of events
    std::vector<label> syncedN_;
    std::vector<exactMass> syncedM_;
    size_t syncedEvents_;

    //- Counts and masses as one list each (sync)
    std::vector<label> counts() const;
    std::vector<exactMass> masses() const;

public:

    //- Construct for a number of phases
    explicit massLedger(const label nPhases);

    // Conversion

        //- Fixed-point value of a mass [kg]
        static exactMass toExact(const scalar m);

        //- Mass [kg] of a fixed-point value
        static scalar toScalar(const exactMass m);

    // Edit

        //- Count the particles present as inserted
        void addExisting(const particleStore& p);

        //- Record an inserted particle
        void inserted(const label phase, const scalar m);

        //- Record the removal of particle i (call before removing it)
        void removed(const scalar time, const particleStore& p, const label i);

        //- Record particle i as lost (call before removing it)
        void lost(const particleStore& p, const label i);

        //- Replace the lost counts and masses (restart from a checkpoint)
        void setLost
        (
            const std::vector<label>& nLost,
            const std::vector<exactMass>& mLost
        );

        //- Replace the whole state (restart from a checkpoint)
        void setState
        (
            const std::vector<label>& nInserted,
            const std::vector<label>& nRemoved,
            const std::vector<exactMass>& mInserted,
            const std::vector<exactMass>& mRemoved,
            const std::vector<event>& events
        );

    // Access

        label nPhases() const { return nPhases_; }
        label nInserted(const label ph) const { return nInserted_[ph]; }
        label nRemoved(const label ph) const { return nRemoved_[ph]; }
        exactMass exactInserted(const label ph) const { return mInserted_[ph]; }
        exactMass exactRemoved(const label ph) const { return mRemoved_[ph]; }
        label nLost(const label ph) const { return nLost_[ph]; }
        exactMass exactLost(const label ph) const { return mLost_[ph]; }
        //- Lost particles of all phases
        label nLostTotal() const;
        scalar massInserted(const label ph) const;
        scalar massLost(const label ph) const;
        scalar massRemoved(const label ph) const;
        const std::vector<event>& events() const { return events_; }

        //- Count and fixed-point mass of phase ph in the store
        static label nInDomain(const particleStore& p, const label ph);
        static exactMass exactInDomain(const particleStore& p, const label ph);

        //- True if inserted = in domain + removed + lost (counts, masses)
        //  exactly for every phase, over all processors (collective; call
        //  sync() first)
        bool balanced(const particleStore& p) const;

    // Parallel

        //- Make every processor's ledger the run's (collective): each
        //  processor books what happened to its own particles, sync() adds
        //  every processor's bookings since the last sync, in integers (so
        //  the sums are exact and independent of the processor count), and
        //  merges the new events in order of (time, id). In a serial run
        //  it only orders the new events
        void sync();

        //- Take the current state as synced (after setState on every
        //  processor alike)
        void markSynced();

        //- In-domain count and mass of a phase over all processors
        //  (collective)
        static label nInDomainAll(const particleStore& p, const label ph);
        static exactMass exactInDomainAll(const particleStore& p, const label ph);
};

} // End namespace dem
} // End namespace Foam

#endif
