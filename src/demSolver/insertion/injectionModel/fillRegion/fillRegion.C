#include "fillRegion.H"
#include "demCloud.H"
#include "demDictRead.H"
#include "placementGrid.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(fillRegion, 0);
    addToRunTimeSelectionTable(injectionModel, fillRegion, dictionary);
}
}


Foam::dem::fillRegion::stage Foam::dem::fillRegion::readStage
(
    const dictionary& d,
    demCloud& cloud,
    const fileName& surfaceDir
)
{
    stage s;
    s.dict = d;
    s.reg.reset(region::New(d.subDict("region"), surfaceDir).ptr());
    s.U = d.getOrDefault<vector>("U", dict_.getOrDefault<vector>("U", Zero));
    const dictionary& pd = d.subDict("phases");
    for (const entry& e : pd)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(pd)
                << "Phase entry '" << e.keyword() << "' is not a dictionary"
                << exit(FatalIOError);
        }
        const dictionary& td = e.dict();
        target t;
        t.phase = phaseIndex(cloud, e.keyword(), pd);
        t.dict = td;
        label nGiven = 0;
        for (const word k : {"mass", "number", "volumeFraction"})
        {
            if (td.found(k)) { t.kind = k; ++nGiven; }
        }
        if (nGiven != 1)
        {
            FatalIOErrorInFunction(td)
                << "Phase " << e.keyword() << ": give exactly one of 'mass', "
                << "'number', 'volumeFraction'" << exit(FatalIOError);
        }
        if (t.kind == "mass")
        {
            t.value = readScalarInRange(td, "mass", 0, unbounded, true);
        }
        else if (t.kind == "number")
        {
            t.value = readCountInRangeOrDefault(td, "number", 1, 1, labelMax);
        }
        else
        {
            t.value = readScalarInRange(td, "volumeFraction", 0, 1, true, true);
        }
        t.psd.reset(phasePsd(cloud, t.phase, td).ptr());
        s.targets.push_back(t);
    }
    if (s.targets.empty())
    {
        FatalIOErrorInFunction(pd)
            << "Entry 'phases' is empty" << exit(FatalIOError);
    }
    return s;
}


Foam::dem::fillRegion::fillRegion
(
    const word& name,
    const dictionary& dict,
    demCloud& cloud,
    const fileName& surfaceDir,
    const std::shared_ptr<massLedger>& ledger
)
:
    injectionModel(name, dict, ledger),
    startTime_(readScalarInRangeOrDefault(dict, "startTime", 0, -unbounded, unbounded)),
    startGiven_(dict.found("startTime")),
    maxFailures_(readCountInRangeOrDefault(dict, "maxFailures", 1000, 1, labelMax)),
    done_(false)
{
    if (dict.found("stages"))
    {
        const List<dictionary> sl(dict.get<List<dictionary>>("stages"));
        if (sl.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'stages' is empty" << exit(FatalIOError);
        }
        for (const dictionary& d : sl)
        {
            stages_.push_back(readStage(d, cloud, surfaceDir));
        }
    }
    else
    {
        stages_.push_back(readStage(dict, cloud, surfaceDir));
    }
}


std::vector<Foam::scalar> Foam::dem::fillRegion::sample
(
    const demCloud& cloud,
    const target& t,
    const region& reg
)
{
    std::vector<scalar> ds;
    if (t.kind == "number")
    {
        const label n = label(t.value);
        for (label k = 0; k < n; ++k) ds.push_back(t.psd->sample(gen_));
        return ds;
    }
    const scalar rho = cloud.materials().density(t.phase);
    const scalar M =
        t.kind == "mass" ? t.value : t.value*rho*reg.volume();
    scalar sum = 0;
    for (;;)
    {
        const scalar d = t.psd->sample(gen_);
        const scalar m = sphereMass(cloud, t.phase, d);
        if (sum + 0.5*m > M) break;
        sum += m;
        ds.push_back(d);
    }
    return ds;
}


void Foam::dem::fillRegion::fill(demCloud& cloud, const stage& s)
{
    const region& reg = *s.reg;
    std::vector<std::pair<scalar, label>> all;
    for (const target& t : s.targets)
    {
        const std::vector<scalar> ds(sample(cloud, t, reg));
        if (ds.empty())
        {
            FatalIOErrorInFunction(s.dict)
                << "Injection " << name() << ": the target " << t.kind
                << " " << t.value << " of phase "
                << cloud.materials().name(t.phase) << " is less than half a "
                << "particle in the region (volume " << reg.volume()
                << " m^3): nothing would be placed" << exit(FatalIOError);
        }
        reportSizes(cloud.materials().name(t.phase), *t.psd, ds);
        for (const scalar d : ds) all.push_back({d, t.phase});
    }
    std::stable_sort
    (
        all.begin(), all.end(),
        [](const std::pair<scalar, label>& a, const std::pair<scalar, label>& b)
        { return a.first > b.first; }
    );
    if (all.empty()) return;

    const scalar h = max(all.front().first, cloud.maxDiameter());
    boundBox bb(reg.bounds());
    bb.min() -= vector::uniform(h);
    bb.max() += vector::uniform(h);
    placementGrid grid(h);
    {
        List<point> x;
        List<scalar> d;
        cloud.gatherInBox(bb, x, d);
        forAll(x, k) grid.add(x[k], 0.5*d[k]);
    }

    const scalar pi = constant::mathematical::pi;
    const label nTarget = label(all.size());
    const scalar maxFail = scalar(maxFailures_)*nTarget;
    scalar failures = 0;
    scalar placedVolume = 0, requestedVolume = 0;
    for (const auto& dp : all) requestedVolume += pi*pow3(dp.first)/6;
    label nPlaced = 0;
    for (const auto& dp : all)
    {
        const scalar r = 0.5*dp.first;
        point x;
        for (;;)
        {
            if (reg.randomPoint(gen_, r, x, 1) && !grid.overlaps(x, r)) break;
            if (++failures > maxFail)
            {
                FatalIOErrorInFunction(s.dict)
                    << "Injection " << name() << ": the volume fraction "
                    << requestedVolume/reg.volume() << " cannot be packed "
                    << "into the region: after " << label(maxFail)
                    << " failed placements in a row only " << nPlaced
                    << " of " << nTarget << " particles were placed "
                    << "(achieved volume fraction "
                    << placedVolume/reg.volume() << ", "
                    << 100*placedVolume/requestedVolume
                    << " % of the target)" << exit(FatalIOError);
            }
        }
        failures = 0;
        grid.add(x, r);
        insert(x, s.U, dp.first, dp.second);
        placedVolume += pi*pow3(dp.first)/6;
        ++nPlaced;
    }
    commit(cloud);
    Info<< "injection " << name() << ": placed " << nPlaced
        << " particles, volume fraction " << placedVolume/reg.volume()
        << endl;
}


void Foam::dem::fillRegion::execute(demCloud& cloud)
{
    if (done_) return;
    done_ = true;
    for (const stage& s : stages_)
    {
        fill(cloud, s);
    }
}


void Foam::dem::fillRegion::preStep(demCloud& cloud)
{
    if (!done_ && (!startGiven_ || cloud.time() >= startTime_ - SMALL))
    {
        execute(cloud);
    }
}


void Foam::dem::fillRegion::writeState(dictionary& dict) const
{
    injectionModel::writeState(dict);
    dict.add("done", done_);
}


void Foam::dem::fillRegion::readState(const dictionary& dict)
{
    injectionModel::readState(dict);
    done_ = dict.get<bool>("done");
}
