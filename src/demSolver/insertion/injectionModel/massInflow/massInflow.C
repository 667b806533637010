#include "massInflow.H"
#include "demCloud.H"
#include "demDictRead.H"
#include "placementGrid.H"
#include "region.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(massInflow, 0);
    addToRunTimeSelectionTable(injectionModel, massInflow, dictionary);
}
}


Foam::dem::massInflow::massInflow
(
    const word& name,
    const dictionary& dict,
    demCloud& cloud,
    const fileName&,
    const std::shared_ptr<massLedger>& ledger
)
:
    injectionModel(name, dict, ledger),
    patch_(inflowPatch::New(dict.subDict("patch"))),
    startTime_(readScalarInRangeOrDefault(dict, "startTime", 0, -unbounded, unbounded)),
    endTime_(unbounded),
    thickness_(0),
    interval_(0),
    maxAttempts_(readCountInRangeOrDefault(dict, "maxAttempts", 1000, 1, labelMax)),
    batch_(0)
{
    endTime_ = readScalarInRangeOrDefault
    (
        dict, "endTime", unbounded, startTime_, unbounded, true
    );
    const vector n(patch_->normal());
    const dictionary& pd = dict.subDict("phases");
    scalar dMax = 0, unMax = 0;
    for (const entry& e : pd)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(pd)
                << "Phase entry '" << e.keyword() << "' is not a dictionary"
                << exit(FatalIOError);
        }
        const dictionary& sd = e.dict();
        source s;
        s.phase = phaseIndex(cloud, e.keyword(), pd);
        s.U = sd.get<vector>("U");
        const scalar un = mag(s.U & n);
        if (un <= SMALL*max(mag(s.U), VSMALL) || un <= VSMALL)
        {
            FatalIOErrorInFunction(sd)
                << "Entry 'U' " << s.U << " must cross the patch (U.n != 0, "
                << "normal " << n << ")" << exit(FatalIOError);
        }
        if ((s.U & n) < 0)
        {
            FatalIOErrorInFunction(sd)
                << "Entry 'U' " << s.U << " points away from the domain: the "
                << "patch normal " << n << " is the flow direction (into the "
                << "domain), U.n = " << (s.U & n) << " must be > 0"
                << exit(FatalIOError);
        }
        if (sd.found("alpha") == sd.found("massFlowRate"))
        {
            FatalIOErrorInFunction(sd)
                << "Phase " << e.keyword() << ": give exactly one of 'alpha' "
                << "and 'massFlowRate'" << exit(FatalIOError);
        }
        s.massFlowRate = sd.found("alpha")
          ? cloud.materials().density(s.phase)
           *readScalarInRange(sd, "alpha", 0, 1, true, true)*un*patch_->area()
          : readScalarInRange(sd, "massFlowRate", 0, unbounded, true);
        s.totalMass =
            readScalarInRangeOrDefault(sd, "totalMass", unbounded, 0, unbounded, true);
        s.psd.reset(phasePsd(cloud, s.phase, sd).ptr());
        s.inserted = 0;
        s.nextD = s.psd->sample(gen_);
        s.finished = false;
        dMax = max(dMax, s.psd->maxDiameter());
        unMax = max(unMax, un);
        sources_.push_back(s);

        // Preview sample from its own generator: gen_ is not disturbed
        std::mt19937_64 preview(std::uint64_t(sources_.size()) + 0x5DEECE66DULL);
        std::vector<scalar> ds(10000);
        for (scalar& d : ds) d = s.psd->sample(preview);
        reportSizes(e.keyword(), *s.psd, ds);
        Info<< "    mass flow rate " << s.massFlowRate << " kg/s" << endl;
    }
    if (sources_.empty())
    {
        FatalIOErrorInFunction(pd) << "Entry 'phases' is empty"
            << exit(FatalIOError);
    }
    thickness_ = readScalarInRangeOrDefault
    (
        dict, "thickness", 2*dMax, 0, unbounded, true
    );
    interval_ = readScalarInRangeOrDefault
    (
        dict, "insertionInterval", thickness_/unMax, 0, unbounded, true
    );
    checkSlab(cloud, dict, 0.5*dMax, unMax*interval_);
}


void Foam::dem::massInflow::checkSlab
(
    const demCloud& cloud,
    const dictionary& dict,
    const scalar rMax,
    const scalar depthMax
) const
{
    // Probe points of the slab (fixed seed: the check is deterministic)
    std::mt19937_64 probe(0x51AB);
    const vector up(-patch_->normal());
    DynamicList<label> prims;
    DynamicList<wallContactPoint> touching;
    for (label k = 0; k < 4000; ++k)
    {
        const point x =
            patch_->randomPoint(probe) + (depthMax*region::uniform01(probe))*up;
        for (const wall& w : cloud.walls())
        {
            if (w.activeUntil() <= startTime_) continue;
            prims.clear();
            touching.clear();
            w.findCandidates(x, rMax, prims);
            w.contacts(x, rMax, prims.cdata(), prims.size(), touching);
            if (!touching.empty())
            {
                FatalIOErrorInFunction(dict)
                    << "Injection " << name() << ": its slab (the patch "
                    << "moved upstream by up to " << depthMax << " m, plus "
                    << "the largest radius " << rMax << " m) crosses wall "
                    << w.name() << " near " << x << nl
                    << "    Move the patch clear of the wall, or make the "
                    << "slab thinner (thickness, insertionInterval)"
                    << exit(FatalIOError);
            }
        }
    }
}


