/*---------------------------------------------------------------------------*\
Class
    Foam::dem::fillRegion

Description
    Initial condition: fills one region, or a sequence of regions (stages,
    executed in order, for layered packings), with randomly placed,
    non-overlapping spheres, once, at the first step starting at or after
    startTime (or when execute() is called).

    Per phase the target is one of
      - \c number \f$ N \f$: N diameters are sampled;
      - \c mass \f$ M \f$ [kg]: diameters are sampled while
        \f$ \sum m + m_{next}/2 \le M \f$, so the inserted mass is within
        half the largest particle's mass of M;
      - \c volumeFraction \f$ \alpha \f$: as mass with
        \f$ M = \alpha \rho_s V_{region} \f$.

    All sampled diameters of a stage are sorted in descending order (large
    particles first) and placed one by one at uniformly random points with
    the whole sphere inside the region and no overlap with the existing
    or already placed particles; the overlap test uses a placementGrid of
    cell size \f$ \ge d_{max} \f$. After maxFailures times the number of
    particles of the stage consecutive rejected candidates the stage is a
    FatalIOError that states the achieved and the requested volume
    fraction: the target cannot be packed (random sequential addition of
    monodisperse spheres jams near \f$ \alpha \approx 0.38 \f$).

Usage
    \table
        Property    | Description                          | Required | Default
        type        | fillRegion                           | yes      |
        seed        | random seed, >= 0                    | no       | 0
        startTime   | time of the fill [s]                 | no       | first step
        maxFailures | consecutive failures per particle of the stage, >= 1 | no | 1000
        U           | initial velocity [m/s] (also per stage) | no    | (0 0 0)
        region      | region dictionary (single stage)     | yes*     |
        phases      | per-phase targets (single stage)     | yes*     |
        stages      | list of stage dictionaries with region, phases, U | yes* |
    \endtable
    (*) either region and phases, or stages (both is an error; a stage
    knows region, phases and U only). Per phase: exactly one of
    mass [kg] (> 0), number (>= 1), volumeFraction (0 < alpha < 1);
    optional sizeDistribution overriding the phase's one.

    Example:
    \verbatim
    bed
    {
        type    fillRegion;
        seed    3;
        stages
        (
            {
                region { type box; min (0 0 0); max (0.1 0.1 0.05); }
                phases { coarse { volumeFraction 0.3; } }
            }
            {
                region { type box; min (0 0 0.05); max (0.1 0.1 0.1); }
                phases { fines { mass 0.05; } coarse { number 200; } }
                U      (0 0 -0.1);
            }
        );
    }
    \endverbatim

SourceFiles
    fillRegion.C
\*---------------------------------------------------------------------------*/
#ifndef dem_fillRegion_H
#define dem_fillRegion_H

#include "injectionModel.H"
#include "region.H"

namespace Foam
{
namespace dem
{

class fillRegion
:
    public injectionModel
{
    //- Target of one phase in one stage
    struct target
    {
        label phase;
        word kind;
        scalar value;
        std::shared_ptr<psdModel> psd;
        dictionary dict;
    };

    //- One fill stage
    struct stage
    {
        std::shared_ptr<region> reg;
        vector U;
        std::vector<target> targets;
        dictionary dict;
    };

    std::vector<stage> stages_;
    scalar startTime_;
    bool startGiven_;
    label maxFailures_;
    bool done_;

    //- Read a stage
    stage readStage(const dictionary& d, demCloud& cloud, const fileName& sd);

    //- Sampled diameters of a target
    std::vector<scalar> sample
    (
        const demCloud& cloud,
        const target& t,
        const region& reg
    );

    //- Fill one stage
    void fill(demCloud& cloud, const stage& s);

public:

    TypeName("fillRegion");

    //- Construct from dictionary
    fillRegion
    (
        const word& name,
        const dictionary& dict,
        demCloud& cloud,
        const fileName& surfaceDir,
        const std::shared_ptr<massLedger>& ledger
    );

    //- Fill now (once); later calls do nothing
    void execute(demCloud& cloud);

    bool done() const { return done_; }

    void writeState(dictionary& dict) const override;
    void readState(const dictionary& dict) override;

    virtual void preStep(demCloud& cloud);
};

} // End namespace dem
} // End namespace Foam

#endif
