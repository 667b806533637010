#include "demCloud.H"
#include "demDictRead.H"
#include "mathematicalConstants.H"
#include "psdModel.H"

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
    return particles_.add(x, U, omega, d, phase, materials_.density(phase));
}


void Foam::dem::demCloud::removeParticle(const label i)
{
    listValid_ = false;
    particles_.remove(i);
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
        setTimeStep();
        rebuildLists();
        computeForces();
        initialised_ = true;
    }
    const scalar dt = dt_;
    particleStore& p = particles_;
    const label n = p.nOwned();

    // Predict U^{n+1} = U^n + dt a^n for the velocity-dependent forces,
    // drift x^{n+1} = x^n + dt (U^n + dt/2 a^n), keep a^n
    {
        vector* U = p.U();
        vector* w = p.omega();
        vector* f = p.f();
        vector* t = p.t();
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
    for (wall& wl : walls_) wl.move(dt);

    if
    (
        !listValid_
     || displacementBound_ > 0.5*search_.skin()
     || wallsMovedTooFar()
    )
    {
        rebuildLists();
    }
    computeForces();

    // Correct: U^{n+1} = U^n + dt/2 (a^n + a^{n+1})
    if (n > 0)
    {
        const scalar* m = p.m();
        const scalar* I = p.I();
        vector* f = p.f();
        vector* t = p.t();
        vector* fOld = p.fOld();
        vector* tOld = p.tOld();
        vector* U = p.U();
        vector* w = p.omega();
        for (label i = 0; i < n; ++i)
        {
            U[i] += (0.5*dt/m[i])*(f[i] - fOld[i]);
            w[i] += (0.5*dt/I[i])*(t[i] - tOld[i]);
        }
    }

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
