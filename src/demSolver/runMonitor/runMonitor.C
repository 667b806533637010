#include "runMonitor.H"
#include <iomanip>
#include <sstream>

Foam::dem::runMonitor::runMonitor(const demCloud& cloud)
:
    cloud_(cloud),
    clock_(),
    startTime_(cloud.time()),
    startStep_(cloud.stepIndex()),
    lastWall_(0),
    lastStep_(cloud.stepIndex()),
    particleSteps_(0),
    particleStepsLast_(0)
{}


Foam::scalar Foam::dem::runMonitor::particleStepsPerSecond() const
{
    const scalar wall = clock_.elapsedTime();
    return wall > 0 ? particleSteps_/wall : 0;
}


void Foam::dem::runMonitor::report(Ostream& os, const scalar endTime)
{
    const particleStore& p = cloud_.particles();
    const materialTable& mats = cloud_.materials();
    labelList count(mats.nPhases(), 0);
    for (label i = 0; i < p.nOwned(); ++i) ++count[p.phase()[i]];

    const scalar wall = clock_.elapsedTime();
    const scalar dWall = max(wall - lastWall_, SMALL);
    const label dSteps = cloud_.stepIndex() - lastStep_;
    const scalar psRate = (particleSteps_ - particleStepsLast_)/dWall;

    const scalar simDone = cloud_.time() - startTime_;
    const scalar simLeft = max(endTime - cloud_.time(), scalar(0));
    const scalar eta = simDone > 0 ? wall*simLeft/simDone : 0;
    const label etaS = label(eta);
    std::ostringstream etaStr;
    etaStr << std::setfill('0') << etaS/3600 << ':' << std::setw(2)
        << (etaS/60) % 60 << ':' << std::setw(2) << etaS % 60;

    os  << "DEM t = " << cloud_.time() << " s, dt " << cloud_.deltaT()
        << " s, particles";
    forAll(count, ph)
    {
        os  << ' ' << mats.name(ph) << ' ' << count[ph];
    }
    os  << nl
        << "    KE " << cloud_.kineticEnergy() << " J, max overlap/d "
        << cloud_.maxOverlapRatio() << ", steps/s " << dSteps/dWall
        << ", particle-steps/s " << psRate << ", wall " << wall
        << " s, remaining " << etaStr.str().c_str() << endl;

    lastWall_ = wall;
    lastStep_ = cloud_.stepIndex();
    particleStepsLast_ = particleSteps_;
}
