#include "outletModel.H"
#include "demCloud.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(outletModel, 0);
    defineRunTimeSelectionTable(outletModel, dictionary);
}
}


Foam::dem::outletModel::outletModel
(
    const word& name,
    const dictionary& dict,
    const std::shared_ptr<massLedger>& ledger
)
:
    cloudFunction(name),
    ledger_(ledger),
    checkInterval_
    (
        readCountInRangeOrDefault(dict, "checkInterval", 1, 1, labelMax)
    ),
    openTime_
    (
        readScalarInRangeOrDefault(dict, "openTime", -unbounded, -unbounded, unbounded)
    ),
    closeTime_(0),
    nRemoved_(0)
{
    closeTime_ = readScalarInRangeOrDefault
    (
        dict, "closeTime", unbounded, openTime_, unbounded
    );
    if (!ledger_)
    {
        FatalErrorInFunction
            << "Outlet " << name << ": no mass ledger" << abort(FatalError);
    }
}


void Foam::dem::outletModel::removeNow(demCloud& cloud)
{
    particleStore& p = cloud.particles();
    for (label i = p.nOwned() - 1; i >= 0; --i)
    {
        if (removes(p.x()[i]))
        {
            ledger_->removed(cloud.time(), p, i);
            cloud.removeParticle(i);
            ++nRemoved_;
        }
    }
}


void Foam::dem::outletModel::postStep(demCloud& cloud)
{
    const scalar t = cloud.time();
    if (t < openTime_ || t > closeTime_) return;
    if (cloud.stepIndex() % checkInterval_ != 0) return;
    removeNow(cloud);
}
