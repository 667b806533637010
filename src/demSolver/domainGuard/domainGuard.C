#include "domainGuard.H"
#include "demCloud.H"
#include "outletModel.H"
#include "OStringStream.H"
#include "wall.H"
#include "demDictRead.H"

Foam::dem::domainGuard::domainGuard
(
    const dictionary& dict,
    const particleStore& particles,
    const std::shared_ptr<massLedger>& ledger,
    const std::vector<const outletModel*>& outlets
)
:
    cloudFunction("domainGuard"),
    box_(dict.get<point>("min"), dict.get<point>("max")),
    where_(),
    ledger_(ledger),
    outlets_(outlets),
    nWarnings_(0),
    nChecked_(0),
    checkedOnce_(false),
    nPresent_(particles.nOwned()),
    inside_(),
    wallActive_(),
    exempt_()
{
    for (direction c = 0; c < 3; ++c)
    {
        if (!(box_.max()[c] > box_.min()[c]))
        {
            FatalIOErrorInFunction(dict)
                << "Domain box: max " << box_.max() << " must exceed min "
                << box_.min() << " in every direction" << exit(FatalIOError);
        }
    }
    OStringStream os;
    os  << "the domain box " << box_;
    where_ = os.str();
    if (!ledger_)
    {
        FatalErrorInFunction << "No mass ledger" << abort(FatalError);
    }
}


Foam::dem::domainGuard* Foam::dem::domainGuard::find(demCloud& cloud)
{
    for (cloudFunction& f : cloud.functions())
    {
        if (domainGuard* g = dynamic_cast<domainGuard*>(&f)) return g;
    }
    return nullptr;
}


bool Foam::dem::domainGuard::claimed(const point& x, const scalar t) const
{
    for (const outletModel* o : outlets_)
    {
        if (o->claims(x, t)) return true;
    }
    return false;
}


Foam::label Foam::dem::domainGuard::removeLost
(
    demCloud& cloud,
    const std::function<bool(label)>& outside,
    const std::string& where
)
{
    const scalar t = cloud.time();
    particleStore& p = cloud.particles();
    label nLost = 0;
    OStringStream first;
    for (label i = p.nOwned() - 1; i >= 0; --i)
    {
        if (!outside(i) || claimed(p.x()[i], t)) continue;
        if (nLost < 3)
        {
            first<< nl << "    id " << label(p.id()[i]) << " ("
                << cloud.materials().name(p.phase()[i]) << ", d "
                << p.d()[i] << " m) at " << p.x()[i] << " U " << p.U()[i];
        }
        ledger_->lost(p, i);
        cloud.removeParticle(i);
        ++nLost;
    }
    nChecked_ = min(nChecked_, p.nOwned());
    if (nLost > 0 && nWarnings_ < maxWarnings)
    {
        ++nWarnings_;
        WarningInFunction
            << nLost << " particle(s) left " << where.c_str() << " at t = "
            << t << " s away from any outlet: removed and counted as lost ("
            << ledger_->nLostTotal() << " lost so far)" << first.str().c_str()
            << (nWarnings_ == maxWarnings
                ? "\n    Further losses are only counted in the summary" : "")
            << endl;
    }
    return nLost;
}


void Foam::dem::domainGuard::updateWalls(demCloud& cloud)
{
    const PtrList<wall>& walls = cloud.walls();
    const particleStore& p = cloud.particles();
    const scalar t = cloud.time();
    if (wallActive_.size() != size_t(walls.size()))
    {
        wallActive_.assign(walls.size(), -1);
        exempt_.assign(walls.size(), {});
    }
    forAll(walls, k)
    {
        const wall& w = walls[k];
        if (!w.oneSided()) continue;
        const bool on = w.active(t);
        if (!on)
        {
            exempt_[k].clear();
        }
        else if (wallActive_[k] != 1)
        {
            // Switched on since the last check: the particles checked so
            // far that are behind it stay; at the first check, only a
            // wall switched on before the start (a restart) exempts, and
            // only the particles present at the start
            const bool first = wallActive_[k] < 0;
            const label n =
                first
              ? (w.activeFrom() > -unbounded && w.activeFrom() < t ? nPresent_ : 0)
              : min(nChecked_, p.nOwned());
            for (label i = 0; i < n; ++i)
            {
                if (w.behind(p.x()[i], 0.5*p.d()[i])) exempt_[k].insert(p.id()[i]);
            }
        }
        wallActive_[k] = on;
    }
}


