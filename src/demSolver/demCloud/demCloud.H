/*---------------------------------------------------------------------------*\
Class
    Foam::dem::demCloud

Description
    The DEM engine: particles, materials, contact laws, walls, neighbour
    search and time integration, independent of any finite-volume mesh.

    Integration is velocity Verlet for translation and rotation (spheres:
    isotropic inertia):
    \f[
        U^{n+1/2} = U^n + \tfrac{\Delta t}{2}(F^n/m + g), \quad
        x^{n+1} = x^n + \Delta t\, U^{n+1/2}, \quad
        U^{n+1} = U^{n+1/2} + \tfrac{\Delta t}{2}(F^{n+1}/m + g)
    \f]
    and likewise for omega with the torque and I. Contact forces at n+1
    use the predicted velocities \f$ U^n + \Delta t\, a^n \f$ (second-order
    accurate damping; the first steps and the last of a damped contact are
    treated apart, see contactLaw; positions are exactly velocity Verlet's,
    so the momentum and energy properties of velocity Verlet are kept).

    Non-contact forces (particleForce: drag, buoyancy, ...) give an
    explicit part \f$ S_u \f$ and an implicit coefficient \f$ S_p \f$,
    \f$ F = S_u - S_p U \f$. With \f$ \beta = S_p/m \f$ and
    \f$ a = (F_c + S_u)/m + g \f$ each half kick is the exact solution of
    \f$ \dot U = a - \beta U \f$ over \f$ \Delta t/2 \f$:
    \f[
        U \leftarrow U + \phi(\beta, \tfrac{\Delta t}{2})(a - \beta U),
        \quad \phi(\beta, \tau) = \frac{1 - e^{-\beta\tau}}{\beta}
    \f]
    which is velocity Verlet for \f$ \beta \to 0 \f$, second order, and
    stable for any \f$ \beta \Delta t \f$ (a particle whose response time is
    below the step relaxes to its terminal velocity within the step). The
    forces are evaluated at \f$ x^{n+1} \f$ with the predicted velocity,
    after the contacts. The impulse the forces gave each particle (its
    momentum change less the contact and gravity impulses, the trapezoidal
    contact impulse being velocity Verlet's) is summed in the particle
    field forceImpulse [N s] for the momentum exchange with a gas, and the
    time integral of Sp (trapezoidal) in forceSpTime [kg]. The sums of
    S_u and S_p are kept from the last evaluation while every force says
    that its contribution is frozen and unchanged
    (particleForce::frozenState()) and no particle was added, removed,
    reordered or migrated.

    The time step is timeStep, or the smallest collision time divided by
    collisionTimeRatio. The collision time is taken over every phase pair
    and phase-wall pair at the smallest diameter of each phase (from its
    size distribution's minimum, or the particles present). A given
    timeStep larger than collisionTime/collisionTimeRatio is an error that
    prints both.

    Contact histories (contactHistory: the tangential spring and the
    normal state of contactLaw) belong to contacts: pair histories, one
    per contact (pairHistoryList), are keyed by the two global ids and
    carried across neighbour-list rebuilds and particle reordering; wall
    histories are keyed by (id, wall, feature),
    and a contact moving from one feature of a wall to the next (rolling
    across an edge of a triangulated wall) keeps its history.

Usage
    \table
        Property           | Description                      | Required | Default
        contactModel       | linearSpringDashpot, hertzMindlin | yes     |
        rollingModel       | none, constantTorque              | no      | none
        timeStep           | DEM time step [s], (0, 1]         | no      | auto
        collisionTimeRatio | min collision time / step, [1, 1e4] | no    | 50
        skin               | Verlet skin [m], (0, 1]           | no      | 0.3 d_min
        reorderInterval    | list builds between reorders (0 off) | no   | 20
        phases, wallMaterials, interactions | see materialTable | yes   |
        walls              | wall dictionaries, see wall        | no     |
        particleForces     | non-contact forces, see particleForce | no  |
    \endtable

SourceFiles
    demCloud.C
    demCloudForces.C
\*---------------------------------------------------------------------------*/
#ifndef dem_demCloud_H
#define dem_demCloud_H

