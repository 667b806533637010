#include "demCloud.H"
#include "demDictRead.H"
#include "mathematicalConstants.H"
#include "psdModel.H"
#include "PstreamReduceOps.H"
#include <chrono>

Foam::dem::demCloud::demCloud
(
    const dictionary& dict,
    const vector& g,
    const fileName& surfaceDir
)
:
    dict_(dict),
    g_(g),
    law_(contactLaw::New(dict)),
    rolling_(rollingModel::New(dict)),
    materials_(dict, law_()),
    particles_(),
    walls_(),
    search_(0),
    dt_(0),
    dtLimit_(0),
    givenDt_(readScalarInRangeOrDefault(dict, "timeStep", 0, 0, 1, true)),
    collisionTimeRatio_
    (
        readScalarInRangeOrDefault(dict, "collisionTimeRatio", 50, 1, 1e4)
    ),
    skinGiven_(dict.found("skin")),
    reorderInterval_(dict.getOrDefault<label>("reorderInterval", 20)),
    time_(0),
    step_(0),
    initialised_(false),
    listValid_(false),
    displacementBound_(0),
    maxOverlapRatio_(0),
    elasticEnergy_(0),
    trackEnergy_(false),
    Su_(nullptr),
    Sp_(nullptr),
    Uhalf_(nullptr),
    impulse_(nullptr),
    SpTime_(nullptr),
    buildOffset_(0)
{
    if (skinGiven_)
    {
        search_.setSkin(readScalarInRange(dict, "skin", 0, 1, true));
    }
    if (reorderInterval_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "reorderInterval must be >= 0" << exit(FatalIOError);
    }
    phaseMinD_.assign(materials_.nPhases(), GREAT);
    for (label ph = 0; ph < materials_.nPhases(); ++ph)
    {
        const dictionary& pd = materials_.materialDict(ph);
        if (pd.found("sizeDistribution"))
        {
            phaseMinD_[ph] =
                psdModel::New(pd.subDict("sizeDistribution"))->minDiameter();
        }
    }
    readWalls(surfaceDir);
    readForces();
}


void Foam::dem::demCloud::readForces()
{
    if (!dict_.found("particleForces")) return;
    const dictionary& fd = dict_.subDict("particleForces");
    for (const entry& e : fd)
    {
        addForce(particleForce::New(e.keyword(), e.isDict() ? e.dict() : fd, g_));
    }
}


void Foam::dem::demCloud::addForce(autoPtr<particleForce>&& f)
{
    for (const particleForce& other : forces_)
    {
        if (other.name() == f->name())
        {
            FatalErrorInFunction
                << "Particle force " << f->name() << " is added twice"
                << exit(FatalError);
        }
    }
    if (!Su_)
    {
        using namespace fieldFlag;
        // Saved: the next step starts from them (exact restart)
        Su_ = &particles_.addField<vector>("forceSu", "N", restart | migrate);
        Sp_ = &particles_.addField<scalar>("forceSp", "kg/s", restart | migrate);
        impulse_ =
            &particles_.addField<vector>("forceImpulse", "N s", restart | migrate);
        SpTime_ = &particles_.addField<scalar>("forceSpTime", "kg", restart | migrate);
        Uhalf_ = &particles_.addField<vector>("Uhalf", "m/s", migrate);
    }
    forces_.append(f.ptr());
    listValid_ = false;
    sumsValid_ = false;
}


void Foam::dem::demCloud::resetForceImpulse()
{
    if (impulse_)
    {
        std::fill(impulse_->values().begin(), impulse_->values().end(), vector::zero);
        std::fill(SpTime_->values().begin(), SpTime_->values().end(), scalar(0));
    }
}


void Foam::dem::demCloud::computeParticleForces()
{
    if (forces_.empty()) return;
    bool keep = sumsValid_ && particles_.layoutVersion() == sumLayout_;
    sumStates_.resize(forces_.size(), -1);
    forAll(forces_, k)
    {
        const label state = forces_[k].frozenState();
        keep = keep && state >= 0 && state == sumStates_[k];
        sumStates_[k] = state;
    }
    if (keep) return;
    std::fill(Su_->values().begin(), Su_->values().end(), vector::zero);
    std::fill(Sp_->values().begin(), Sp_->values().end(), scalar(0));
    for (const particleForce& f : forces_)
    {
        f.addCoupled(particles_, Su_->data(), Sp_->data());
    }
    sumsValid_ = true;
    sumLayout_ = particles_.layoutVersion();
}


