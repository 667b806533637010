#include "voidFractionModel.H"
#include "byteExchange.H"

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::voidFractionModel::voidFractionModel
(
    const fvMesh& mesh,
    const particleLocator& locator
)
:
    mesh_(mesh),
    locator_(locator),
    offsets_(1, Zero),
    nOutside_(0)
{
    if (&locator.mesh() != static_cast<const polyMesh*>(&mesh))
    {
        FatalErrorInFunction
            << "the particle locator is for another mesh" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::label* Foam::voidFractionModel::cells(const dem::particleStore& p)
{
    const dem::particleFieldBase* f = p.findField("cell");
    if
    (
        !f
     || f->info().kind != dem::fieldKind::labelKind
     || label(f->size()) < p.nOwned()
    )
    {
        FatalErrorInFunction
            << "no particle field \"cell\": locate the particles"
               " (particleLocator::locate) first" << exit(FatalError);
    }
    return static_cast<const dem::particleField<label>*>(f)->data();
}


Foam::label Foam::voidFractionModel::weights(const dem::particleStore& p)
{
    const label n = p.nOwned();
    const label* cell = cells(p);
    const vector* x = p.x();
    const scalar* d = p.d();

    offsets_.setSize(n + 1);
    volumes_.setSize(n);
    cells_.clear();
    weights_.clear();
    remoteOf_.clear();
    remoteX_.clear();
    remoteW_.clear();
    nOutside_ = 0;

    offsets_[0] = 0;
    store_ = &p;
    beginWeights();
    for (label i = 0; i < n; ++i)
    {
        volumes_[i] = constant::mathematical::pi/6*pow3(d[i]);
        if (cell[i] < 0)
        {
            ++nOutside_;
            volumes_[i] = 0;
        }
        else
        {
            const label r0 = remoteW_.size();
            particle_ = i;
            addParticle(x[i], d[i], cell[i]);

            // Normalise: the particle's weights (here and on other
            // processors) sum to 1
            scalar sum = 0;
            for (label k = offsets_[i]; k < weights_.size(); ++k)
            {
                sum += weights_[k];
            }
            for (label k = r0; k < remoteW_.size(); ++k)
            {
                sum += remoteW_[k];
            }
            if (!(sum > 0))
            {
                FatalErrorInFunction
                    << "no positive weight for the particle at " << x[i]
                    << " in cell " << cell[i] << exit(FatalError);
            }
            for (label k = offsets_[i]; k < weights_.size(); ++k)
            {
                weights_[k] /= sum;
            }
            for (label k = r0; k < remoteW_.size(); ++k)
            {
                remoteW_[k] /= sum;
            }
        }
        offsets_[i+1] = cells_.size();
    }
    endWeights();
    if (Pstream::parRun())
    {
        resolveRemote();
    }

    return nOutside_;
}


void Foam::voidFractionModel::resolveRemote()
{
    using namespace dem;
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    std::vector<char> mine;
    for (const point& x : remoteX_) byteExchange::append(mine, x);
    const std::vector<std::vector<char>> all(byteExchange::allGather(mine));

    // Claim the others' points in this mesh: the lowest processor wins
    labelList offset(nProcs + 1, 0);
    for (label q = 0; q < nProcs; ++q)
    {
        offset[q + 1] = offset[q] + label(all[q].size()/sizeof(point));
    }
    labelList claim(offset[nProcs], nProcs);
    labelList found(offset[nProcs], -1);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me) continue;
        const char* pos = all[q].data();
        for (label k = offset[q]; k < offset[q + 1]; ++k)
        {
            found[k] = locator_.findCell(byteExchange::take<point>(pos));
            if (found[k] >= 0) claim[k] = me;
        }
    }
    Pstream::listCombineGather(claim, minEqOp<label>());
    Pstream::listCombineScatter(claim);

    recvCells_.setSize(nProcs);
    sendTo_.setSize(nProcs);
    for (label q = 0; q < nProcs; ++q)
    {
        recvCells_[q].clear();
        sendTo_[q].clear();
        for (label k = offset[q]; k < offset[q + 1]; ++k)
        {
            if (q != me && claim[k] == me) recvCells_[q].append(found[k]);
        }
    }
    forAll(remoteX_, k)
    {
        const label q = claim[offset[me] + k];
        if (q < nProcs)
        {
            sendTo_[q].append(k);
        }
        else
        {
            // In no processor's mesh: back to the particle's own cell
            weights_[offsets_[remoteOf_[k]]] += remoteW_[k];
        }
    }
    remoteX_.clear();
}


template<class Type>
void Foam::voidFractionModel::spreadRemote(const Type* q, Field<Type>& f) const
{
    using namespace dem;
    const label nProcs = Pstream::nProcs();
    std::vector<std::vector<char>> out(nProcs);
    for (label p = 0; p < nProcs; ++p)
    {
        for (const label k : sendTo_[p])
        {
            byteExchange::append(out[p], Type(remoteW_[k]*q[remoteOf_[k]]));
        }
    }
    const std::vector<std::vector<char>> in(byteExchange::exchange(out));
    for (label p = 0; p < nProcs; ++p)
    {
        if (p == Pstream::myProcNo()) continue;
        const char* pos = in[p].data();
        for (const label c : recvCells_[p])
        {
            f[c] += byteExchange::take<Type>(pos);
        }
    }
}


template<class Type>
void Foam::voidFractionModel::spreadAll
(
    const Type* q,
    GeometricField<Type, fvPatchField, volMesh>& out
) const
{
    // out[k] = sum_i w_ik q_i / V_k over the CSR weights (and the shares
    // of particles of other processors)
    Field<Type>& f = out.primitiveFieldRef();
    f = Zero;
    const label n = offsets_.size() - 1;
    for (label i = 0; i < n; ++i)
    {
        for (label k = offsets_[i]; k < offsets_[i+1]; ++k)
        {
            f[cells_[k]] += weights_[k]*q[i];
        }
    }
    if (Pstream::parRun())
    {
        spreadRemote(q, f);
    }
    f /= out.mesh().V().field();
    out.correctBoundaryConditions();
}


void Foam::voidFractionModel::alphaP(volScalarField& alphaP) const
{
    spreadAll(volumes_.cdata(), alphaP);
}


void Foam::voidFractionModel::spread
(
    const scalar* perParticle,
    volScalarField& perVolume
) const
{
    spreadAll(perParticle, perVolume);
}


void Foam::voidFractionModel::spread
(
    const vector* perParticle,
    volVectorField& perVolume
) const
{
    spreadAll(perParticle, perVolume);
}



void Foam::voidFractionModel::spread
(
    const vector* qv,
    volVectorField& outV,
    const scalar* qs,
    volScalarField& outS
) const
{
    vectorField& fv = outV.primitiveFieldRef();
    scalarField& fs = outS.primitiveFieldRef();
    fv = Zero;
    fs = Zero;
    const label n = offsets_.size() - 1;
    for (label i = 0; i < n; ++i)
    {
        for (label k = offsets_[i]; k < offsets_[i+1]; ++k)
        {
            const label c = cells_[k];
            fv[c] += weights_[k]*qv[i];
            fs[c] += weights_[k]*qs[i];
        }
    }
    if (Pstream::parRun())
    {
        spreadRemote(qv, fv);
        spreadRemote(qs, fs);
    }
    fv /= outV.mesh().V().field();
    fs /= outS.mesh().V().field();
    outV.correctBoundaryConditions();
    outS.correctBoundaryConditions();
}


// ************************************************************************* //