#include "particleStore.H"
#include "materialTable.H"
#include "contactLaw.H"
#include "rollingModel.H"
#include "wall.H"
#include "neighbourSearch.H"
#include "pairHistoryList.H"
#include "cloudFunction.H"
#include "particleForce.H"
#include "processorDomain.H"
#include "PtrList.H"
#include "Pstream.H"
#include <unordered_map>

namespace Foam
{
namespace dem
{

class demCloud
{
public:

    //- Key of a contact history: (id, id) or (id, wall, feature)
    struct historyKey
    {
        particleStore::idType a;
        particleStore::idType b;
        bool operator==(const historyKey& k) const
        {
            return a == k.a && b == k.b;
        }
    };
    struct historyHash
    {
        size_t operator()(const historyKey& k) const
        {
            return std::hash<std::uint64_t>()
            (
                std::uint64_t(k.a)*0x9E3779B97F4A7C15ULL ^ std::uint64_t(k.b)
            );
        }
    };
    typedef std::unordered_map<historyKey, contactHistory, historyHash>
        historyMap;

    //- Engine state a restart needs besides the particles (checkpoint)
    struct engineState
    {
        bool initialised = false;
        scalar time = 0;
        label step = 0;
        scalar deltaT = 0;
        scalar skin = 0;
        //- Neighbour-list builds so far (reorder counter)
        label nBuilds = 0;
        scalar displacementBound = 0;
        //- Pair histories: the two ids of each pair (2 per pair), spring,
        //- normal state and normal velocity correction (contactHistory)
        std::vector<particleStore::idType> pairIds;
        std::vector<vector> pairXi;
        std::vector<label> pairState;
        std::vector<scalar> pairDv;
        //- Wall histories: particle id, wall index, feature key, spring,
        //- normal state and normal velocity correction
        std::vector<particleStore::idType> wallIds;
        std::vector<label> wallIndex;
        std::vector<label> wallFeature;
        std::vector<vector> wallXi;
        std::vector<label> wallState;
        std::vector<scalar> wallDv;
    };

    //- CPU seconds of this thread in the parts of the step (profiling)
    struct cpuTimes
    {
        scalar pairs = 0;
        scalar walls = 0;
        scalar lists = 0;
    };

private:

    dictionary dict_;
    vector g_;
    autoPtr<contactLaw> law_;
    autoPtr<rollingModel> rolling_;
    materialTable materials_;
    particleStore particles_;
    PtrList<wall> walls_;
    neighbourSearch search_;

    scalar dt_;
    //- Largest allowed step (set with the first subCycle)
    scalar dtLimit_;
    scalar givenDt_;
    scalar collisionTimeRatio_;
    bool skinGiven_;
    label reorderInterval_;
    scalar time_;
    label step_;
    bool initialised_;
    bool listValid_;

    //- Smallest diameter of each phase (from the size distributions)
    std::vector<scalar> phaseMinD_;

    //- Pair histories: an entry per contact, an index per listed pair
    pairHistoryList pairHist_;

    //- The listed pairs in contact of a block of the pair loop (scratch)
    std::vector<label> touching_;

    //- Wall candidates per particle (CSR): wall index and primitive
    std::vector<label> wallStart_;
    std::vector<std::pair<label, label>> wallCand_;
    std::vector<vector> wallDisp0_;

    //- Wall histories of the last step, in particle order (CSR by index)
    struct wallHistory
    {
        historyKey key;
        contactHistory h;
    };
    std::vector<wallHistory> wallHist_;
    std::vector<wallHistory> wallHistNew_;
    std::vector<label> wallHistStart_;
    std::vector<label> wallHistStartNew_;

    //- Wall histories by key, after a rebuild changed the indices
    historyMap wallCarry_;