void Foam::dem::demCloud::readWalls(const fileName& surfaceDir)
{
    if (!dict_.found("walls")) return;
    const dictionary& wd = dict_.subDict("walls");
    for (const entry& e : wd)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wd)
                << "Wall '" << e.keyword() << "' is not a dictionary"
                << exit(FatalIOError);
        }
        walls_.append(wall::New(e.keyword(), e.dict(), surfaceDir, materials_));
    }
}


Foam::scalar Foam::dem::demCloud::collisionTime() const
{
    const label nPh = materials_.nPhases();
    std::vector<scalar> dMin(phaseMinD_);
    const particleStore& p = particles_;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        dMin[p.phase()[i]] = min(dMin[p.phase()[i]], p.d()[i]);
    }
    if (Pstream::parRun())
    {
        for (scalar& dm : dMin) Foam::reduce(dm, minOp<scalar>());
    }
    scalar tc = GREAT;
    const scalar pi = constant::mathematical::pi;
    auto mass = [&](label ph) { return materials_.density(ph)*pi*pow3(dMin[ph])/6; };
    for (label a = 0; a < nPh; ++a)
    {
        if (dMin[a] >= GREAT) continue;
        for (label b = 0; b < nPh; ++b)
        {
            if (dMin[b] >= GREAT) continue;
            const scalar ma = mass(a), mb = mass(b);
            const scalar ra = 0.5*dMin[a], rb = 0.5*dMin[b];
            tc = min
            (
                tc,
                law_->collisionTime
                (
                    ma*mb/(ma + mb), ra*rb/(ra + rb), materials_.pair(a, b)
                )
            );
        }
        for (const wall& w : walls_)
        {
            tc = min
            (
                tc,
                law_->collisionTime
                (
                    mass(a), 0.5*dMin[a], materials_.pair(a, w.material())
                )
            );
        }
    }
    return tc;
}


void Foam::dem::demCloud::setTimeStep()
{
    const scalar tc = collisionTime();
    if (tc >= GREAT)
    {
        if (givenDt_ <= 0)
        {
            FatalIOErrorInFunction(dict_)
                << "No particles and no sizeDistribution: cannot derive the "
                << "DEM time step; give timeStep" << exit(FatalIOError);
        }
        dt_ = givenDt_;
        return;
    }
    const scalar suggested = tc/collisionTimeRatio_;
    if (givenDt_ > 0)
    {
        if (givenDt_ > suggested*(1 + 1e-12))
        {
            FatalIOErrorInFunction(dict_)
                << "timeStep " << givenDt_ << " s is larger than the "
                << "collision time " << tc << " s / collisionTimeRatio "
                << collisionTimeRatio_ << nl
                << "    Suggested timeStep: " << suggested << " s"
                << exit(FatalIOError);
        }
        dt_ = givenDt_;
    }
    else
    {
        dt_ = suggested;
    }
    if (!skinGiven_)
    {
        scalar dMin = GREAT;
        for (const scalar d : phaseMinD_) dMin = min(dMin, d);
        for (label i = 0; i < particles_.nOwned(); ++i)
        {
            dMin = min(dMin, particles_.d()[i]);
        }
        if (Pstream::parRun()) Foam::reduce(dMin, minOp<scalar>());
        search_.setSkin(0.3*dMin);
    }
}


Foam::label Foam::dem::demCloud::addParticle
(
    const vector& x,
    const vector& U,
    const scalar d,
    const label phase,
    const vector& omega
)
{
    if (phase < 0 || phase >= materials_.nPhases() || d <= 0)
    {
        FatalErrorInFunction
            << "Bad particle: phase " << phase << ", diameter " << d
            << abort(FatalError);
    }
    listValid_ = false;
    if (particles_.size() != particles_.nOwned()) particles_.clearGhosts();
    return particles_.add(x, U, omega, d, phase, materials_.density(phase));
}


