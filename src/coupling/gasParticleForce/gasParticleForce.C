#include "gasParticleForce.H"
#include "particleLocator.H"
#include "mathematicalConstants.H"
#include <ctime>

namespace
{
double threadCpu()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}
}

Foam::gasParticleForce::gasParticleForce
(
    const dragModel& drag,
    const scalar rho,
    const scalar mu,
    const vector& g,
    dem::particleStore& p,
    const bool frozen
)
:
    dem::particleForce("gasForce"),
    drag_(drag),
    rho_(rho),
    mu_(mu),
    g_(g),
    gasU_(p.field<vector>("gasU")),
    gasGradP_(p.field<vector>("gasGradP")),
    gasAlpha_(p.field<scalar>("gasAlpha")),
    gasY_(p.field<scalar>("gasY")),
    gasK_(p.field<scalar>("gasK")),
    gasSu_(p.addField<vector>("gasSu", "N", 0)),
    frozen_(frozen),
    nFreeze_(0),
    cell_(particleLocator::cellField(p)),
    profile_(false),
    cpu_(0)
{}


void Foam::gasParticleForce::freeze(const dem::particleStore& p)
{
    ++nFreeze_;
    const label* cell = cell_.data();
    const vector* u = gasU_.data();
    const vector* gradP = gasGradP_.data();
    const scalar* d = p.d();
    scalar* K = gasK_.data();
    vector* Su = gasSu_.data();
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (cell[i] < 0)
        {
            K[i] = 0;
            Su[i] = Zero;
            continue;
        }
        const scalar Vp = constant::mathematical::pi*d[i]*d[i]*d[i]/6.0;
        Su[i] = drag_.pressureForce(Vp, gradP[i], rho_, g_);
        if (frozen_) Su[i] += K[i]*u[i];
    }
}


Foam::dem::forceSuSp Foam::gasParticleForce::calcCoupled
(
    const dem::particleStore& p,
    const label i
) const
{
    if (frozen_ || cell_.values()[i] < 0)
    {
        return {gasSu_.values()[i], gasK_.values()[i]};
    }
    const vector& u = gasU_.values()[i];
    const scalar K = drag_.K
    (
        rho_, mu_, p.d()[i], gasAlpha_.values()[i], mag(u - p.U()[i]),
        gasY_.values()[i]
    );
    return {gasSu_.values()[i] + K*u, K};
}


void Foam::gasParticleForce::addCoupled
(
    const dem::particleStore& p,
    vector* Su,
    scalar* Sp
) const
{
    const double cpu0 = profile_ ? threadCpu() : 0;
    const label n = p.nOwned();
    const vector* gasSu = gasSu_.data();
    if (frozen_)
    {
        const scalar* K = gasK_.data();
        for (label i = 0; i < n; ++i)
        {
            Su[i] += gasSu[i];
            Sp[i] += K[i];
        }
    }
    else
    {
        // K at the current slip, particle by particle
        for (label i = 0; i < n; ++i)
        {
            const dem::forceSuSp f = gasParticleForce::calcCoupled(p, i);
            Su[i] += f.Su;
            Sp[i] += f.Sp;
        }
    }
    if (profile_) cpu_ += threadCpu() - cpu0;
}
