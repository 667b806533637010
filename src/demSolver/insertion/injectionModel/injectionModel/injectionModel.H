/*---------------------------------------------------------------------------*\
Class
    Foam::dem::injectionModel

Description
    Abstract base of the run-time selectable particle injection models. An
    injection model is a cloudFunction that adds particles in preStep and
    books every inserted particle in the shared massLedger.

    Per phase (sub-dictionary of \c phases named after a solid phase of
    the materialTable) the diameters come from the entry's own
    sizeDistribution, or else from the phase's sizeDistribution in
    demProperties (see psdModel). At start each model logs, per phase,
    the requested (distribution) and the sampled number-mean
    \f$\bar d_n\f$, mass-mean \f$ d_{43} = \sum d^4/\sum d^3 \f$ and
    standard deviation \f$\sigma_n\f$ of the diameter [m].

    Random numbers come from one std::mt19937_64 seeded with \c seed: the
    same seed gives the same particles.

Usage
    \table
        Property | Description                          | Required | Default
        type     | fillRegion or massInflow             | yes      |
        seed     | random seed, >= 0                    | no       | 0
        phases   | per-phase sub-dictionaries           | yes      |
    \endtable
    Example (see the derived classes):
    \verbatim
    injection
    {
        bed
        {
            type    fillRegion;
            seed    1;
            region  { type box; min (0 0 0); max (0.1 0.1 0.1); }
            phases  { glass { volumeFraction 0.3; } }
        }
    }
    \endverbatim

SourceFiles
    injectionModel.C
    injectionModelNew.C
\*---------------------------------------------------------------------------*/
#ifndef dem_injectionModel_H
#define dem_injectionModel_H

#include "cloudFunction.H"
#include "massLedger.H"
#include "DynamicList.H"
#include "psdModel.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include <memory>
#include <random>

namespace Foam
{
namespace dem
{

class demCloud;

class injectionModel
:
    public cloudFunction
{
protected:

    // Protected data

        //- Model dictionary
        const dictionary dict_;

        //- Shared mass book-keeping
        std::shared_ptr<massLedger> ledger_;

        //- Random number generator
        std::mt19937_64 gen_;

        //- Particles queued by insert()
        DynamicList<vector> newX_;
        DynamicList<vector> newU_;
        DynamicList<scalar> newD_;
        DynamicList<label> newPhase_;


    // Protected Member Functions

        //- Solid phase index of a phase name (FatalIOError if unknown)
        static label phaseIndex
        (
            const demCloud& cloud,
            const word& name,
            const dictionary& context
        );

        //- Size distribution of a phase entry: its own sizeDistribution,
        //  or the phase's in the materials (FatalIOError if neither)
        static autoPtr<psdModel> phasePsd
        (
            const demCloud& cloud,
            const label phase,
            const dictionary& phaseDict
        );

        //- Log requested and sampled moments of the diameters of a phase
        void reportSizes
        (
            const word& phaseName,
            const psdModel& psd,
            const std::vector<scalar>& sampled
        ) const;

        //- Queue a particle for insertion (see commit)
        void insert
        (
            const vector& x,
            const vector& U,
            const scalar d,
            const label phase
        );

        //- Add the queued particles to the cloud and the ledger: every
        //  processor draws the same particles, each keeps those in its
        //  subdomain (demCloud::addParticles; collective)
        void commit(demCloud& cloud);

        //- Mass of a sphere of a phase [kg]
        static scalar sphereMass
        (
            const demCloud& cloud,
            const label phase,
            const scalar d
        );

public:

    //- Runtime type information
    TypeName("injectionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        injectionModel,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            demCloud& cloud,
            const fileName& surfaceDir,
            const std::shared_ptr<massLedger>& ledger
        ),
        (name, dict, cloud, surfaceDir, ledger)
    );

    //- Construct from name, dictionary and ledger (reads seed)
    injectionModel
    (
        const word& name,
        const dictionary& dict,
        const std::shared_ptr<massLedger>& ledger
    );

    //- Select from dictionary (keyword type)
    static autoPtr<injectionModel> New
    (
        const word& name,
        const dictionary& dict,
        demCloud& cloud,
        const fileName& surfaceDir,
        const std::shared_ptr<massLedger>& ledger
    );

    virtual ~injectionModel() = default;

    //- The random generator's state (restart)
    virtual void writeState(dictionary& dict) const;
    virtual void readState(const dictionary& dict);

    const massLedger& ledger() const { return *ledger_; }
};

} // End namespace dem
} // End namespace Foam

#endif