void Foam::dem::demCloud::removeParticle(const label i)
{
    // Serial, with valid lists: they follow the removal (no rebuild)
    const label n = particles_.nOwned();
    const bool keep =
        listValid_
     && !parallel()
     && particles_.size() == n
     && search_.nParticles() == n
     && label(wallStart_.size()) == n + 1;
    if (!keep)
    {
        listValid_ = false;
        if (particles_.size() != n) particles_.clearGhosts();
    }
    particles_.remove(i);
    if (keep) removeFromLists(i, n - 1);
}


bool Foam::dem::demCloud::needsRebuild()
{
    bool rebuild =
        !listValid_
     || displacementBound_ > 0.5*search_.skin()
     || wallsMovedTooFar();
    if (parallel())
    {
        const auto t0 = std::chrono::steady_clock::now();
        Foam::reduce(rebuild, orOp<bool>());
        const auto t1 = std::chrono::steady_clock::now();
        if (!rebuild) refreshGhosts();
        reduceTime_ += std::chrono::duration<double>(t1 - t0).count();
        commTime_ += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
    }
    return rebuild;
}


Foam::scalar Foam::dem::demCloud::potentialEnergy() const
{
    scalar e = 0;
    for (label i = 0; i < particles_.nOwned(); ++i)
    {
        e -= particles_.m()[i]*(g_ & particles_.x()[i]);
    }
    return e;
}


void Foam::dem::demCloud::step()
{
    for (cloudFunction& cf : functions_) cf.preStep(*this);
    if (!initialised_)
    {
        if (dtLimit_ <= 0) setTimeStep();
        rebuildLists();
        computeForces();
        computeParticleForces();
        initialised_ = true;
    }
    const scalar dt = dt_;
    if (forces_.empty()) drift(dt); else driftWithForces(dt);
    for (wall& wl : walls_) wl.move(dt);

    if (needsRebuild())
    {
        rebuildLists();
    }
    computeForces();
    if (forces_.empty()) kick(dt); else kickWithForces(dt);

    time_ += dt;
    ++step_;
    for (cloudFunction& cf : functions_) cf.postStep(*this);
}


Foam::label Foam::dem::demCloud::evolve(const scalar deltaT)
{
    if (!initialised_) setTimeStep();
    const label nSteps = max(1, label(std::ceil(deltaT/dt_ - 1e-9)));
    for (label s = 0; s < nSteps; ++s)
    {
        step();
    }
    return nSteps;
}


Foam::scalar Foam::dem::demCloud::stepLimit()
{
    if (dtLimit_ <= 0)
    {
        setTimeStep();
        dtLimit_ = dt_;
    }
    return dtLimit_;
}


Foam::label Foam::dem::demCloud::subCycle(const scalar deltaT)
{
    const scalar limit = stepLimit();
    const label nSteps = max(1, label(std::ceil(deltaT/limit*(1 - 1e-12))));
    dt_ = deltaT/nSteps;
    for (label s = 0; s < nSteps; ++s)
    {
        step();
    }
    return nSteps;
}


Foam::label Foam::dem::demCloud::evolveTo(const scalar tEnd)
{
    if (!initialised_) setTimeStep();
    label nSteps = 0;
    while (time_ < tEnd - 0.5*dt_)
    {
        step();
        ++nSteps;
    }
    return nSteps;
}


void Foam::dem::demCloud::drift(const scalar dt)
{
    // Predict U^{n+1} = U^n + dt a^n for the velocity-dependent forces,
    // drift x^{n+1} = x^n + dt (U^n + dt/2 a^n), keep a^n
    particleStore& p = particles_;
    const label n = p.nOwned();
    vector* U = p.U();
    vector* w = p.omega();
    const vector* f = p.f();
    const vector* t = p.t();
    vector* fOld = p.fOld();
    vector* tOld = p.tOld();
    vector* x = p.x();
    const scalar* m = p.m();
    const scalar* I = p.I();
    scalar maxDx2 = 0;
    for (label i = 0; i < n; ++i)
    {
        const vector a = f[i]/m[i] + g_;
        const vector dx = dt*(U[i] + (0.5*dt)*a);
        maxDx2 = max(maxDx2, magSqr(dx));
        x[i] += dx;
        U[i] += dt*a;
        w[i] += (dt/I[i])*t[i];
        fOld[i] = f[i];
        tOld[i] = t[i];
    }
    displacementBound_ += std::sqrt(maxDx2);
}