void Foam::dem::massInflow::insertBatch(demCloud& cloud)
{
    const scalar tk = startTime_ + batch_*interval_;
    const scalar tEnd = min(tk + interval_, endTime_);
    const vector n(patch_->normal());

    scalar h = 0, depthMax = 0;
    for (const source& s : sources_)
    {
        h = max(h, s.psd->maxDiameter());
        depthMax = max(depthMax, mag(s.U & n)*interval_);
    }
    h = max(h, cloud.maxDiameter());
    boundBox bb(patch_->bounds());
    bb.add(bb.min() + depthMax*n);
    bb.add(bb.max() + depthMax*n);
    bb.add(bb.min() - depthMax*n);
    bb.add(bb.max() - depthMax*n);
    bb.min() -= vector::uniform(h);
    bb.max() += vector::uniform(h);
    placementGrid grid(h);
    {
        List<point> x;
        List<scalar> d;
        cloud.gatherInBox(bb, x, d);
        forAll(x, k) grid.add(x[k], 0.5*d[k]);
    }

    for (source& s : sources_)
    {
        if (s.finished) continue;
        const scalar target =
            min(s.massFlowRate*(tEnd - startTime_), s.totalMass);
        const scalar un = s.U & n;
        const vector up(un > 0 ? -n : n);
        const scalar depth = mag(un)*interval_;
        for (;;)
        {
            const scalar m = sphereMass(cloud, s.phase, s.nextD);
            if (s.inserted + 0.5*m > s.totalMass)
            {
                s.finished = true;
                break;
            }
            if (s.inserted + 0.5*m > target) break;
            const scalar r = 0.5*s.nextD;
            bool placed = false;
            point x;
            for (label a = 0; a < maxAttempts_ && !placed; ++a)
            {
                x = patch_->randomPoint(gen_)
                  + (depth*region::uniform01(gen_))*up;
                placed = !grid.overlaps(x, r);
            }
            if (!placed)
            {
                WarningInFunction
                    << "Injection " << name() << ": no room for a "
                    << cloud.materials().name(s.phase) << " particle in "
                    << "the slab; it waits for the next batch" << endl;
                break;
            }
            grid.add(x, r);
            insert(x, s.U, s.nextD, s.phase);
            s.inserted += m;
            s.nextD = s.psd->sample(gen_);
        }
    }
    commit(cloud);
}


void Foam::dem::massInflow::preStep(demCloud& cloud)
{
    // One batch per step at most: a late step catches up with the owed
    // mass of every batch due (the target is cumulative)
    const scalar tol = 1e-9*interval_;
    const scalar t = cloud.time();
    if (t < startTime_ + batch_*interval_ - tol) return;
    const label due = label(std::floor((t - startTime_ + tol)/interval_));
    batch_ = max(batch_, due);
    if (startTime_ + batch_*interval_ >= endTime_ - tol) return;
    insertBatch(cloud);
    ++batch_;
}


void Foam::dem::massInflow::writeState(dictionary& dict) const
{
    injectionModel::writeState(dict);
    dict.add("batch", batch_);
    scalarList inserted(sources_.size()), nextD(sources_.size());
    boolList finished(sources_.size());
    forAll(inserted, i)
    {
        inserted[i] = sources_[i].inserted;
        nextD[i] = sources_[i].nextD;
        finished[i] = sources_[i].finished;
    }
    dict.add("inserted", inserted);
    dict.add("nextD", nextD);
    dict.add("finished", finished);
}


void Foam::dem::massInflow::readState(const dictionary& dict)
{
    injectionModel::readState(dict);
    batch_ = dict.get<label>("batch");
    const scalarList inserted(dict.get<scalarList>("inserted"));
    const scalarList nextD(dict.get<scalarList>("nextD"));
    const boolList finished(dict.get<boolList>("finished"));
    if (inserted.size() != label(sources_.size()))
    {
        FatalIOErrorInFunction(dict)
            << "State of injection " << name() << " has " << inserted.size()
            << " phases, the case " << sources_.size() << exit(FatalIOError);
    }
    forAll(inserted, i)
    {
        sources_[i].inserted = inserted[i];
        sources_[i].nextD = nextD[i];
        sources_[i].finished = finished[i];
    }
}
