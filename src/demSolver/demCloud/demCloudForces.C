#include "demCloud.H"
#include "tangentialSpring.H"
#include "linearSpringDashpot.H"
#include "hertzMindlin.H"
#include "PstreamReduceOps.H"
#include <algorithm>
#include <ctime>
#include <chrono>
#include <typeinfo>

namespace
{
//- Listed pairs per block of the pair loop: a block's particles (about
//- 100 first particles and their neighbours, some 60 kB) stay in the
//- cache between its two passes
constexpr Foam::label pairBlock = 512;

//- Listed pairs ahead whose second particle's position and diameter the
//- distance pass prefetches (about the latency of a memory load over the
//- pass's cost per pair)
constexpr Foam::label pairAhead = 16;

//- Particles from which the pair loop prefetches: a smaller bed (a few MB)
//- stays in the cache, and there the prefetches cost about 4 % (poly50,
//- 5000 beads: 8 of 8 interleaved pairs lost)
constexpr Foam::label prefetchFrom = 10000;

//- A law's evaluate and elasticEnergy called for its exact type (inlined,
//- no virtual call); for the base class contactLaw, the virtual functions
template<class Law>
struct lawCall
{
    static void evaluate
    (
        const Law& law,
        const Foam::dem::contactGeometry& g,
        const Foam::dem::pairCoeffs& c,
        Foam::dem::contactHistory& h,
        const Foam::scalar dt,
        Foam::dem::normalResult& r
    )
    {
        law.Law::evaluate(g, c, h, dt, r);
    }

    static Foam::scalar elasticEnergy
    (
        const Law& law,
        const Foam::scalar delta,
        const Foam::scalar rEff,
        const Foam::dem::pairCoeffs& c
    )
    {
        return law.Law::elasticEnergy(delta, rEff, c);
    }
};

template<>
struct lawCall<Foam::dem::contactLaw>
{
    static void evaluate
    (
        const Foam::dem::contactLaw& law,
        const Foam::dem::contactGeometry& g,
        const Foam::dem::pairCoeffs& c,
        Foam::dem::contactHistory& h,
        const Foam::scalar dt,
        Foam::dem::normalResult& r
    )
    {
        law.evaluate(g, c, h, dt, r);
    }

    static Foam::scalar elasticEnergy
    (
        const Foam::dem::contactLaw& law,
        const Foam::scalar delta,
        const Foam::scalar rEff,
        const Foam::dem::pairCoeffs& c
    )
    {
        return law.elasticEnergy(delta, rEff, c);
    }
};

//- Call loop with the law as its exact type where the loops are
//- instantiated for it (its evaluate inlined), else as contactLaw (its
//- virtual functions)
template<class Loop>
void withLawType(const Foam::dem::contactLaw& law, Loop&& loop)
{
    using namespace Foam::dem;
    if (typeid(law) == typeid(linearSpringDashpot))
    {
        loop(static_cast<const linearSpringDashpot&>(law));
    }
    else if (typeid(law) == typeid(hertzMindlin))
    {
        loop(static_cast<const hertzMindlin&>(law));
    }
    else
    {
        loop(law);
    }
}

//- Remove slot i of a compressed row list (start: offsets, one more than
//- slots) as particleStore::remove does: the last slot's entries take it
template<class T>
void removeSlot
(
    std::vector<Foam::label>& start,
    std::vector<T>& v,
    const Foam::label i
)
{
    const Foam::label last = Foam::label(start.size()) - 2;
    const std::vector<T> moved(v.begin() + start[last], v.end());
    v.resize(start[last]);
    start.pop_back();
    if (i == last) return;
    const Foam::label s0 = start[i], s1 = start[i + 1];
    v.erase(v.begin() + s0, v.begin() + s1);
    v.insert(v.begin() + s0, moved.begin(), moved.end());
    const Foam::label shift = Foam::label(moved.size()) - (s1 - s0);
    for (Foam::label s = i + 1; s < Foam::label(start.size()); ++s)
    {
        start[s] += shift;
    }
}

//- Bytes of a hash map: its nodes (next pointer, value, cached hash,
//- rounded up to glibc's 16-byte chunks with their 8-byte header) and
//- buckets
template<class Map>
size_t mapBytes(const Map& m)
{
    const size_t node =
        sizeof(void*) + sizeof(typename Map::value_type) + sizeof(size_t);
    return m.size()*((node + 8 + 15)/16*16) + m.bucket_count()*sizeof(void*);
}

//- CPU seconds of the calling thread
double threadCpu()
{
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}
}