    //- Upper bound of any particle's displacement since the last build
    scalar displacementBound_;

    scalar maxOverlapRatio_;
    scalar elasticEnergy_;

    //- Sum the contacts' elastic energy at each force evaluation
    bool trackEnergy_;

    //- Insertion, outlets, monitors
    PtrList<cloudFunction> functions_;

    //- Non-contact forces
    PtrList<particleForce> forces_;

    //- Fields of the non-contact forces (declared with the first force):
    //  explicit part, implicit coefficient, the half-step velocity and the
    //  impulse given since the last resetForceImpulse()
    particleField<vector>* Su_;
    particleField<scalar>* Sp_;
    particleField<vector>* Uhalf_;
    particleField<vector>* impulse_;
    //- Integral of Sp over time since resetForceImpulse() [kg]
    particleField<scalar>* SpTime_;

    //- Su_ and Sp_ hold the sums of the forces at these frozenState()s
    //- and the store's layoutVersion (if sumsValid_)
    std::vector<label> sumStates_;
    label sumLayout_ = -1;
    bool sumsValid_ = false;

    //- Builds before this cloud's search existed (restart): the reorder
    //  counter is search_.nBuilds() + buildOffset_
    label buildOffset_;

    //- Accumulate cpuTimes (off by default: two clock reads per part)
    bool profile_ = false;
    cpuTimes cpu_;

    // Parallel (see demCloudParallel.C)

        //- This processor's subdomain (nullptr: serial)
        const processorDomain* domain_ = nullptr;
        //- The particle's cell, the hint of domain_->contains()
        particleField<label>* cell_ = nullptr;
        //- Owned particles sent as ghosts to each processor
        std::vector<std::vector<label>> ghostSend_;
        //- Ghosts from processor q: [ghostFrom_[q], ghostFrom_[q+1])
        std::vector<label> ghostFrom_;
        //- Particles received by migration so far
        label nMigrated_ = 0;
        //- Wall-clock seconds in ghost refresh, migration and ghost
        //- exchange (reductions included)
        double commTime_ = 0;
        //- Of commTime_, the rebuild flag's reductions (the wait for the
        //- slowest processor included)
        double reduceTime_ = 0;
        //- The name of the checkpoint a function asked for (empty: none)
        word checkpointRequest_;
        //- Message buffers of the ghost refresh (kept: no allocation per
        //- step)
        std::vector<std::vector<char>> refreshOut_;
        std::vector<std::vector<char>> refreshIn_;

    // Private Member Functions

        void readWalls(const fileName& surfaceDir);
        void rebuildLists();
        void buildWallCandidates();
        bool wallsMovedTooFar() const;
        void computeForces();
        void pairForces();
        void wallForces();
        //- The pair and wall loops for the law type Law (its evaluate
        //- inlined); Law = contactLaw: any law, by its virtual functions
        template<class Law>
        void pairForcesT(const Law& law);
        template<class Law>
        void wallForcesT(const Law& law);
        //- Keep the lists valid through the removal of particle i (the
        //- last particle, index last, took its place): its pairs, wall
        //- candidates and wall histories are dropped, the last one's moved
        void removeFromLists(const label i, const label last);
        void readForces();
        //- Sum the non-contact forces into Su and Sp (kept if every force
        //- is frozen and unchanged and the particles are the same)
        void computeParticleForces();
        //- First half kick and drift: without and with non-contact forces
        void drift(const scalar dt);
        void driftWithForces(const scalar dt);
        //- Second half kick
        void kick(const scalar dt);
        void kickWithForces(const scalar dt);
        //- Send the particles that left the subdomain to their new
        //- processors with the histories of their contacts (pairs: the
        //- carried pair histories, keyed by ids, completed with the
        //- arrivals')
        void migrateParticles(std::vector<pairHistoryList::entry>& pairs);
        //- Copy the owned particles within interaction range of another
        //- subdomain there as ghosts
        void exchangeGhosts();
        //- Send the ghosts' positions and velocities again (every step)
        void refreshGhosts();
        //- True if the lists must be rebuilt now (the same on every
        //- processor)
        bool needsRebuild();

public:

