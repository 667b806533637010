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
        //  exactly for every phase
        bool balanced(const particleStore& p) const;
};

} // End namespace dem
} // End namespace Foam

#endif