void Foam::dem::demCloud::rebuildLists()
{
    const double cpu0 = profile_ ? threadCpu() : 0;
    particleStore& p = particles_;

    // Keep the active pair histories, keyed by global ids
    pairHist_.carry();

    // Wall histories by key: the indices are about to change. A carry
    // not yet consumed by a force evaluation (two builds in a row) is kept
    if (!wallHist_.empty()) wallCarry_.clear();
    for (const wallHistory& w : wallHist_) wallCarry_[w.key] = w.h;
    wallHist_.clear();
    wallHistStart_.clear();

    auto tComm = std::chrono::steady_clock::now();
    if (parallel()) migrateParticles(pairHist_.carried());
    double comm = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - tComm
    ).count();

    if
    (
        reorderInterval_ > 0
     && (search_.nBuilds() + buildOffset_) % reorderInterval_ == 0
     && p.size() == p.nOwned()
    )
    {
        p.reorder(search_.localityOrder(p));
    }

    tComm = std::chrono::steady_clock::now();
    if (parallel()) exchangeGhosts();
    comm += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - tComm
    ).count();
    commTime_ += comm;
    search_.build(p);
    if (parallel()) search_.orientGhostPairs(p);
    // The carried histories to the new pairs (the spring as seen from a
    // pair's first particle)
    pairHist_.assign(search_.nPairs(), search_.pairs(), p.id());
    buildWallCandidates();
    displacementBound_ = 0;
    listValid_ = true;
    if (profile_) cpu_.lists += threadCpu() - cpu0;
}


void Foam::dem::demCloud::removeFromLists(const label i, const label last)
{
    search_.removeParticle
    (
        i,
        last,
        [this](const label from, const label to)
        {
            pairHist_.movePair(from, to);
        },
        [this](const label k) { pairHist_.dropPair(k); }
    );
    pairHist_.resize(search_.nPairs());
    removeSlot(wallStart_, wallCand_, i);
    if (label(wallHistStart_.size()) == last + 2)
    {
        removeSlot(wallHistStart_, wallHist_, i);
    }
}


void Foam::dem::demCloud::reorderNow()
{
    const label interval = reorderInterval_;
    reorderInterval_ = 1;
    rebuildLists();
    reorderInterval_ = interval;
}


void Foam::dem::demCloud::prepareCheckpoint()
{
    if (!initialised_) return;
    const label interval = reorderInterval_;
    reorderInterval_ = 0;
    rebuildLists();
    reorderInterval_ = interval;
}


