/*---------------------------------------------------------------------------*\
Class
    Foam::dem::particleStore

Description
    Structure-of-arrays storage of the DEM particles.

    Geometry and state are per particle: position x [m], velocity U [m/s],
    angular velocity omega [rad/s], force f [N], torque t [N m], diameter
    d [m], solid phase index, global id. Mass m = rho pi d^3/6 [kg] and
    moment of inertia I = m d^2/10 [kg m^2] are derived from the phase
    density when a particle is added. Each field is one contiguous array.

    The first nOwned() particles are owned by this processor; ghosts (copies
    of neighbour-processor particles, for contacts across processor
    boundaries) follow them and are never integrated. Global ids are unique
    across processors and stable across removal and reordering.

    Removal swaps the last owned particle into the hole (O(1)); reorder()
    applies a permutation to every field, for memory locality.

SourceFiles
    particleStore.C
\*---------------------------------------------------------------------------*/
#ifndef dem_particleStore_H
#define dem_particleStore_H

#include "vector.H"
#include "labelList.H"
#include <vector>
#include <cstdint>

namespace Foam
{
namespace dem
{

class particleStore
{
public:

    //- Global particle id type
    typedef std::int64_t idType;

private:

    std::vector<vector> x_;
    std::vector<vector> U_;
    std::vector<vector> omega_;
    std::vector<vector> f_;
    std::vector<vector> t_;
    std::vector<vector> fOld_;
    std::vector<vector> tOld_;
    std::vector<scalar> d_;
    std::vector<scalar> m_;
    std::vector<scalar> I_;
    std::vector<label> phase_;
    std::vector<idType> id_;

    //- Number of owned particles (ghosts follow)
    label nOwned_;

    //- Next global id this processor hands out
    idType nextId_;

    //- Stride between ids of different processors
    idType idStride_;

public:

    //- Construct empty; ids are proc, proc + nProcs, proc + 2 nProcs, ...
    explicit particleStore(const label proc = 0, const label nProcs = 1);

    // Access

        label size() const { return label(x_.size()); }
        label nOwned() const { return nOwned_; }

        vector* x() { return x_.data(); }
        vector* U() { return U_.data(); }
        vector* omega() { return omega_.data(); }
        vector* f() { return f_.data(); }
        vector* t() { return t_.data(); }
        //- Force and torque of the previous step (integrator)
        vector* fOld() { return fOld_.data(); }
        vector* tOld() { return tOld_.data(); }
        const vector* x() const { return x_.data(); }
        const vector* U() const { return U_.data(); }
        const vector* omega() const { return omega_.data(); }
        const vector* f() const { return f_.data(); }
        const vector* t() const { return t_.data(); }
        const scalar* d() const { return d_.data(); }
        const scalar* m() const { return m_.data(); }
        const scalar* I() const { return I_.data(); }
        const label* phase() const { return phase_.data(); }
        const idType* id() const { return id_.data(); }

        idType nextId() const { return nextId_; }

    // Edit

        //- Add an owned particle with a new global id; returns its index
        label add
        (
            const vector& x,
            const vector& U,
            const vector& omega,
            const scalar d,
            const label phase,
            const scalar density
        );

        //- Add an owned particle with a given id (restart, migration)
        label addWithId
        (
            const vector& x,
            const vector& U,
            const vector& omega,
            const scalar d,
            const label phase,
            const scalar density,
            const idType id
        );

        //- Remove owned particle i (the last owned one takes its place)
        void remove(const label i);

        //- Remove all ghosts
        void clearGhosts();

        //- Reorder: new particle k is old particle order[k] (owned only)
        void reorder(const labelList& order);

        //- Zero forces and torques
        void clearForces();

        //- Set the id counter (restart)
        void setNextId(const idType next) { nextId_ = next; }

    // Diagnostics

        scalar totalMass() const;
        scalar kineticEnergy() const;
        vector linearMomentum() const;
        //- Orbital about the origin plus spin
        vector angularMomentum() const;
};

} // End namespace dem
} // End namespace Foam

#endif