const Foam::dem::wall* Foam::dem::domainGuard::behindWall
(
    const demCloud& cloud,
    const label i
) const
{
    const particleStore& p = cloud.particles();
    const PtrList<wall>& walls = cloud.walls();
    forAll(walls, k)
    {
        const wall& w = walls[k];
        if
        (
            wallActive_[k] == 1
         && w.behind(p.x()[i], 0.5*p.d()[i])
         && !exempt_[k].count(p.id()[i])
        )
        {
            return &w;
        }
    }
    return nullptr;
}


void Foam::dem::domainGuard::preStep(demCloud& cloud)
{
    const particleStore& p = cloud.particles();
    const scalar t = cloud.time();
    updateWalls(cloud);
    DynamicList<label> prims;
    DynamicList<wallContactPoint> touching;
    for (label i = nChecked_; i < p.nOwned(); ++i)
    {
        const point& x = p.x()[i];
        if (claimed(x, t)) continue;
        const bool inBox = box_.contains(x);
        if (!inBox || (inside_ && !inside_(x)))
        {
            FatalErrorInFunction
                << "Particle id " << label(p.id()[i]) << " ("
                << cloud.materials().name(p.phase()[i]) << ", d "
                << p.d()[i] << " m) was placed at " << x << " at t = " << t
                << " s, outside " << (inBox ? "the mesh" : where_.c_str())
                << nl << "    An injection's fill region or inflow slab, or "
                << "the initialPacking offset, lies partly or wholly "
                << "outside the domain" << exit(FatalError);
        }
        if (const wall* w = behindWall(cloud, i))
        {
            FatalErrorInFunction
                << "Particle id " << label(p.id()[i]) << " ("
                << cloud.materials().name(p.phase()[i]) << ", d "
                << p.d()[i] << " m) was placed at " << x << " at t = " << t
                << " s, wholly behind plane wall " << w->name() << " (on "
                << "the side its normal points away from, outside the "
                << "domain)" << nl << "    An injection's fill region or "
                << "inflow slab, or the initialPacking offset, lies on the "
                << "wrong side of the wall" << exit(FatalError);
        }
        if (i < nPresent_) continue;
        const scalar r = 0.5*p.d()[i];
        for (const wall& w : cloud.walls())
        {
            if (!w.active(t)) continue;
            prims.clear();
            touching.clear();
            w.findCandidates(x, r, prims);
            w.contacts(x, r, prims.cdata(), prims.size(), touching);
            if (!touching.empty())
            {
                FatalErrorInFunction
                    << "Particle id " << label(p.id()[i]) << " ("
                    << cloud.materials().name(p.phase()[i]) << ", d "
                    << p.d()[i] << " m) was placed at " << x << " at t = "
                    << t << " s, overlapping wall " << w.name() << nl
                    << "    An injection's fill region or inflow slab (the "
                    << "patch moved upstream by its thickness, plus a "
                    << "particle radius) crosses the wall" << exit(FatalError);
            }
        }
    }
    nChecked_ = p.nOwned();
    nPresent_ = 0;
    checkedOnce_ = true;
}


void Foam::dem::domainGuard::particlesReceived
(
    demCloud& cloud,
    const label first
)
{
    const label n = cloud.particles().nOwned();
    if (!checkedOnce_)
    {
        if (nPresent_ >= first) nPresent_ = n;
    }
    else if (nChecked_ >= first)
    {
        nChecked_ = n;
    }
}


void Foam::dem::domainGuard::postStep(demCloud& cloud)
{
    const particleStore& p = cloud.particles();
    removeLost
    (
        cloud,
        [&](label i) { return !box_.contains(p.x()[i]); },
        where_
    );
    updateWalls(cloud);
    const PtrList<wall>& walls = cloud.walls();
    DynamicList<label> behind;
    forAll(walls, k)
    {
        const wall& w = walls[k];
        if (wallActive_[k] != 1) continue;
        const std::unordered_set<particleStore::idType>& ex = exempt_[k];
        // One tight pass; the removal pass only when a particle is behind
        behind.clear();
        w.findBehind(p.x(), p.d(), p.nOwned(), behind);
        bool any = false;
        for (const label i : behind) any = any || !ex.count(p.id()[i]);
        if (!any) continue;
        removeLost
        (
            cloud,
            [&](label i)
            {
                return w.behind(p.x()[i], 0.5*p.d()[i]) && !ex.count(p.id()[i]);
            },
            "the domain through plane wall " + w.name()
        );
    }
    nChecked_ = p.nOwned();
}
