#include "demCloud.H"
#include "Pstream.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "PstreamReduceOps.H"
#include "ListOps.H"
#include "byteExchange.H"
#include <unordered_set>

namespace
{

//- Distance from x to a box (0 inside)
Foam::scalar distance(const Foam::point& x, const Foam::boundBox& bb)
{
    Foam::scalar s = 0;
    for (Foam::direction d = 0; d < 3; ++d)
    {
        const Foam::scalar lo = bb.min()[d] - x[d], hi = x[d] - bb.max()[d];
        if (lo > 0) s += lo*lo;
        else if (hi > 0) s += hi*hi;
    }
    return std::sqrt(s);
}

} // End anonymous namespace


void Foam::dem::demCloud::setDomain(const processorDomain& domain)
{
    domain_ = &domain;
    if (Pstream::parRun())
    {
        cell_ = particles_.findField("cell")
          ? &particles_.field<label>("cell")
          : &particles_.addField<label>("cell", "", 0, -1);
    }
    listValid_ = false;
}


Foam::labelList Foam::dem::demCloud::owners(const UList<point>& x) const
{
    const label nProcs = Pstream::nProcs();
    labelList own(x.size(), parallel() ? nProcs : Pstream::myProcNo());
    if (!parallel()) return own;
    const label me = Pstream::myProcNo();
    forAll(x, k)
    {
        label c = -1;
        if (domain_->contains(x[k], c)) own[k] = me;
    }
    Pstream::listCombineGather(own, minEqOp<label>());
    Pstream::listCombineScatter(own);
    // Outside every subdomain: the master keeps it (the guards find it)
    for (label& o : own) if (o == nProcs) o = -1;
    return own;
}


Foam::labelList Foam::dem::demCloud::ownersOfLocal
(
    const UList<point>& x,
    label& nAll
) const
{
    if (!parallel())
    {
        nAll = x.size();
        return owners(x);
    }
    nAll = returnReduce(x.size(), sumOp<label>());
    if (nAll == 0) return labelList();

    // Each point to the processors whose subdomain box holds it: the
    // candidates, a superset of its owner
    const label nProcs = Pstream::nProcs();
    const List<boundBox>& bb = domain_->bounds();
    std::vector<std::vector<char>> out(nProcs);
    std::vector<std::vector<label>> asked(nProcs);
    forAll(x, k)
    {
        for (label q = 0; q < nProcs; ++q)
        {
            if (bb[q].contains(x[k]))
            {
                byteExchange::append(out[q], x[k]);
                asked[q].push_back(k);
            }
        }
    }
    const std::vector<std::vector<char>> in(byteExchange::exchange(out));

    // A byte per point back: 1 if it lies in this subdomain
    std::vector<std::vector<char>> reply(nProcs);
    for (label q = 0; q < nProcs; ++q)
    {
        const char* pos = in[q].data();
        const label n = label(in[q].size()/sizeof(point));
        reply[q].resize(n);
        for (label m = 0; m < n; ++m)
        {
            label c = -1;
            reply[q][m] = domain_->contains(byteExchange::take<point>(pos), c);
        }
    }
    const std::vector<std::vector<char>> claims(byteExchange::exchange(reply));

    // The lowest claiming processor owns it, as owners() decides
    labelList own(x.size(), -1);
    for (label q = 0; q < nProcs; ++q)
    {
        forAll(asked[q], m)
        {
            const label k = asked[q][m];
            if (claims[q][m] && own[k] < 0) own[k] = q;
        }
    }
    return own;
}


Foam::labelList Foam::dem::demCloud::addParticles
(
    const UList<point>& x,
    const UList<vector>& U,
    const UList<scalar>& d,
    const labelUList& phase,
    const UList<vector>& omega
)
{
    labelList own(owners(x));
    labelList index(x.size(), -1);
    const label me = Pstream::myProcNo();
    forAll(x, k)
    {
        const particleStore::idType id = particles_.nextId();
        if (own[k] == me || (own[k] < 0 && Pstream::master()))
        {
            if (phase[k] < 0 || phase[k] >= materials_.nPhases() || d[k] <= 0)
            {
                FatalErrorInFunction
                    << "Bad particle: phase " << phase[k] << ", diameter "
                    << d[k] << abort(FatalError);
            }
            if (particles_.size() != particles_.nOwned())
            {
                particles_.clearGhosts();
            }
            index[k] = particles_.addWithId
            (
                x[k], U[k], omega.size() ? omega[k] : vector::zero, d[k], phase[k],
                materials_.density(phase[k]), id
            );
        }
        particles_.setNextId(id + 1);
    }
    listValid_ = false;
    return index;
}