Foam::dem::demCloud::engineState Foam::dem::demCloud::checkpointState() const
{
    engineState s;
    s.initialised = initialised_;
    s.time = time_;
    s.step = step_;
    s.deltaT = dt_;
    s.skin = search_.skin();
    s.nBuilds = nBuilds();
    s.displacementBound = displacementBound_;
    // A pair with a ghost is listed on both processors, oriented from the
    // smaller id: the processor owning that particle saves it. Every pair
    // is saved from its smaller id (the spring as seen from it), so the
    // saved state does not depend on the processor count
    const label* pr = search_.pairs();
    const label nOwned = particles_.nOwned();
    const label* slot = pairHist_.slots();
    const pairHistoryList::entry* E = pairHist_.entries();
    for (label k = 0; k < pairHist_.nPairs(); ++k)
    {
        if (slot[k] < 0) continue;
        const pairHistoryList::entry& e = E[slot[k]];
        const contactHistory& h = e.h;
        if (h.active() && pr[2*k] < nOwned)
        {
            const bool flip = e.a > e.b;
            s.pairIds.push_back(flip ? e.b : e.a);
            s.pairIds.push_back(flip ? e.a : e.b);
            s.pairXi.push_back(flip ? -h.xi : h.xi);
            s.pairState.push_back(h.state);
            s.pairDv.push_back(h.dv);
        }
    }
    // Wall histories: the carry (after a rebuild) and the indexed ones,
    // sorted by key so that the file does not depend on hashing order
    typedef std::pair<historyKey, contactHistory> keyed;
    std::vector<keyed> w(wallCarry_.begin(), wallCarry_.end());
    for (const wallHistory& h : wallHist_)
    {
        if (!wallCarry_.count(h.key)) w.push_back({h.key, h.h});
    }
    std::sort
    (
        w.begin(), w.end(),
        [](const keyed& p, const keyed& q)
        {
            return p.first.a < q.first.a
                || (p.first.a == q.first.a && p.first.b < q.first.b);
        }
    );
    for (const auto& e : w)
    {
        const particleStore::idType wi = e.first.b >> 40;
        s.wallIds.push_back(e.first.a);
        s.wallIndex.push_back(label(wi));
        s.wallFeature.push_back(label(e.first.b - (wi << 40)));
        s.wallXi.push_back(e.second.xi);
        s.wallState.push_back(e.second.state);
        s.wallDv.push_back(e.second.dv);
    }
    return s;
}


void Foam::dem::demCloud::restoreCheckpoint(const engineState& s)
{
    time_ = s.time;
    step_ = s.step;
    listValid_ = false;
    if (!s.initialised)
    {
        return;
    }
    dt_ = s.deltaT;
    search_.setSkin(s.skin);
    // Normal state missing (an older state): in contact
    auto at = [](const auto& v, const size_t k)
    {
        return k < v.size() ? v[k] : 0;
    };
    std::vector<pairHistoryList::entry> pairs(s.pairXi.size());
    for (size_t k = 0; k < s.pairXi.size(); ++k)
    {
        pairs[k] =
        {
            {s.pairXi[k], at(s.pairDv, k), at(s.pairState, k)},
            s.pairIds[2*k],
            s.pairIds[2*k + 1]
        };
    }
    pairHist_.setCarried(std::move(pairs));
    wallHist_.clear();
    wallHistStart_.clear();
    wallCarry_.clear();
    for (size_t k = 0; k < s.wallIds.size(); ++k)
    {
        const historyKey key
        {
            s.wallIds[k],
            (particleStore::idType(s.wallIndex[k]) << 40) + s.wallFeature[k]
        };
        wallHist_.push_back
        (
            {key, {s.wallXi[k], at(s.wallDv, k), at(s.wallState, k)}}
        );
    }
    const label interval = reorderInterval_;
    reorderInterval_ = 0;
    rebuildLists();
    reorderInterval_ = interval;
    buildOffset_ = s.nBuilds - search_.nBuilds();
    displacementBound_ = s.displacementBound;
    initialised_ = true;
}


void Foam::dem::demCloud::buildWallCandidates()
{
    const particleStore& p = particles_;
    const label n = p.nOwned();
    wallStart_.assign(n + 1, 0);
    wallCand_.clear();
    wallDisp0_.resize(walls_.size());
    forAll(walls_, wi)
    {
        wallDisp0_[wi] = walls_[wi].displacement();
    }
    scalar maxRange = 0;
    for (label i = 0; i < n; ++i)
    {
        maxRange = max(maxRange, 0.5*p.d()[i] + search_.skin());
    }
    if (Pstream::parRun()) Foam::reduce(maxRange, maxOp<scalar>());
    for (wall& w : walls_) w.setSearchRange(maxRange);

    DynamicList<label> prims;
    for (label i = 0; i < n; ++i)
    {
        const scalar range = 0.5*p.d()[i] + search_.skin();
        forAll(walls_, wi)
        {
            if (!walls_[wi].active(time_) && walls_[wi].activeUntil() <= time_)
            {
                continue;
            }
            prims.clear();
            walls_[wi].findCandidates(p.x()[i], range, prims);
            for (const label pm : prims) wallCand_.push_back({wi, pm});
        }
        wallStart_[i + 1] = label(wallCand_.size());
    }
}


