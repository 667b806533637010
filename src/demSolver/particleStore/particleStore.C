#include "particleStore.H"
#include "mathematicalConstants.H"
#include "error.H"

Foam::dem::particleStore::particleStore(const label proc, const label nProcs)
:
    nOwned_(0),
    nextId_(proc),
    idStride_(nProcs),
    layoutVersion_(0)
{
    using namespace fieldFlag;
    const unsigned state = restart | ghost | migrate;
    x_ = &addField<vector>("x", "m", state | refresh);
    U_ = &addField<vector>("U", "m/s", output | state | refresh);
    omega_ = &addField<vector>("omega", "rad/s", output | state | refresh);
    // The force and torque of the last step start the next one
    f_ = &addField<vector>("f", "N", restart | migrate);
    t_ = &addField<vector>("t", "N m", restart | migrate);
    // Migrated: a particle may move between drift and kick
    fOld_ = &addField<vector>("fOld", "N", migrate);
    tOld_ = &addField<vector>("tOld", "N m", migrate);
    d_ = &addField<scalar>("d", "m", output | state);
    m_ = &addField<scalar>("mass", "kg", output | ghost | migrate);
    I_ = &addField<scalar>("I", "kg m^2", ghost | migrate);
    phase_ = &addField<label>("phase", "", output | state);
    id_ = &addField<idType>("id", "", output | state, -1);
}


Foam::dem::particleFieldBase& Foam::dem::particleStore::addField
(
    const fieldInfo& info
)
{
    switch (info.kind)
    {
        case fieldKind::scalarKind:
            return addField<scalar>(info.name, info.units, info.flags, info.defaultValue);
        case fieldKind::vectorKind:
            return addField<vector>(info.name, info.units, info.flags, info.defaultValue);
        case fieldKind::labelKind:
            return addField<label>(info.name, info.units, info.flags, info.defaultValue);
        default:
            return addField<idType>(info.name, info.units, info.flags, info.defaultValue);
    }
}


Foam::dem::particleFieldBase* Foam::dem::particleStore::findField
(
    const std::string& name
)
{
    for (const auto& f : fields_)
    {
        if (f->name() == name) return f.get();
    }
    return nullptr;
}


const Foam::dem::particleFieldBase* Foam::dem::particleStore::findField
(
    const std::string& name
) const
{
    return const_cast<particleStore*>(this)->findField(name);
}


std::vector<const Foam::dem::particleFieldBase*>
Foam::dem::particleStore::fields(const unsigned flags) const
{
    std::vector<const particleFieldBase*> out;
    for (const auto& f : fields_)
    {
        if (f->info().has(flags)) out.push_back(f.get());
    }
    return out;
}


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
    for (const auto& f : fields_) f->pushDefault();
    const label i = nOwned_++;
    ++layoutVersion_;
    x_->values()[i] = x;
    U_->values()[i] = U;
    omega_->values()[i] = omega;
    d_->values()[i] = d;
    setMassAndInertia(i, density);
    phase_->values()[i] = phase;
    id_->values()[i] = id;
    if (id >= nextId_)
    {
        nextId_ = id + idStride_;
    }
    return i;
}


void Foam::dem::particleStore::remove(const label i)
{
    const label last = nOwned_ - 1;
    if (i < 0 || i > last || size() != nOwned_)
    {
        FatalErrorInFunction
            << "Bad index " << i << " or ghosts present" << abort(FatalError);
    }
    for (const auto& f : fields_)
    {
        f->copy(i, last);
        f->popBack();
    }
    --nOwned_;
    ++layoutVersion_;
}


void Foam::dem::particleStore::clearGhosts()
{
    for (const auto& f : fields_) f->resize(nOwned_);
}


void Foam::dem::particleStore::reorder(const labelList& order)
{
    if (order.size() != nOwned_ || size() != nOwned_)
    {
        FatalErrorInFunction
            << "Order of size " << order.size() << " for " << nOwned_
            << " owned particles" << abort(FatalError);
    }
    for (const auto& f : fields_) f->permute(order);
    ++layoutVersion_;
}