    //- Construct from demProperties; gravity [m/s^2]; STL folder
    demCloud
    (
        const dictionary& dict,
        const vector& g,
        const fileName& surfaceDir = fileName::null
    );

    // Access

        const dictionary& dict() const { return dict_; }
        particleStore& particles() { return particles_; }
        const particleStore& particles() const { return particles_; }
        const materialTable& materials() const { return materials_; }
        const contactLaw& law() const { return law_(); }
        const PtrList<wall>& walls() const { return walls_; }
        PtrList<wall>& walls() { return walls_; }
        const neighbourSearch& search() const { return search_; }
        const vector& g() const { return g_; }
        scalar time() const { return time_; }
        label stepIndex() const { return step_; }
        scalar maxOverlapRatio() const { return maxOverlapRatio_; }
        //- The history of listed pair k (a default one if it has none)
        const contactHistory& pairHistory(const label k) const
        {
            return pairHist_.history(k);
        }
        //- The pair histories (an entry per contact)
        const pairHistoryList& pairHistories() const { return pairHist_; }
        //- Number of particle-wall contacts with a history
        label nWallHistories() const { return label(wallHist_.size()); }

    // Time step

        //- Smallest collision time of the system [s]
        scalar collisionTime() const;

        //- Set the DEM step (checked against the collision time)
        void setTimeStep();

        scalar deltaT() const { return dt_; }

        //- The limit of the DEM step that subCycle keeps to (timeStep, or
        //- the collision time over collisionTimeRatio), fixed at its
        //- first use
        scalar stepLimit();

    // Evolution

        //- Add a particle of a phase; returns its index
        label addParticle
        (
            const vector& x,
            const vector& U,
            const scalar d,
            const label phase,
            const vector& omega = Zero
        );

        //- Remove particle i (its contact histories go with it); the last
        //- particle takes index i. Serial runs keep the lists valid, a
        //- parallel run rebuilds them at the next step
        void removeParticle(const label i);

        //- Add a function called around every step (the cloud owns it)
        void addFunction(cloudFunction* f) { functions_.append(f); }

        //- Add a non-contact force (the cloud owns it)
        void addForce(autoPtr<particleForce>&& f);

        const PtrList<particleForce>& forces() const { return forces_; }

        //- Zero the forces' impulse and Sp-time fields (start of a fluid
        //- step)
        void resetForceImpulse();

        PtrList<cloudFunction>& functions() { return functions_; }

        //- Mark the neighbour lists stale (after external edits)
        void invalidateLists() { listValid_ = false; }

        //- Force a rebuild with reorder now (keeps histories)
        void reorderNow();

        //- Advance one DEM step
        void step();

        //- Advance by at least deltaT in whole DEM steps; returns steps
        label evolve(const scalar deltaT);

        //- Advance in whole steps until time >= tEnd - dt/2; returns steps
        label evolveTo(const scalar tEnd);

        //- Advance exactly deltaT in N equal steps, N the fewest that keep
        //- the step within its limit (timeStep, or the collision time over
        //- collisionTimeRatio); the sub-cycling of a fluid step. Returns N
        label subCycle(const scalar deltaT);

        //- Set the time (restart)
        void setTime(const scalar t, const label step) { time_ = t; step_ = step; }

    // Parallel

        //- Decompose the cloud over processors by this domain (the domain
        //  must outlive the cloud). Without one the run is serial
        void setDomain(const processorDomain& domain);

        bool parallel() const { return domain_ && Pstream::parRun(); }

        //- The processor owning each point of a list that every processor
        //- holds alike (collective); -1 for a point in no subdomain
        labelList owners(const UList<point>& x) const;

