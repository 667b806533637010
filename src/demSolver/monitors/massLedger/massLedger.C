#include "massLedger.H"
#include "error.H"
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
    mLost_(nPhases, 0)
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
    for (label ph = 0; ph < nPhases_; ++ph)
    {
        if (nInserted_[ph] != nInDomain(p, ph) + nRemoved_[ph] + nLost_[ph])
        {
            return false;
        }
        if (mInserted_[ph] != exactInDomain(p, ph) + mRemoved_[ph] + mLost_[ph])
        {
            return false;
        }
    }
    return true;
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
