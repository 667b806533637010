/*---------------------------------------------------------------------------*\
Class
    Foam::voidFractionModel

Description
    Particle -> mesh mapping of the CFD-DEM coupling: the solid volume
    fraction of every cell and the spreading of per-particle quantities
    (forces, implicit coefficients) onto the cells, both with the same
    weights, so that the momentum given to the gas is distributed as the
    solid volume is (as CFDEM and Lethe do).

    For each owned particle i inside the mesh (particle field "cell" >= 0,
    set by particleLocator::locate) a model gives weights w_ik >= 0 over a
    few cells k, normalised here so that sum_k w_ik = 1 to round-off. Then

    \f[
        \alpha_{p,k} = \frac{1}{V_k}\sum_i w_{ik} V_{p,i}, \qquad
        q_k = \frac{1}{V_k}\sum_i w_{ik} Q_i
    \f]

    with \f$V_{p,i} = \pi d_i^3/6\f$ and \f$Q_i\f$ any per-particle
    quantity, so \f$\sum_k \alpha_{p,k} V_k = \sum_i V_{p,i}\f$ and
    \f$\sum_k q_k V_k = \sum_i Q_i\f$ exactly (to round-off). The gas
    fraction is 1 - alphaP; clipping it is the caller's (counted) job.
    Particles outside the mesh (cell -1) contribute nothing and are
    counted (the return value of weights()).

    weights() is called once per fluid step, after locating; alphaP() and
    spread() may then be called any number of times (the particle order
    must not change in between).

    Parallel: a model may give a share of a particle at a point outside
    this processor's mesh (appendRemote, used by divided for its satellite
    points): weights() finds the processor and cell holding every such
    point (collective), and alphaP() and spread() send the shares there,
    so the fields equal the serial ones to round-off whatever the
    decomposition (tests/parallel/voidFraction). A point in no processor's
    mesh gives its share back to the particle's cell. The kernel model's
    cells are this processor's (a kernel across a processor boundary is
    cut there and renormalised, as at a wall).

    Available models: centre, divided, kernel (see their headers).

Usage
    Sub-dictionary voidFraction of the coupling dictionary:
    \table
        Property | Description                          | Required | Default
        type     | centre, divided or kernel            | yes      |
    \endtable
    plus the model's entries (kernel: bandwidth or bandwidthLength,
    cutoff; centre and divided have none).

    \verbatim
    voidFraction
    {
        type    divided;
    }
    \endverbatim

    In code:
    \verbatim
        autoPtr<voidFractionModel> vf =
            voidFractionModel::New(dict.subDict("voidFraction"), mesh, locator);
        locator.locate(store);
        const label nOut = vf->weights(store);
        vf->alphaP(alphaP);             // solid volume fraction
        vf->spread(force, fPerVolume);  // N -> N/m^3
    \endverbatim

SourceFiles
    voidFractionModel.C
    voidFractionModelNew.C
\*---------------------------------------------------------------------------*/
#ifndef voidFractionModel_H
#define voidFractionModel_H

