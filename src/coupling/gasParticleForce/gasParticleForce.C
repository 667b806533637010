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
    gasAlpha_(p.field<scalar>("gasAlpha")),
    gasGradP_(p.field<vector>("gasGradP")),
    gasY_(p.field<scalar>("gasY")),
    cell_(particleLocator::cellField(p)),
    profile_(false),
    cpu_(0)
{}


Foam::dem::forceSuSp Foam::gasParticleForce::calcCoupled
(
    const dem::particleStore& p,
    const label i
) const
{
    if (cell_.values()[i] < 0)
    {
        return {Zero, 0};
    }
    const scalar d = p.d()[i];
    const vector& u = gasU_.values()[i];
    const scalar K = drag_.K
    (
        rho_, mu_, d, gasAlpha_.values()[i], mag(u - p.U()[i]),
        gasY_.values()[i]
    );
    const scalar Vp = constant::mathematical::pi*d*d*d/6.0;
    return
    {
        K*u + drag_.pressureForce(Vp, gasGradP_.values()[i], rho_, g_),
        K
    };
}


void Foam::gasParticleForce::addCoupled
(
    const dem::particleStore& p,
    vector* Su,
    scalar* Sp
) const
{
    const double cpu0 = profile_ ? threadCpu() : 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        const dem::forceSuSp f = gasParticleForce::calcCoupled(p, i);
        Su[i] += f.Su;
        Sp[i] += f.Sp;
    }
    if (profile_) cpu_ += threadCpu() - cpu0;
}