bool Foam::dem::demCloud::wallsMovedTooFar() const
{
    forAll(walls_, wi)
    {
        if
        (
            wi >= label(wallDisp0_.size())
         || mag(walls_[wi].displacement() - wallDisp0_[wi])
          > 0.5*search_.skin()
        )
        {
            return true;
        }
    }
    return false;
}


void Foam::dem::demCloud::computeForces()
{
    particles_.clearForces();
    maxOverlapRatio_ = 0;
    elasticEnergy_ = 0;
    const double cpu0 = profile_ ? threadCpu() : 0;
    pairForces();
    const double cpu1 = profile_ ? threadCpu() : 0;
    wallForces();
    if (profile_)
    {
        cpu_.pairs += cpu1 - cpu0;
        cpu_.walls += threadCpu() - cpu1;
    }
}


void Foam::dem::demCloud::pairForces()
{
    withLawType(law_(), [this](const auto& law) { pairForcesT(law); });
}


template<class Law>
void Foam::dem::demCloud::pairForcesT(const Law& law)
{
    particleStore& p = particles_;
    const vector* const __restrict__ x = p.x();
    const vector* const __restrict__ U = p.U();
    const vector* const __restrict__ w = p.omega();
    const scalar* const __restrict__ d = p.d();
    const scalar* const __restrict__ m = p.m();
    const label* const __restrict__ ph = p.phase();
    vector* const __restrict__ f = p.f();
    vector* const __restrict__ t = p.t();
    const particleStore::idType* const __restrict__ id = p.id();
    const label* const __restrict__ pr = search_.pairs();
    label* const __restrict__ slot = pairHist_.slots();
    pairHistoryList::entry* hist = pairHist_.entries();
    const label nPairs = search_.nPairs();
    const bool rolling = !rolling_->inactive();
    const bool energy = trackEnergy_;
    const scalar dt = dt_;
    const pairCoeffs* const coeffs = &materials_.pair(0, 0);
    const label nMat = materials_.nMaterials();
    scalar maxRatio = maxOverlapRatio_;
    scalar elastic = elasticEnergy_;

    // In blocks of listed pairs, so that the second pass finds the
    // particles the first one loaded still in the cache
    touching_.resize(min(nPairs, pairBlock));
    const bool prefetch = p.size() >= prefetchFrom;
    label* const __restrict__ touching = touching_.data();
    contactGeometry g;
    normalResult nr;
    for (label k0 = 0; k0 < nPairs; k0 += pairBlock)
    {
        const label k1 = min(nPairs, k0 + pairBlock);

        // The listed pairs in contact, without a branch on the distance:
        // about half of the listed pairs are apart (the skin), and a branch
        // on it would be mispredicted about every other pair. A contact
        // that ended releases its entry (an inactive one, as a law may
        // leave it, stays)
        label nTouching = 0;
        for (label k = k0; k < k1; ++k)
        {
            const label i = pr[2*k], j = pr[2*k + 1];
            if (prefetch)
            {
                // The second particle of a pair some pairs ahead, and this
                // one's data of the contacts' pass
                const label jA = pr[2*min(k + pairAhead, nPairs - 1) + 1];
                __builtin_prefetch(x + jA);
                __builtin_prefetch(d + jA);
                __builtin_prefetch(U + j);
                __builtin_prefetch(w + j);
                __builtin_prefetch(f + j, 1);
                __builtin_prefetch(t + j, 1);
            }
            const bool in =
                magSqr(x[j] - x[i]) < sqr(0.5*d[i] + 0.5*d[j]);
            touching[nTouching] = k;
            nTouching += in;
            // An entry of a pair apart (e | -1 < 0 for a pair in
            // contact): one test of one value, rarely true
            const label e = slot[k];
            if
            (
                __builtin_expect((e | -label(in)) >= 0, 0)
             && hist[e].h.active()
            )
            {
                pairHist_.freeEntry(e);
                slot[k] = -1;
            }
        }

        // The contacts, summed into the particles' forces and torques in
        // list order (the order of the pairs of each particle does not
        // change)
        for (label c = 0; c < nTouching; ++c)
        {
            const label k = touching[c];
            const label i = pr[2*k], j = pr[2*k + 1];
            label e = slot[k];
            if (__builtin_expect(e < 0, 0))
            {
                e = pairHist_.newEntry(id[i], id[j]);
                slot[k] = e;
                hist = pairHist_.entries();
            }
            const vector dx = x[j] - x[i];
            const scalar ri = 0.5*d[i], rj = 0.5*d[j];
            const scalar dist = std::sqrt(magSqr(dx));
            g.setPair
            (
                U[i], w[i], ri, m[i], U[j], w[j], rj, m[j],
                dx*(1/dist), dist
            );
            const pairCoeffs& cij = coeffs[ph[i]*nMat + ph[j]];
            contactHistory& h = hist[e].h;
            lawCall<Law>::evaluate(law, g, cij, h, dt, nr);
            const vector ft = tangentialSpring::force
            (
                h.xi, g, nr.fnLimit, nr.kt, nr.etaT, cij.mu, dt
            );
            const vector F = ft - nr.fn*g.n;
            const vector nxft = g.n ^ ft;
            vector tI = g.armI*nxft;
            vector tJ = g.armJ*nxft;
            if (rolling)
            {
                const vector tr = rolling_->torque(g, nr.fnLimit, cij);
                tI += tr;
                tJ -= tr;
            }
            f[i] += F;
            f[j] -= F;
            t[i] += tI;
            t[j] += tJ;
            // The division only where the ratio may be a new maximum (the
            // margin covers the product's rounding): the same maximum
            const scalar dMin = min(d[i], d[j]);
            if (g.delta > maxRatio*dMin*(1 - 1e-12))
            {
                maxRatio = max(maxRatio, g.delta/dMin);
            }
            if (energy)
            {
                elastic +=
                    lawCall<Law>::elasticEnergy(law, g.delta, g.rEff, cij);
            }
        }
    }
    maxOverlapRatio_ = maxRatio;
    elasticEnergy_ = elastic;
}