#include "particleLocator.H"
#include "fvMesh.H"
#include "volFields.H"
#include "DynamicList.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class voidFractionModel
{
protected:

    // Protected Data

        const fvMesh& mesh_;
        const particleLocator& locator_;

        //- Weights of particle i: entries offsets_[i] to offsets_[i+1]
        labelList offsets_;
        DynamicList<label> cells_;
        DynamicList<scalar> weights_;

        //- Particle volumes pi d^3/6 of the last weights()
        scalarList volumes_;

        //- Owned particles outside the mesh at the last weights()
        label nOutside_;


    // Protected Member Functions

        //- Append the (unnormalised) weights of one particle: centre x,
        //- diameter d, in cell celli (>= 0), with append()
        virtual void addParticle
        (
            const point& x,
            const scalar d,
            const label celli
        ) = 0;

        //- The store of the current weights() call
        const dem::particleStore& store() const { return *store_; }

        //- The index of the particle addParticle() is called for
        label currentParticle() const { return particle_; }

        //- Called by weights() before the first and after the last particle
        virtual void beginWeights() {}
        virtual void endWeights() {}

        //- Append a weight w of cell celli to the current particle
        void append(const label celli, const scalar w)
        {
            cells_.append(celli);
            weights_.append(w);
        }

        //- In a parallel run, append a weight w at a point x outside this
        //- processor's mesh to the current particle: it goes to the cell of
        //- the processor that holds x, or back to the particle's own cell
        //- (its first entry) if no processor does (x beyond a wall)
        void appendRemote(const point& x, const scalar w)
        {
            remoteOf_.append(particle_);
            remoteX_.append(x);
            remoteW_.append(w);
        }

private:

    // Shares on other processors (parallel)

        //- The store and the particle weights() is at
        const dem::particleStore* store_ = nullptr;
        label particle_ = 0;
        //- Particle, point and weight of each share on another processor
        DynamicList<label> remoteOf_;
        DynamicList<point> remoteX_;
        DynamicList<scalar> remoteW_;
        //- The shares sent to each processor, in order
        List<DynamicList<label>> sendTo_;
        //- The cells here of the shares each processor sends, in its order
        List<DynamicList<label>> recvCells_;

        //- Find the processor and cell of every share (collective)
        void resolveRemote();

        //- Add the shares of q on other processors, and those of the other
        //- processors' particles here, to f (collective)
        template<class Type>
        void spreadRemote(const Type* q, Field<Type>& f) const;

        template<class Type>
        void spreadAll
        (
            const Type* q,
            GeometricField<Type, fvPatchField, volMesh>& out
        ) const;

public:

    //- Runtime type information
    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidFractionModel,
        dictionary,
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const particleLocator& locator
        ),
        (dict, mesh, locator)
    );


    // Constructors

        voidFractionModel(const fvMesh& mesh, const particleLocator& locator);

        //- No copy construct
        voidFractionModel(const voidFractionModel&) = delete;

        //- No copy assignment
        void operator=(const voidFractionModel&) = delete;


    //- Select by the entry type of dict (the voidFraction dictionary)
    static autoPtr<voidFractionModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const particleLocator& locator
    );

    virtual ~voidFractionModel() = default;


    // Member Functions

        //- The particle field "cell" of a store (FatalError if absent:
        //- locate first)
        static const label* cells(const dem::particleStore& p);

        //- Compute the weights of the owned particles (their cells from the
        //- field "cell"). Returns the number outside the mesh
        label weights(const dem::particleStore& p);

        //- Solid volume fraction per cell (internal field; boundary values
        //- by correctBoundaryConditions)
        void alphaP(volScalarField& alphaP) const;

        //- Spread a per-particle quantity (one value per owned particle)
        //- to a field per unit volume; the field's dimensions are the
        //- caller's (quantity/m^3)
        void spread(const scalar* perParticle, volScalarField& perVolume) const;
        void spread(const vector* perParticle, volVectorField& perVolume) const;

        //- Both in one pass over the weights (the same values as two
        //- spread() calls)
        void spread
        (
            const vector* vectorPerParticle,
            volVectorField& vectorPerVolume,
            const scalar* scalarPerParticle,
            volScalarField& scalarPerVolume
        ) const;

        //- Owned particles outside the mesh at the last weights()
        label nOutside() const { return nOutside_; }

        //- Number of particles of the last weights()
        label size() const { return offsets_.size() - 1; }

        //- Number of (cell, weight) entries of all particles
        label nEntries() const { return cells_.size(); }

        //- Cells and normalised weights of particle i (last weights())
        SubList<label> particleCells(const label i) const
        {
            return SubList<label>(cells_, offsets_[i+1] - offsets_[i], offsets_[i]);
        }
        SubList<scalar> particleWeights(const label i) const
        {
            return SubList<scalar>(weights_, offsets_[i+1] - offsets_[i], offsets_[i]);
        }
};

} // End namespace Foam

#endif
