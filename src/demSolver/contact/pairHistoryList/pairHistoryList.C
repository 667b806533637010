#include "pairHistoryList.H"
#include <algorithm>

namespace
{
//- Slot of the key (a, b) in a table of 2^bits slots, bits in [1, 63]
inline size_t slotOf
(
    const Foam::dem::pairHistoryList::idType a,
    const Foam::dem::pairHistoryList::idType b,
    const int bits
)
{
    const std::uint64_t h =
        (std::uint64_t(a)*0x9E3779B97F4A7C15ULL ^ std::uint64_t(b))
       *0xC2B2AE3D27D4EB4FULL;
    return size_t(h >> (64 - bits));
}
}


void Foam::dem::pairHistoryList::grow()
{
    entries_.reserve(entries_.size() + entries_.size()/4 + 64);
}


void Foam::dem::pairHistoryList::carry()
{
    label q = 0;
    for (label k = 0; k < label(entries_.size()); ++k)
    {
        entry e = entries_[k];
        if (!e.h.active()) continue;
        if (e.a > e.b)
        {
            std::swap(e.a, e.b);
            e.h.xi = -e.h.xi;
        }
        entries_[q++] = e;
    }
    entries_.resize(q);
    free_.clear();
    slot_.clear();
}


void Foam::dem::pairHistoryList::setCarried(std::vector<entry>&& e)
{
    entries_ = std::move(e);
    free_.clear();
    slot_.clear();
}


void Foam::dem::pairHistoryList::assign
(
    const label n,
    const label* pr,
    const idType* id
)
{
    slot_.assign(n, -1);
    free_.clear();
    assignBytes_ = 0;
    const label nOld = label(entries_.size());
    if (nOld == 0) return;

    // The carried entries by key in an open-addressing table at most half
    // full; of entries with the same key the last one is kept
    int bits = 1;
    while ((size_t(1) << bits) < 2*size_t(nOld)) ++bits;
    const size_t mask = (size_t(1) << bits) - 1;
    std::vector<label> table(mask + 1, -1);
    auto same = [this](const label e, const idType a, const idType b)
    {
        return entries_[e].a == a && entries_[e].b == b;
    };
    for (label e = 0; e < nOld; ++e)
    {
        const idType a = entries_[e].a, b = entries_[e].b;
        size_t s = slotOf(a, b, bits);
        while (table[s] >= 0 && !same(table[s], a, b)) s = (s + 1) & mask;
        table[s] = e;
    }

    // Each new pair's entry, numbered in pair order
    std::vector<label> dst(nOld, -1);
    label q = 0;
    for (label k = 0; k < n; ++k)
    {
        const idType a = id[pr[2*k]], b = id[pr[2*k + 1]];
        const idType lo = min(a, b), hi = max(a, b);
        for (size_t s = slotOf(lo, hi, bits); table[s] >= 0; s = (s + 1) & mask)
        {
            if (same(table[s], lo, hi))
            {
                dst[table[s]] = q;
                slot_[k] = q++;
                break;
            }
        }
    }
    assignBytes_ = (table.capacity() + dst.capacity())*sizeof(label);
    std::vector<label>().swap(table);

    // In place: the entry at i goes to dst[i] (each swap puts one entry in
    // its place for good; dropped entries, dst -1, end up past q)
    for (label i = 0; i < nOld; ++i)
    {
        while (dst[i] >= 0 && dst[i] != i)
        {
            const label j = dst[i];
            std::swap(entries_[i], entries_[j]);
            std::swap(dst[i], dst[j]);
        }
    }
    entries_.resize(q);

    // Each entry as seen from its pair's first particle
    for (label k = 0; k < n; ++k)
    {
        const label e = slot_[k];
        if (e >= 0 && entries_[e].a != id[pr[2*k]])
        {
            std::swap(entries_[e].a, entries_[e].b);
            entries_[e].h.xi = -entries_[e].h.xi;
        }
    }

    // Room for new contacts, without more than half the entries spare
    if (entries_.capacity() > size_t(q + q/2 + 64))
    {
        std::vector<entry> v;
        v.reserve(q + q/8 + 64);
        v.assign(entries_.begin(), entries_.end());
        entries_.swap(v);
    }
}
