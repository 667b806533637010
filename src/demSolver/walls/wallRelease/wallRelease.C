#include "wallRelease.H"
#include "demCloud.H"
#include "wall.H"
#include "demDictRead.H"
#include "Pstream.H"

Foam::dem::wallRelease::wallRelease(wall& w, const dictionary& dict)
:
    cloudFunction(w.name() + "OpenWhen"),
    wall_(w),
    threshold_
    (
        readScalarInRange(dict, "kineticEnergyPerParticle", 0, GREAT, true)
    ),
    after_(readScalarInRangeOrDefault(dict, "after", -GREAT, -GREAT, GREAT)),
    checkInterval_(readCountInRangeOrDefault(dict, "checkInterval", 100, 1, labelMax)),
    openedAt_(-1)
{
    checkKeywords
    (
        dict, {"kineticEnergyPerParticle", "after", "checkInterval"}
    );
}


void Foam::dem::wallRelease::postStep(demCloud& cloud)
{
    const scalar t = cloud.time();
    if (openedAt_ >= 0) return;
    // The step that passed the deadline (activeUntil) says so
    const bool deadline =
        !(wall_.activeUntil() > t) && wall_.activeUntil() > t - cloud.deltaT();
    if
    (
        !deadline
     && (
            !(wall_.activeUntil() > t)
         || t < after_
         || cloud.stepIndex() % checkInterval_ != 0
        )
    )
    {
        return;
    }
    // Every processor takes the same branch: the same step and time
    scalar e = cloud.kineticEnergy();
    label n = cloud.particles().nOwned();
    if (Pstream::parRun())
    {
        Foam::reduce(e, sumOp<scalar>());
        Foam::reduce(n, sumOp<label>());
    }
    if (deadline)
    {
        Info<< "Wall " << wall_.name() << " removed at its activeUntil "
            << wall_.activeUntil() << " s before its bed settled: kinetic"
            << " energy per particle " << (n > 0 ? e/n : 0) << " J, openWhen's "
            << threshold_ << " J (" << n << " particles)" << endl;
        return;
    }
    if (n == 0 || !(e/n < threshold_)) return;

    openedAt_ = t;
    wall_.setActiveUntil(t);
    cloud.requestCheckpoint(wall_.name() + "Opened");
    Info<< "Wall " << wall_.name() << " removed at t = " << t
        << " s (DEM step " << cloud.stepIndex() << "): kinetic energy per"
        << " particle " << e/n << " J below openWhen's " << threshold_
        << " J (" << n << " particles)" << endl;
}


void Foam::dem::wallRelease::writeState(dictionary& d) const
{
    d.add("openedAt", openedAt_);
}


void Foam::dem::wallRelease::readState(const dictionary& d)
{
    openedAt_ = d.get<scalar>("openedAt");
    if (openedAt_ >= 0 && openedAt_ < wall_.activeUntil())
    {
        wall_.setActiveUntil(openedAt_);
    }
}
