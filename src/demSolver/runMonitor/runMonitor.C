#include "runMonitor.H"
#include "PstreamReduceOps.H"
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
    const scalar ps = returnReduce(particleSteps_, sumOp<scalar>());
    return wall > 0 ? ps/wall : 0;
}


void Foam::dem::runMonitor::report(Ostream& os, const scalar endTime)
{
    const particleStore& p = cloud_.particles();
    const materialTable& mats = cloud_.materials();
    labelList count(mats.nPhases(), 0);
    for (label i = 0; i < p.nOwned(); ++i) ++count[p.phase()[i]];
    // Every figure over all processors
    for (label& c : count) Foam::reduce(c, sumOp<label>());
    const scalar ke = returnReduce(cloud_.kineticEnergy(), sumOp<scalar>());
    const scalar overlap =
        returnReduce(cloud_.maxOverlapRatio(), maxOp<scalar>());
    // Particle-steps of all processors
    const scalar psAll = returnReduce(particleSteps_, sumOp<scalar>());

    const scalar wall = clock_.elapsedTime();
    const scalar dWall = max(wall - lastWall_, SMALL);
    const label dSteps = cloud_.stepIndex() - lastStep_;
    const scalar psRate = (psAll - particleStepsLast_)/dWall;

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
        << "    KE " << ke << " J, max overlap/d "
        << overlap << ", steps/s " << dSteps/dWall
        << ", particle-steps/s " << psRate << ", wall " << wall
        << " s, remaining " << etaStr.str().c_str() << endl;

    if (Pstream::parRun())
    {
        const label n = p.nOwned();
        const label nMin = returnReduce(n, minOp<label>());
        const label nMax = returnReduce(n, maxOp<label>());
        const label nSum = returnReduce(n, sumOp<label>());
        const label nGhost =
            returnReduce(p.size() - p.nOwned(), maxOp<label>());
        const label migrated =
            returnReduce(cloud_.nMigrated(), sumOp<label>());
        const scalar mean = scalar(nSum)/Pstream::nProcs();
        os  << "    processors " << Pstream::nProcs() << ": particles min "
            << nMin << " max " << nMax << " (imbalance max/mean "
            << (mean > 0 ? nMax/mean : 1) << "), ghosts max " << nGhost
            << ", migrated " << migrated - lastMigrated_
            << ", communication " << returnReduce(cloud_.commTime(), maxOp<scalar>())
            << " s (largest, since the start; of it the rebuild flag's"
            << " reduction, waits for the slowest processor included, "
            << returnReduce(cloud_.reduceTime(), maxOp<scalar>()) << " s)"
            << endl;
        lastMigrated_ = migrated;
    }

    lastWall_ = wall;
    lastStep_ = cloud_.stepIndex();
    particleStepsLast_ = psAll;
}