void Foam::dem::particleStore::clearForces()
{
    std::fill(f_->values().begin(), f_->values().end(), vector::zero);
    std::fill(t_->values().begin(), t_->values().end(), vector::zero);
}


void Foam::dem::particleStore::reserve(const label n)
{
    for (const auto& f : fields_) f->reserve(n);
}


void Foam::dem::particleStore::memoryUsage(memoryList& m) const
{
    for (const auto& f : fields_)
    {
        m.push_back({"store." + f->name(), f->capacity()*f->elementSize()});
    }
}


void Foam::dem::particleStore::resizeOwned(const label n)
{
    nOwned_ = n;
    ++layoutVersion_;
    for (const auto& f : fields_) f->resize(n);
}


void Foam::dem::particleStore::setMassAndInertia
(
    const scalarUList& densityOfPhase
)
{
    for (label i = 0; i < size(); ++i)
    {
        setMassAndInertia(i, densityOfPhase[phase_->values()[i]]);
    }
}


Foam::label Foam::dem::particleStore::addFrom
(
    const particleStore& src,
    const label i
)
{
    if (size() != nOwned_)
    {
        FatalErrorInFunction
            << "Cannot add owned particles while ghosts are present"
            << abort(FatalError);
    }
    for (const auto& f : fields_) f->pushDefault();
    const label k = nOwned_++;
    ++layoutVersion_;
    for (const auto& f : fields_)
    {
        const particleFieldBase* s = src.findField(f->name());
        if (s && s->info().kind == f->info().kind)
        {
            f->copyElement(k, *s, i);
        }
    }
    if (id_->values()[k] >= nextId_)
    {
        nextId_ = id_->values()[k] + idStride_;
    }
    return k;
}


size_t Foam::dem::particleStore::packedSize(const unsigned flags) const
{
    size_t s = 0;
    for (const auto& f : fields_)
    {
        if (f->info().has(flags)) s += f->elementSize();
    }
    return s;
}


void Foam::dem::particleStore::pack
(
    const label i,
    const unsigned flags,
    std::vector<char>& buf
) const
{
    for (const auto& f : fields_)
    {
        if (f->info().has(flags)) f->pack(i, buf);
    }
}


void Foam::dem::particleStore::unpackInto
(
    const label i,
    const unsigned flags,
    const char*& pos
)
{
    for (const auto& f : fields_)
    {
        if (f->info().has(flags)) f->unpack(i, pos);
    }
}


Foam::label Foam::dem::particleStore::unpackOwned(const char*& pos)
{
    if (size() != nOwned_)
    {
        FatalErrorInFunction
            << "Cannot add owned particles while ghosts are present"
            << abort(FatalError);
    }
    for (const auto& f : fields_) f->pushDefault();
    const label i = nOwned_++;
    ++layoutVersion_;
    unpackInto(i, fieldFlag::migrate, pos);
    return i;
}


Foam::label Foam::dem::particleStore::unpackGhost(const char*& pos)
{
    for (const auto& f : fields_) f->pushDefault();
    const label i = size() - 1;
    unpackInto(i, fieldFlag::ghost, pos);
    return i;
}


Foam::scalar Foam::dem::particleStore::totalMass() const
{
    scalar s = 0;
    for (label i = 0; i < nOwned_; ++i) s += m()[i];
    return s;
}


Foam::scalar Foam::dem::particleStore::kineticEnergy() const
{
    scalar e = 0;
    for (label i = 0; i < nOwned_; ++i)
    {
        e += 0.5*(m()[i]*magSqr(U()[i]) + I()[i]*magSqr(omega()[i]));
    }
    return e;
}


Foam::vector Foam::dem::particleStore::linearMomentum() const
{
    vector p(Zero);
    for (label i = 0; i < nOwned_; ++i) p += m()[i]*U()[i];
    return p;
}


Foam::vector Foam::dem::particleStore::angularMomentum() const
{
    vector L(Zero);
    for (label i = 0; i < nOwned_; ++i)
    {
        L += m()[i]*(x()[i] ^ U()[i]) + I()[i]*omega()[i];
    }
    return L;
}
