/*---------------------------------------------------------------------------*\
Class
    Foam::dem::particleStore

Description
    Structure-of-arrays storage of the DEM particles.

    Every per-particle field is declared once (particleField: name, kind,
    units, and whether it is written, restarted, ghosted, migrated); adding,
    removing, reordering, ghost and migration buffers, the checkpoint and
    the cloud output iterate over the declarations. A new field is one
    call of addField() (e.g. by a coupling model), and it then follows the
    particles through every operation.

    Built-in fields: position x [m], velocity U [m/s], angular velocity
    omega [rad/s], force f [N], torque t [N m], the previous step's force
    and torque (integrator), diameter d [m], mass [kg] = rho pi d^3/6 and
    moment of inertia I = m d^2/10 [kg m^2] (derived from the phase density
    when a particle is added), solid phase index, global id.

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
#include "scalarList.H"
#include "mathematicalConstants.H"
#include <vector>
#include <cstdint>
#include <memory>
#include "particleField.H"
#include "memoryList.H"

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

    //- Every field, in declaration order
    std::vector<std::unique_ptr<particleFieldBase>> fields_;

    //- The built-in fields (owned by fields_)
    particleField<vector>* x_;
    particleField<vector>* U_;
    particleField<vector>* omega_;
    particleField<vector>* f_;
    particleField<vector>* t_;
    particleField<vector>* fOld_;
    particleField<vector>* tOld_;
    particleField<scalar>* d_;
    particleField<scalar>* m_;
    particleField<scalar>* I_;
    particleField<label>* phase_;
    particleField<idType>* id_;

    //- Number of owned particles (ghosts follow)
    label nOwned_;

    //- Next global id this processor hands out
    idType nextId_;

    //- Stride between ids of different processors
    idType idStride_;

    //- Counts the changes of the owned particles' set or order
    label layoutVersion_;

    //- Mass rho pi d^3/6 and inertia m d^2/10 of particle i from its d
    void setMassAndInertia(const label i, const scalar density)
    {
        const scalar d = d_->values()[i];
        const scalar m = massOf(density, d);
        m_->values()[i] = m;
        I_->values()[i] = 0.1*m*d*d;
    }

public:

    //- Mass of a sphere [kg], as every particle's mass is computed
    static scalar massOf(const scalar density, const scalar d)
    {
        return density*constant::mathematical::pi*d*d*d/6.0;
    }

    //- Construct empty; ids are proc, proc + nProcs, proc + 2 nProcs, ...
    explicit particleStore(const label proc = 0, const label nProcs = 1);

    particleStore(const particleStore&) = delete;
    void operator=(const particleStore&) = delete;
    particleStore(particleStore&&) = default;

    // Fields

        //- Declare a field (FatalError if the name is taken); existing
        //- particles get the default value. Returns the field
        template<class Type>
        particleField<Type>& addField
        (
            const std::string& name,
            const std::string& units,
            const unsigned flags,
            const double defaultValue = 0
        );

        //- Declare a field like another store's (same declaration)
        particleFieldBase& addField(const fieldInfo& info);

        //- The field of this name, or nullptr
        particleFieldBase* findField(const std::string& name);
        const particleFieldBase* findField(const std::string& name) const;

        //- The field of this name and type (FatalError if absent)
        template<class Type>
        particleField<Type>& field(const std::string& name);

        //- Every field, in declaration order
        const std::vector<std::unique_ptr<particleFieldBase>>& fields() const
        {
            return fields_;
        }

        //- The fields that have all of the flags, in declaration order
        std::vector<const particleFieldBase*> fields(const unsigned flags) const;

    // Access

        label size() const { return label(x_->size()); }
        label nOwned() const { return nOwned_; }

        vector* x() { return x_->data(); }
        vector* U() { return U_->data(); }
        vector* omega() { return omega_->data(); }
        vector* f() { return f_->data(); }
        vector* t() { return t_->data(); }
        //- Force and torque of the previous step (integrator)
        vector* fOld() { return fOld_->data(); }
        vector* tOld() { return tOld_->data(); }
        const vector* x() const { return x_->data(); }
        const vector* U() const { return U_->data(); }
        const vector* omega() const { return omega_->data(); }
        const vector* f() const { return f_->data(); }
        const vector* t() const { return t_->data(); }
        const scalar* d() const { return d_->data(); }
        const scalar* m() const { return m_->data(); }
        const scalar* I() const { return I_->data(); }
        const label* phase() const { return phase_->data(); }
        const idType* id() const { return id_->data(); }

        idType nextId() const { return nextId_; }

        //- A number that changes whenever an owned particle is added,
        //- removed or moved to another index (add, remove, reorder,
        //- resizeOwned, addFrom, unpackOwned): data indexed by particle
        //- and kept from an earlier version may be stale
        label layoutVersion() const { return layoutVersion_; }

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

        //- Room for n particles in every field (no reallocation while
        //- adding up to n)
        void reserve(const label n);

        //- Resize to n owned particles, no ghosts (new ones get the
        //- fields' defaults; a reader then sets the fields)
        void resizeOwned(const label n);

        //- Derive mass and inertia from d and the phase densities
        void setMassAndInertia(const scalarUList& densityOfPhase);

        //- Append particle i of another store: the fields both declare
        //- (same name and kind) are copied, the others get their defaults
        label addFrom(const particleStore& src, const label i);

    // Buffers (ghosts, migration)

        //- Bytes per particle of the fields with all of the flags
        size_t packedSize(const unsigned flags) const;

        //- Append particle i's fields with all of the flags to buf
        void pack(const label i, const unsigned flags, std::vector<char>& buf) const;

        //- Append an owned particle from a buffer packed with the migrate
        //- flag (fields without it get their defaults); pos is advanced.
        //- Returns its index
        label unpackOwned(const char*& pos);

        //- Append a ghost from a buffer packed with the ghost flag
        label unpackGhost(const char*& pos);

        //- Overwrite ghost i's ghost fields from a buffer (every step)
        void unpackInto(const label i, const unsigned flags, const char*& pos);

    // Diagnostics

        //- Bytes of each field ("store.<name>"), appended to m
        void memoryUsage(memoryList& m) const;

        scalar totalMass() const;
        scalar kineticEnergy() const;
        vector linearMomentum() const;
        //- Orbital about the origin plus spin
        vector angularMomentum() const;
};

} // End namespace dem
} // End namespace Foam

#include "particleStoreTemplates.C"

#endif
