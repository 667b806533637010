#include "voidFractionModel.H"

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}


namespace
{

//- out[k] = sum_i w_ik q_i / V_k over the CSR weights
template<class Type>
void spreadCSR
(
    const Foam::labelList& offsets,
    const Foam::UList<Foam::label>& cells,
    const Foam::UList<Foam::scalar>& weights,
    const Type* q,
    Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>& out
)
{
    using namespace Foam;
    Field<Type>& f = out.primitiveFieldRef();
    f = Zero;
    const label n = offsets.size() - 1;
    for (label i = 0; i < n; ++i)
    {
        for (label k = offsets[i]; k < offsets[i+1]; ++k)
        {
            f[cells[k]] += weights[k]*q[i];
        }
    }
    f /= out.mesh().V().field();
    out.correctBoundaryConditions();
}

} // End anonymous namespace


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
    nOutside_ = 0;

    offsets_[0] = 0;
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
            addParticle(x[i], d[i], cell[i]);

            // Normalise: the particle's weights sum to 1
            scalar sum = 0;
            for (label k = offsets_[i]; k < weights_.size(); ++k)
            {
                sum += weights_[k];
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
        }
        offsets_[i+1] = cells_.size();
    }
    endWeights();

    return nOutside_;
}


void Foam::voidFractionModel::alphaP(volScalarField& alphaP) const
{
    spreadCSR(offsets_, cells_, weights_, volumes_.cdata(), alphaP);
}


void Foam::voidFractionModel::spread
(
    const scalar* perParticle,
    volScalarField& perVolume
) const
{
    spreadCSR(offsets_, cells_, weights_, perParticle, perVolume);
}


void Foam::voidFractionModel::spread
(
    const vector* perParticle,
    volVectorField& perVolume
) const
{
    spreadCSR(offsets_, cells_, weights_, perParticle, perVolume);
}


// ************************************************************************* //