void Foam::dem::demCloud::migrateNow()
{
    if (parallel() && initialised_) rebuildLists();
}


void Foam::dem::demCloud::syncIds()
{
    if (!Pstream::parRun()) return;
    particleStore::idType next = particles_.nextId();
    Foam::reduce(next, maxOp<particleStore::idType>());
    particles_.setNextId(next);
}


void Foam::dem::demCloud::gatherInBox
(
    const boundBox& bb,
    List<point>& x,
    List<scalar>& d
) const
{
    const particleStore& p = particles_;
    DynamicList<point> xl;
    DynamicList<scalar> dl;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        const scalar r = 0.5*p.d()[i];
        if (distance(p.x()[i], bb) <= r)
        {
            xl.append(p.x()[i]);
            dl.append(p.d()[i]);
        }
    }
    if (!Pstream::parRun())
    {
        x.transfer(xl);
        d.transfer(dl);
        return;
    }
    List<List<point>> xs(Pstream::nProcs());
    List<List<scalar>> ds(Pstream::nProcs());
    xs[Pstream::myProcNo()].transfer(xl);
    ds[Pstream::myProcNo()].transfer(dl);
    Pstream::gatherList(xs);
    Pstream::scatterList(xs);
    Pstream::gatherList(ds);
    Pstream::scatterList(ds);
    x = ListListOps::combine<List<point>>(xs, accessOp<List<point>>());
    d = ListListOps::combine<List<scalar>>(ds, accessOp<List<scalar>>());
}


Foam::scalar Foam::dem::demCloud::maxDiameter() const
{
    scalar dMax = 0;
    for (label i = 0; i < particles_.nOwned(); ++i)
    {
        dMax = max(dMax, particles_.d()[i]);
    }
    if (Pstream::parRun()) Foam::reduce(dMax, maxOp<scalar>());
    return dMax;
}


void Foam::dem::demCloud::migrateParticles
(
    std::vector<pairHistoryList::entry>& pairs
)
{
    particleStore& p = particles_;
    p.clearGhosts();
    ghostSend_.clear();
    ghostFrom_.clear();
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    // Particles no longer in this subdomain, and where they are
    label* cell = cell_->data();
    DynamicList<label> leave;
    DynamicList<point> leaveX;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (!domain_->contains(p.x()[i], cell[i]))
        {
            leave.append(i);
            leaveX.append(p.x()[i]);
        }
    }
    label nAll = 0;
    const labelList own(ownersOfLocal(leaveX, nAll));
    if (nAll == 0) return;

    // Pack each leaver that another processor claims, with the histories
    // of its contacts; a leaver no one claims stays (outside the mesh: the
    // domain guard or the case's loss check removes it)
    std::vector<std::vector<char>> out(nProcs);
    std::unordered_map<particleStore::idType, label> dest;
    for (label k = 0; k < leave.size(); ++k)
    {
        const label q = own[k];
        if (q >= 0 && q != me) dest[p.id()[leave[k]]] = q;
    }
    std::vector<std::vector<std::pair<historyKey, contactHistory>>> pairOut(nProcs), wallOut(nProcs);
    for (const pairHistoryList::entry& e : pairs)
    {
        for (const particleStore::idType id : {e.a, e.b})
        {
            auto it = dest.find(id);
            if (it != dest.end()) pairOut[it->second].push_back({{e.a, e.b}, e.h});
        }
    }
    for (const auto& e : wallCarry_)
    {
        auto it = dest.find(e.first.a);
        if (it != dest.end()) wallOut[it->second].push_back({e.first, e.second});
    }
    std::vector<label> nOut(nProcs, 0);
    std::vector<std::vector<char>> particlesOut(nProcs);
    std::vector<label> gone;
    for (label k = 0; k < leave.size(); ++k)
    {
        const label q = own[k];
        if (q < 0 || q == me) continue;
        p.pack(leave[k], fieldFlag::migrate, particlesOut[q]);
        ++nOut[q];
        gone.push_back(leave[k]);
    }
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me || (!nOut[q] && pairOut[q].empty())) continue;
        std::vector<char>& b = out[q];
        byteExchange::append(b, nOut[q]);
        b.insert(b.end(), particlesOut[q].begin(), particlesOut[q].end());
        for (auto* list : {&pairOut[q], &wallOut[q]})
        {
            byteExchange::append(b, label(list->size()));
            for (const auto& e : *list)
            {
                byteExchange::append(b, e.first.a);
                byteExchange::append(b, e.first.b);
                byteExchange::append(b, e.second);
            }
        }
    }
    const std::vector<std::vector<char>> in(byteExchange::exchange(out));

    // Remove the sent ones, highest index first (removal swaps the last
    // owned particle in)
    std::sort(gone.begin(), gone.end());
    for (auto it = gone.rbegin(); it != gone.rend(); ++it) p.remove(*it);

    label nIn = 0;
    const label first = p.nOwned();
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me || in[q].empty()) continue;
        const char* pos = in[q].data();
        const label n = byteExchange::take<label>(pos);
        for (label k = 0; k < n; ++k) p.unpackOwned(pos);
        nIn += n;
        // Pair histories after this processor's (the last of a key is
        // taken), keyed from the smaller id as the sender's carry is
        const label np = byteExchange::take<label>(pos);
        for (label k = 0; k < np; ++k)
        {
            pairHistoryList::entry e;
            e.a = byteExchange::take<particleStore::idType>(pos);
            e.b = byteExchange::take<particleStore::idType>(pos);
            e.h = byteExchange::take<contactHistory>(pos);
            pairs.push_back(e);
        }
        const label nw = byteExchange::take<label>(pos);
        for (label k = 0; k < nw; ++k)
        {
            historyKey key;
            key.a = byteExchange::take<particleStore::idType>(pos);
            key.b = byteExchange::take<particleStore::idType>(pos);
            wallCarry_[key] = byteExchange::take<contactHistory>(pos);
        }
    }
    nMigrated_ += nIn;
    if (nIn > 0)
    {
        for (cloudFunction& cf : functions_) cf.particlesReceived(*this, first);
    }
}


