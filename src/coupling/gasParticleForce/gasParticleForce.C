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
    dem::particleStore& p
)
:
    dem::particleForce("gasForce"),
    drag_(drag),
    rho_(rho),
    mu_(mu),
    g_(g),
    gasU_(p.field<vector>("gasU")),
    gasGradP_(p.field<vector>("gasGradP")),
    gasK_(p.field<scalar>("gasK")),
    gasSu_(p.addField<vector>("gasSu", "N", 0)),
    cell_(particleLocator::cellField(p)),
    profile_(false),
    cpu_(0)
{}


void Foam::gasParticleForce::freeze(const dem::particleStore& p)
{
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
        Su[i] = K[i]*u[i] + drag_.pressureForce(Vp, gradP[i], rho_, g_);
    }
}


Foam::dem::forceSuSp Foam::gasParticleForce::calcCoupled
(
    const dem::particleStore& p,
    const label i
) const
{
    return {gasSu_.values()[i], gasK_.values()[i]};
}


void Foam::gasParticleForce::addCoupled
(
    const dem::particleStore& p,
    vector* Su,
    scalar* Sp
) const
{
    const double cpu0 = profile_ ? threadCpu() : 0;
    const vector* gasSu = gasSu_.data();
    const scalar* K = gasK_.data();
    for (label i = 0; i < p.nOwned(); ++i)
    {
        Su[i] += gasSu[i];
        Sp[i] += K[i];
    }
    if (profile_) cpu_ += threadCpu() - cpu0;
}
