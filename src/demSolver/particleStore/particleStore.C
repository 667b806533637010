#include "particleStore.H"
#include "mathematicalConstants.H"
#include "error.H"

Foam::dem::particleStore::particleStore(const label proc, const label nProcs)
:
    nOwned_(0),
    nextId_(proc),
    idStride_(nProcs)
{}


Foam::label Foam::dem::particleStore::add
(
    const vector& x,
    const vector& U,
    const vector& omega,
    const scalar d,
    const label phase,
    const scalar density
)
{
    // addWithId advances nextId_
    return addWithId(x, U, omega, d, phase, density, nextId_);
}


Foam::label Foam::dem::particleStore::addWithId
(
    const vector& x,
    const vector& U,
    const vector& omega,
    const scalar d,
    const label phase,
    const scalar density,
    const idType id
)
{
    if (size() != nOwned_)
    {
        FatalErrorInFunction
            << "Cannot add owned particles while ghosts are present"
            << abort(FatalError);
    }
    const scalar m = density*constant::mathematical::pi*d*d*d/6.0;
    x_.push_back(x);
    U_.push_back(U);
    omega_.push_back(omega);
    f_.push_back(Zero);
    t_.push_back(Zero);
    fOld_.push_back(Zero);
    tOld_.push_back(Zero);
    d_.push_back(d);
    m_.push_back(m);
    I_.push_back(0.1*m*d*d);
    phase_.push_back(phase);
    id_.push_back(id);
    if (id >= nextId_)
    {
        nextId_ = id + idStride_;
    }
    return nOwned_++;
}


void Foam::dem::particleStore::remove(const label i)
{
    const label last = nOwned_ - 1;
    if (i < 0 || i > last || size() != nOwned_)
    {
        FatalErrorInFunction
            << "Bad index " << i << " or ghosts present" << abort(FatalError);
    }
    x_[i] = x_[last]; U_[i] = U_[last]; omega_[i] = omega_[last];
    f_[i] = f_[last]; t_[i] = t_[last]; d_[i] = d_[last]; m_[i] = m_[last];
    fOld_[i] = fOld_[last]; tOld_[i] = tOld_[last];
    I_[i] = I_[last]; phase_[i] = phase_[last]; id_[i] = id_[last];
    x_.pop_back(); U_.pop_back(); omega_.pop_back(); f_.pop_back();
    t_.pop_back(); d_.pop_back(); m_.pop_back(); I_.pop_back();
    fOld_.pop_back(); tOld_.pop_back();
    phase_.pop_back(); id_.pop_back();
    --nOwned_;
}


void Foam::dem::particleStore::clearGhosts()
{
    x_.resize(nOwned_); U_.resize(nOwned_); omega_.resize(nOwned_);
    f_.resize(nOwned_); t_.resize(nOwned_); d_.resize(nOwned_);
    fOld_.resize(nOwned_); tOld_.resize(nOwned_);
    m_.resize(nOwned_); I_.resize(nOwned_); phase_.resize(nOwned_);
    id_.resize(nOwned_);
}


namespace
{
template<class T>
void permute(std::vector<T>& a, const Foam::labelList& order)
{
    std::vector<T> b(a.size());
    for (Foam::label k = 0; k < order.size(); ++k)
    {
        b[k] = a[order[k]];
    }
    a.swap(b);
}
}


void Foam::dem::particleStore::reorder(const labelList& order)
{
    if (order.size() != nOwned_ || size() != nOwned_)
    {
        FatalErrorInFunction
            << "Order of size " << order.size() << " for " << nOwned_
            << " owned particles" << abort(FatalError);
    }
    permute(x_, order); permute(U_, order); permute(omega_, order);
    permute(f_, order); permute(t_, order); permute(d_, order);
    permute(fOld_, order); permute(tOld_, order);
    permute(m_, order); permute(I_, order); permute(phase_, order);
    permute(id_, order);
}


void Foam::dem::particleStore::clearForces()
{
    std::fill(f_.begin(), f_.end(), vector::zero);
    std::fill(t_.begin(), t_.end(), vector::zero);
}


Foam::scalar Foam::dem::particleStore::totalMass() const
{
    scalar s = 0;
    for (label i = 0; i < nOwned_; ++i) s += m_[i];
    return s;
}


Foam::scalar Foam::dem::particleStore::kineticEnergy() const
{
    scalar e = 0;
    for (label i = 0; i < nOwned_; ++i)
    {
        e += 0.5*(m_[i]*magSqr(U_[i]) + I_[i]*magSqr(omega_[i]));
    }
    return e;
}


Foam::vector Foam::dem::particleStore::linearMomentum() const
{
    vector p(Zero);
    for (label i = 0; i < nOwned_; ++i) p += m_[i]*U_[i];
    return p;
}


Foam::vector Foam::dem::particleStore::angularMomentum() const
{
    vector L(Zero);
    for (label i = 0; i < nOwned_; ++i)
    {
        L += m_[i]*(x_[i] ^ U_[i]) + I_[i]*omega_[i];
    }
    return L;
}