        //- The processor owning each point of this processor's own list
        //- (collective: each point is sent to the processors whose
        //- subdomain box holds it, which answer whether it lies in their
        //- subdomain; the lowest that does owns it); -1 for a point in no
        //- subdomain. nAll: the points of all processors (0: the result is
        //- empty)
        labelList ownersOfLocal(const UList<point>& x, label& nAll) const;

        //- Add particles that every processor lists alike (collective):
        //  each gets the next global id, and only its owner keeps it (a
        //  particle outside every subdomain goes to the master). So the
        //  same particles with the same ids appear on any number of
        //  processors. Returns each one's index here, -1 if elsewhere
        labelList addParticles
        (
            const UList<point>& x,
            const UList<vector>& U,
            const UList<scalar>& d,
            const labelUList& phase,
            const UList<vector>& omega = UList<vector>()
        );

        //- Rebuild the lists now in a parallel run, so that every particle
        //- is on the processor of its subdomain (collective; nothing in
        //- serial). The coupling calls it before it locates the particles
        void migrateNow();

        //- Every processor's next id the largest (after loading particles)
        void syncIds();

        //- Positions and diameters of all particles (every processor's)
        //- that meet a box (collective)
        void gatherInBox
        (
            const boundBox& bb,
            List<point>& x,
            List<scalar>& d
        ) const;

        //- Largest diameter of all particles (collective)
        scalar maxDiameter() const;

        //- Particles this processor received by migration so far
        label nMigrated() const { return nMigrated_; }

        //- Wall-clock seconds this processor spent communicating (ghost
        //- refresh, migration, ghost exchange, the rebuild reduction)
        double commTime() const { return commTime_; }

        //- Of commTime, the rebuild flag's reductions: mostly the wait
        //- for the slowest processor (load imbalance, not message cost)
        double reduceTime() const { return reduceTime_; }

        //- A function asks for a checkpoint at the end of this fluid step,
        //- kept as <name>_<time> (the case writes it: no I/O here)
        void requestCheckpoint(const word& name) { checkpointRequest_ = name; }

        //- The request, cleared (empty: none)
        word takeCheckpointRequest()
        {
            word n;
            n.swap(checkpointRequest_);
            return n;
        }

        //- Owned particles copied to each processor as ghosts
        const std::vector<std::vector<label>>& ghostSend() const
        {
            return ghostSend_;
        }

    // Checkpoint (exact restart)

        //- Rebuild the neighbour lists now, without reordering (histories
        //  kept). Call at every checkpoint, before checkpointState(): the
        //  restarted run rebuilds from the identical state, so pair order
        //  and force summation order match bitwise
        void prepareCheckpoint();

        //- The engine state (after prepareCheckpoint)
        engineState checkpointState() const;

        //- Restore the engine state; the particles must be in the store
        //  in the saved order, with f and t of the last step
        void restoreCheckpoint(const engineState& s);

        //- Neighbour-list builds so far, including those before a restart
        label nBuilds() const { return search_.nBuilds() + buildOffset_; }

    // Diagnostics

        scalar kineticEnergy() const { return particles_.kineticEnergy(); }
        //- Sum the contacts' elastic energy from the next step on (costs
        //- a few per cent of the contact loop)
        void trackEnergy(const bool on = true) { trackEnergy_ = on; }

        //- Accumulate the CPU time of pair forces, wall forces and list
        //- builds from now on (integration and the rest: step minus these)
        void profile(const bool on = true) { profile_ = on; }
        const cpuTimes& cpuTime() const { return cpu_; }

        //- Bytes held per structure (containers' capacities): the
        //- particle fields, the lists, the contact histories, the wall
        //- candidates and histories, the parallel buffers; "rebuild.*":
        //- the transient bytes of the last rebuild's history carry
        memoryList memoryUsage() const;

        //- Elastic energy of the normal springs at the last force
        //- evaluation [J] (zero unless trackEnergy)
        scalar elasticEnergy() const { return elasticEnergy_; }
        //- Potential energy in gravity relative to the origin [J]
        scalar potentialEnergy() const;
};

} // End namespace dem
} // End namespace Foam

#endif