void Foam::dem::demCloud::exchangeGhosts()
{
    particleStore& p = particles_;
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const List<boundBox>& bounds = domain_->bounds();
    scalar rMax = 0.5*maxDiameter();
    const scalar skin = search_.skin();

    ghostSend_.assign(nProcs, std::vector<label>());
    std::vector<std::vector<char>> out(nProcs);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me) continue;
        std::vector<label>& send = ghostSend_[q];
        for (label i = 0; i < p.nOwned(); ++i)
        {
            if (distance(p.x()[i], bounds[q]) < 0.5*p.d()[i] + rMax + skin)
            {
                send.push_back(i);
            }
        }
        out[q].reserve(send.size()*p.packedSize(fieldFlag::ghost));
        for (const label i : send) p.pack(i, fieldFlag::ghost, out[q]);
    }
    const std::vector<std::vector<char>> in(byteExchange::exchange(out));
    ghostFrom_.assign(nProcs + 1, p.nOwned());
    for (label q = 0; q < nProcs; ++q)
    {
        ghostFrom_[q] = p.size();
        if (q == me) continue;
        const char* pos = in[q].data();
        const char* end = pos + in[q].size();
        while (pos < end) p.unpackGhost(pos);
    }
    ghostFrom_[nProcs] = p.size();
}


void Foam::dem::demCloud::refreshGhosts()
{
    // Both sides know the sizes (the ghost lists of the last build): plain
    // non-blocking point-to-point messages, no size exchange
    particleStore& p = particles_;
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    const size_t entry = p.packedSize(fieldFlag::refresh);
    refreshOut_.resize(nProcs);
    refreshIn_.resize(nProcs);
    const label start = UPstream::nRequests();
    for (label q = 0; q < nProcs; ++q)
    {
        const label nIn = ghostFrom_[q + 1] - ghostFrom_[q];
        if (q == me || !nIn) continue;
        refreshIn_[q].resize(nIn*entry);
        UIPstream::read
        (
            UPstream::commsTypes::nonBlocking, q, refreshIn_[q].data(),
            std::streamsize(refreshIn_[q].size())
        );
    }
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me || ghostSend_[q].empty()) continue;
        std::vector<char>& b = refreshOut_[q];
        b.clear();
        for (const label i : ghostSend_[q]) p.pack(i, fieldFlag::refresh, b);
        UOPstream::write
        (
            UPstream::commsTypes::nonBlocking, q, b.data(),
            std::streamsize(b.size())
        );
    }
    UPstream::waitRequests(start);
    for (label q = 0; q < nProcs; ++q)
    {
        if (q == me) continue;
        const char* pos = refreshIn_[q].data();
        for (label i = ghostFrom_[q]; i < ghostFrom_[q + 1]; ++i)
        {
            p.unpackInto(i, fieldFlag::refresh, pos);
        }
    }
}
