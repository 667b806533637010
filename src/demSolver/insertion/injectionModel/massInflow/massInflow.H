/*---------------------------------------------------------------------------*\
Class
    Foam::dem::massInflow

Description
    Continuous particle inflow through a planar patch (disc or polygon,
    see inflowPatch) with the MFIX mass-inflow semantics. Per phase p the
    mass flow rate [kg/s] is
    \f[
        \dot m_p = \rho_p\, \alpha_p\, |U_p \cdot n|\, A
    \f]
    (inflow velocity U_p [m/s], solids volume fraction alpha_p, patch
    area A [m^2], density rho_p [kg/m^3]), or is given as massFlowRate.

    Particles enter in batches at the nominal times
    \f$ t_k = t_{start} + k\,\Delta t_{ins} \f$ (at the first DEM step
    starting at or after t_k, while \f$ t_k < t_{end} \f$). Batch k owes
    the mass of the interval that follows it: the cumulative target is
    \f$ M_p(k) = \dot m_p\,(\min(t_k + \Delta t_{ins}, t_{end}) - t_{start}) \f$,
    capped at totalMass. Particles are drawn from the size distribution
    and inserted while \f$ M_{ins,p} + m_{next}/2 \le M_p(k) \f$; the drawn
    but not yet inserted particle is kept for the next batch, so the owed
    mass carries over exactly and the inserted mass never drifts from the
    target by more than half a particle (and a phase with totalMass ends
    within half a particle of it).

    A batch places its particles with centres at random points of the
    patch moved upstream by a uniform depth in
    \f$ [0, |U_p\cdot n|\,\Delta t_{ins}] \f$: the slab the inflow empties
    during the interval. The slab (plus the largest particle radius) must
    be clear of every wall active at or after startTime: a wall crossing
    it stops the run at construction (4000 probe spheres, fixed seed).
    Upstream is \f$ -\mathrm{sign}(U_p\cdot n)\, n \f$.
    Candidates overlapping existing or new particles (placementGrid) are
    rejected; after maxAttempts rejections the particle waits for the
    next batch (still owed). The default insertionInterval is the time the
    fastest phase takes to cross one slab thickness,
    \f$ \Delta t_{ins} = \delta / \max_p |U_p\cdot n| \f$.

Usage
    \table
        Property          | Description                      | Required | Default
        type              | massInflow                       | yes      |
        patch             | inflowPatch dictionary           | yes      |
        startTime         | start of the inflow [s]          | no       | 0
        endTime           | end of the inflow [s], > startTime | no     | unbounded
        thickness         | slab thickness delta [m], > 0    | no       | 2 d_max
        insertionInterval | batch interval [s], > 0          | no       | delta/max|U.n|
        maxAttempts       | placement attempts per particle, >= 1 | no  | 1000
        seed              | random seed, >= 0                | no       | 0
        phases            | per-phase sub-dictionaries       | yes      |
    \endtable
    Per phase:
    \table
        Property     | Description                         | Required | Default
        U            | inflow velocity [m/s], U.n > 0 (n: the patch normal, into the domain) | yes |
        alpha        | solids volume fraction, (0, 1)      | alpha or massFlowRate |
        massFlowRate | mass flow rate [kg/s], > 0          | alpha or massFlowRate |
        totalMass    | mass after which the phase stops [kg], > 0 | no | unbounded
        sizeDistribution | overrides the phase's one       | no       |
    \endtable

    Example:
    \verbatim
    feed
    {
        type        massInflow;
        patch       { type disc; centre (0 0 0.3); normal (0 0 -1); radius 0.02; }
        startTime   0;
        endTime     2;
        phases
        {
            fines  { U (0 0 -0.5); alpha 0.1; totalMass 0.2; }
            coarse { U (0 0 -0.5); massFlowRate 0.05; }
        }
    }
    \endverbatim

SourceFiles
    massInflow.C
\*---------------------------------------------------------------------------*/
#ifndef dem_massInflow_H
#define dem_massInflow_H

#include "injectionModel.H"
#include "inflowPatch.H"

namespace Foam
{
namespace dem
{

class massInflow
:
    public injectionModel
{
    //- Inflow of one phase
    struct source
    {
        label phase;
        vector U;
        scalar massFlowRate;
        scalar totalMass;
        std::shared_ptr<psdModel> psd;
        scalar inserted;
        scalar nextD;
        bool finished;
    };

    autoPtr<inflowPatch> patch_;
    std::vector<source> sources_;
    scalar startTime_;
    scalar endTime_;
    scalar thickness_;
    scalar interval_;
    label maxAttempts_;

    //- Index of the next batch
    label batch_;

    //- Insert batch k
    void insertBatch(demCloud& cloud);

    //- FatalIOError if a wall active at or after startTime crosses the
    //- slab (probe spheres of radius rMax at random slab points)
    void checkSlab
    (
        const demCloud& cloud,
        const dictionary& dict,
        const scalar rMax,
        const scalar depthMax
    ) const;

public:

    TypeName("massInflow");

    //- Construct from dictionary
    massInflow
    (
        const word& name,
        const dictionary& dict,
        demCloud& cloud,
        const fileName& surfaceDir,
        const std::shared_ptr<massLedger>& ledger
    );

    // Access

        //- Mass flow rate of the i-th phase entry [kg/s]
        scalar massFlowRate(const label i) const
        {
            return sources_[i].massFlowRate;
        }

        //- Mass inserted of the i-th phase entry [kg]
        scalar massInserted(const label i) const
        {
            return sources_[i].inserted;
        }

        //- Batch interval [s]
        scalar insertionInterval() const { return interval_; }

    virtual void preStep(demCloud& cloud);

    void writeState(dictionary& dict) const override;
    void readState(const dictionary& dict) override;
};

} // End namespace dem
} // End namespace Foam

#endif
