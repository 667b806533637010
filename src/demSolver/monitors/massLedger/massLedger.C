#include "massLedger.H"
#include "error.H"
#include "byteExchange.H"
#include "PstreamReduceOps.H"
#include <algorithm>
#include <cmath>

namespace
{
    //- 2^100
    const Foam::scalar scale = std::ldexp(1.0, 100);
}


Foam::dem::massLedger::massLedger(const label nPhases)
:
    nPhases_(nPhases),
    nInserted_(nPhases, 0),
    nRemoved_(nPhases, 0),
    mInserted_(nPhases, 0),
    mRemoved_(nPhases, 0),
    nLost_(nPhases, 0),
    mLost_(nPhases, 0),
    syncedN_(3*nPhases, 0),
    syncedM_(3*nPhases, 0),
    syncedEvents_(0)
{}


Foam::dem::massLedger::exactMass Foam::dem::massLedger::toExact
(
    const scalar m
)
{
    return exactMass(m*scale);
}


Foam::scalar Foam::dem::massLedger::toScalar(const exactMass m)
{
    return scalar(m)/scale;
}


void Foam::dem::massLedger::addExisting(const particleStore& p)
{
    for (label i = 0; i < p.nOwned(); ++i)
    {
        inserted(p.phase()[i], p.m()[i]);
    }
}


void Foam::dem::massLedger::inserted(const label phase, const scalar m)
{
    ++nInserted_[phase];
    mInserted_[phase] += toExact(m);
}


void Foam::dem::massLedger::removed
(
    const scalar time,
    const particleStore& p,
    const label i
)
{
    const label ph = p.phase()[i];
    ++nRemoved_[ph];
    mRemoved_[ph] += toExact(p.m()[i]);
    events_.push_back({time, p.id()[i], ph, p.d()[i], p.m()[i]});
}


void Foam::dem::massLedger::lost(const particleStore& p, const label i)
{
    const label ph = p.phase()[i];
    ++nLost_[ph];
    mLost_[ph] += toExact(p.m()[i]);
}


void Foam::dem::massLedger::setLost
(
    const std::vector<label>& nLost,
    const std::vector<exactMass>& mLost
)
{
    if (label(nLost.size()) != nPhases_ || label(mLost.size()) != nPhases_)
    {
        FatalErrorInFunction
            << "Lost-particle state for " << nLost.size() << " phases, the "
            << "ledger has " << nPhases_ << abort(FatalError);
    }
    nLost_ = nLost;
    mLost_ = mLost;
}


Foam::label Foam::dem::massLedger::nLostTotal() const
{
    label n = 0;
    for (const label k : nLost_) n += k;
    return n;
}


Foam::scalar Foam::dem::massLedger::massLost(const label ph) const
{
    return toScalar(mLost_[ph]);
}


Foam::scalar Foam::dem::massLedger::massInserted(const label ph) const
{
    return toScalar(mInserted_[ph]);
}


Foam::scalar Foam::dem::massLedger::massRemoved(const label ph) const
{
    return toScalar(mRemoved_[ph]);
}


Foam::label Foam::dem::massLedger::nInDomain
(
    const particleStore& p,
    const label ph
)
{
    label n = 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (p.phase()[i] == ph) ++n;
    }
    return n;
}


Foam::dem::massLedger::exactMass Foam::dem::massLedger::exactInDomain
(
    const particleStore& p,
    const label ph
)
{
    exactMass m = 0;
    for (label i = 0; i < p.nOwned(); ++i)
    {
        if (p.phase()[i] == ph) m += toExact(p.m()[i]);
    }
    return m;
}


bool Foam::dem::massLedger::balanced(const particleStore& p) const
{
    bool ok = true;
    for (label ph = 0; ph < nPhases_; ++ph)
    {
        const label n = nInDomainAll(p, ph);
        const exactMass m = exactInDomainAll(p, ph);
        if (nInserted_[ph] != n + nRemoved_[ph] + nLost_[ph]) ok = false;
        if (mInserted_[ph] != m + mRemoved_[ph] + mLost_[ph]) ok = false;
    }
    return ok;
}