void Foam::dem::demCloud::wallForces()
{
    if (walls_.empty()) return;
    withLawType(law_(), [this](const auto& law) { wallForcesT(law); });
}


template<class Law>
void Foam::dem::demCloud::wallForcesT(const Law& law)
{
    particleStore& p = particles_;
    const vector* x = p.x();
    const vector* U = p.U();
    const vector* w = p.omega();
    const scalar* d = p.d();
    const scalar* m = p.m();
    const label* ph = p.phase();
    const particleStore::idType* id = p.id();
    vector* f = p.f();
    vector* t = p.t();
    const bool rolling = !rolling_->inactive();
    const label n = p.nOwned();
    const scalar dt = dt_;
    scalar maxRatio = maxOverlapRatio_;
    scalar elastic = elasticEnergy_;

    wallHistNew_.clear();
    wallHistStartNew_.resize(n + 1);
    const bool carried = !wallCarry_.empty();
    const bool indexed = label(wallHistStart_.size()) == n + 1;
    DynamicList<wallContactPoint> hits;
    DynamicList<label> prims;
    contactGeometry g;
    normalResult nr;
    for (label i = 0; i < n; ++i)
    {
        wallHistStartNew_[i] = label(wallHistNew_.size());
        const label s0 = wallStart_[i], s1 = wallStart_[i + 1];
        if (s0 == s1) continue;
        const scalar ri = 0.5*d[i];
        label s = s0;
        while (s < s1)
        {
            const label wi = wallCand_[s].first;
            prims.clear();
            while (s < s1 && wallCand_[s].first == wi)
            {
                prims.append(wallCand_[s].second);
                ++s;
            }
            const wall& wl = walls_[wi];
            if (!wl.active(time_)) continue;
            hits.clear();
            wl.contacts(x[i], ri, prims.cdata(), prims.size(), hits);
            const pairCoeffs& c = materials_.pair(ph[i], wl.material());
            for (const wallContactPoint& h : hits)
            {
                g.setWall(U[i], w[i], ri, m[i], wl.velocity(), h.n, h.dist);
                const historyKey key
                {
                    id[i], (particleStore::idType(wi) << 40) + h.key
                };
                wallHistNew_.push_back({key, contactHistory()});
                contactHistory& hist = wallHistNew_.back().h;
                if (carried)
                {
                    auto it = wallCarry_.find(key);
                    if (it != wallCarry_.end()) hist = it->second;
                }
                else if (indexed)
                {
                    // The same feature; else, when the sphere touches this
                    // wall at one feature now and touched it at one before
                    // (rolling from a face across an edge onto the next
                    // face), the contact continues with its history
                    label same = -1, onWall = -1, nOnWall = 0;
                    for
                    (
                        label k = wallHistStart_[i];
                        k < wallHistStart_[i + 1];
                        ++k
                    )
                    {
                        if (wallHist_[k].key == key) same = k;
                        if ((wallHist_[k].key.b >> 40) == wi)
                        {
                            onWall = k;
                            ++nOnWall;
                        }
                    }
                    if (same >= 0) hist = wallHist_[same].h;
                    else if (nOnWall == 1 && hits.size() == 1)
                    {
                        hist = wallHist_[onWall].h;
                    }
                }

                lawCall<Law>::evaluate(law, g, c, hist, dt, nr);
                const vector ft = tangentialSpring::force
                (
                    hist.xi, g, nr.fnLimit, nr.kt, nr.etaT, c.mu, dt
                );
                f[i] += ft - nr.fn*g.n;
                t[i] += g.armI*(g.n ^ ft);
                if (rolling)
                {
                    t[i] += rolling_->torque(g, nr.fnLimit, c);
                }
                maxRatio = max(maxRatio, g.delta/d[i]);
                if (trackEnergy_)
                {
                    elastic +=
                        lawCall<Law>::elasticEnergy(law, g.delta, g.rEff, c);
                }
            }
        }
    }
    maxOverlapRatio_ = maxRatio;
    elasticEnergy_ = elastic;
    wallHistStartNew_[n] = label(wallHistNew_.size());
    wallHist_.swap(wallHistNew_);
    wallHistStart_.swap(wallHistStartNew_);
    wallCarry_.clear();
}


Foam::dem::memoryList Foam::dem::demCloud::memoryUsage() const
{
    memoryList m;
    particles_.memoryUsage(m);
    search_.memoryUsage(m);
    m.push_back({"pairs.slots", pairHist_.slotBytes()});
    m.push_back({"pairs.touching", capacityBytes(touching_)});
    m.push_back
    (
        {"pairs.histories", pairHist_.entryBytes() + pairHist_.freeBytes()}
    );
    m.push_back
    (
        {"walls.candidates", capacityBytes(wallStart_) + capacityBytes(wallCand_)}
    );
    m.push_back
    (
        {
            "walls.histories",
            capacityBytes(wallHist_) + capacityBytes(wallHistNew_)
          + capacityBytes(wallHistStart_) + capacityBytes(wallHistStartNew_)
          + mapBytes(wallCarry_)
        }
    );
    size_t buffers = 0;
    for (const auto& v : ghostSend_) buffers += capacityBytes(v);
    for (const auto& v : refreshOut_) buffers += capacityBytes(v);
    for (const auto& v : refreshIn_) buffers += capacityBytes(v);
    m.push_back({"parallel.buffers", buffers});
    m.push_back({"rebuild.carry", pairHist_.assignBytes()});
    return m;
}