void Foam::dem::demCloud::kick(const scalar dt)
{
    // Correct: U^{n+1} = U^n + dt/2 (a^n + a^{n+1})
    particleStore& p = particles_;
    const label n = p.nOwned();
    const scalar* m = p.m();
    const scalar* I = p.I();
    const vector* f = p.f();
    const vector* t = p.t();
    const vector* fOld = p.fOld();
    const vector* tOld = p.tOld();
    vector* U = p.U();
    vector* w = p.omega();
    for (label i = 0; i < n; ++i)
    {
        U[i] += (0.5*dt/m[i])*(f[i] - fOld[i]);
        w[i] += (0.5*dt/I[i])*(t[i] - tOld[i]);
    }
}


namespace
{
//- (1 - exp(-beta tau))/beta, tau at beta = 0
inline Foam::scalar relaxFactor(const Foam::scalar beta, const Foam::scalar tau)
{
    const Foam::scalar bt = beta*tau;
    return bt > 1e-8 ? -std::expm1(-bt)/beta : tau*(1 - 0.5*bt);
}
}


void Foam::dem::demCloud::driftWithForces(const scalar dt)
{
    particleStore& p = particles_;
    const label n = p.nOwned();
    vector* U = p.U();
    vector* w = p.omega();
    const vector* f = p.f();
    const vector* t = p.t();
    vector* fOld = p.fOld();
    vector* tOld = p.tOld();
    vector* x = p.x();
    const scalar* m = p.m();
    const scalar* I = p.I();
    const vector* Su = Su_->data();
    const scalar* Sp = Sp_->data();
    vector* Uh = Uhalf_->data();
    vector* J = impulse_->data();
    scalar* SpT = SpTime_->data();
    scalar maxDx2 = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar beta = Sp[i]/m[i];
        const vector r = (f[i] + Su[i])/m[i] + g_ - beta*U[i];
        // The forces' impulse: momentum change less contacts and gravity
        J[i] -= m[i]*U[i] + (0.5*dt)*(f[i] + m[i]*g_);
        SpT[i] += 0.5*dt*Sp[i];
        Uh[i] = U[i] + relaxFactor(beta, 0.5*dt)*r;
        const vector dx = dt*Uh[i];
        maxDx2 = max(maxDx2, magSqr(dx));
        x[i] += dx;
        U[i] += relaxFactor(beta, dt)*r;
        w[i] += (dt/I[i])*t[i];
        fOld[i] = f[i];
        tOld[i] = t[i];
    }
    displacementBound_ += std::sqrt(maxDx2);
}


void Foam::dem::demCloud::kickWithForces(const scalar dt)
{
    computeParticleForces();
    particleStore& p = particles_;
    const label n = p.nOwned();
    const scalar* m = p.m();
    const scalar* I = p.I();
    const vector* f = p.f();
    const vector* t = p.t();
    const vector* tOld = p.tOld();
    vector* U = p.U();
    vector* w = p.omega();
    const vector* Su = Su_->data();
    const scalar* Sp = Sp_->data();
    const vector* Uh = Uhalf_->data();
    vector* J = impulse_->data();
    scalar* SpT = SpTime_->data();
    for (label i = 0; i < n; ++i)
    {
        const scalar beta = Sp[i]/m[i];
        const vector r = (f[i] + Su[i])/m[i] + g_ - beta*Uh[i];
        U[i] = Uh[i] + relaxFactor(beta, 0.5*dt)*r;
        J[i] += m[i]*U[i] - (0.5*dt)*(f[i] + m[i]*g_);
        SpT[i] += 0.5*dt*Sp[i];
        w[i] += (0.5*dt/I[i])*(t[i] - tOld[i]);
    }
}