Foam::label Foam::dem::massLedger::nInDomainAll
(
    const particleStore& p,
    const label ph
)
{
    label n = nInDomain(p, ph);
    if (Pstream::parRun()) Foam::reduce(n, sumOp<label>());
    return n;
}


Foam::dem::massLedger::exactMass Foam::dem::massLedger::exactInDomainAll
(
    const particleStore& p,
    const label ph
)
{
    exactMass m = exactInDomain(p, ph);
    if (!Pstream::parRun()) return m;
    std::vector<char> buf;
    byteExchange::append(buf, m);
    m = 0;
    for (const std::vector<char>& b : byteExchange::allGather(buf))
    {
        const char* pos = b.data();
        m += byteExchange::take<exactMass>(pos);
    }
    return m;
}


std::vector<Foam::label> Foam::dem::massLedger::counts() const
{
    std::vector<label> c(nInserted_);
    c.insert(c.end(), nRemoved_.begin(), nRemoved_.end());
    c.insert(c.end(), nLost_.begin(), nLost_.end());
    return c;
}


std::vector<Foam::dem::massLedger::exactMass>
Foam::dem::massLedger::masses() const
{
    std::vector<exactMass> m(mInserted_);
    m.insert(m.end(), mRemoved_.begin(), mRemoved_.end());
    m.insert(m.end(), mLost_.begin(), mLost_.end());
    return m;
}


void Foam::dem::massLedger::sync()
{
    std::vector<label> n(counts());
    std::vector<exactMass> m(masses());
    if (Pstream::parRun())
    {
        // This processor's bookings since the last sync, and its events
        std::vector<char> buf;
        for (size_t k = 0; k < n.size(); ++k)
        {
            byteExchange::append(buf, label(n[k] - syncedN_[k]));
            byteExchange::append(buf, exactMass(m[k] - syncedM_[k]));
        }
        for (size_t k = syncedEvents_; k < events_.size(); ++k)
        {
            byteExchange::append(buf, events_[k]);
        }
        n = syncedN_;
        m = syncedM_;
        events_.resize(syncedEvents_);
        for (const std::vector<char>& b : byteExchange::allGather(buf))
        {
            const char* pos = b.data();
            for (size_t k = 0; k < n.size(); ++k)
            {
                n[k] += byteExchange::take<label>(pos);
                m[k] += byteExchange::take<exactMass>(pos);
            }
            while (pos < b.data() + b.size())
            {
                events_.push_back(byteExchange::take<event>(pos));
            }
        }
        const label nPh = nPhases_;
        for (label ph = 0; ph < nPh; ++ph)
        {
            nInserted_[ph] = n[ph];
            nRemoved_[ph] = n[nPh + ph];
            nLost_[ph] = n[2*nPh + ph];
            mInserted_[ph] = m[ph];
            mRemoved_[ph] = m[nPh + ph];
            mLost_[ph] = m[2*nPh + ph];
        }
    }
    std::stable_sort
    (
        events_.begin() + syncedEvents_, events_.end(),
        [](const event& a, const event& b)
        {
            return a.time < b.time || (a.time == b.time && a.id < b.id);
        }
    );
    markSynced();
}


void Foam::dem::massLedger::markSynced()
{
    syncedN_ = counts();
    syncedM_ = masses();
    syncedEvents_ = events_.size();
}


void Foam::dem::massLedger::setState
(
    const std::vector<label>& nInserted,
    const std::vector<label>& nRemoved,
    const std::vector<exactMass>& mInserted,
    const std::vector<exactMass>& mRemoved,
    const std::vector<event>& events
)
{
    if
    (
        label(nInserted.size()) != nPhases_ || label(nRemoved.size()) != nPhases_
     || label(mInserted.size()) != nPhases_ || label(mRemoved.size()) != nPhases_
    )
    {
        FatalErrorInFunction
            << "Ledger state for " << nInserted.size() << " phases, the ledger"
            << " has " << nPhases_ << abort(FatalError);
    }
    nInserted_ = nInserted;
    nRemoved_ = nRemoved;
    mInserted_ = mInserted;
    mRemoved_ = mRemoved;
    events_ = events;
}
