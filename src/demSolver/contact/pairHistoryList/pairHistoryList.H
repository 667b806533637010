/*---------------------------------------------------------------------------*\
Class
    Foam::dem::pairHistoryList

Description
    The histories of the particle-particle contacts of a pair list: one
    entry (the contactHistory and the two particles' global ids) per
    contact, and per listed pair the index of its entry (-1: none). Most
    listed pairs are apart (5.2 listed pairs and 2.3 contacts per particle
    in a packed bed), so this takes 4 bytes per listed pair and 56 per
    contact where a history per listed pair took 56 per listed pair.

    A listed pair that comes into contact takes an entry (a released one
    first, else a new one at the end); a contact that ends releases it.
    At a list rebuild, carry() keeps the entries of the active contacts,
    keyed from the smaller id (the spring as seen from it), and assign()
    gives them to the pairs of the new list, oriented as those pairs are
    and permuted in place into the new list's order (no second copy of the
    entries).

SourceFiles
    pairHistoryList.C
\*---------------------------------------------------------------------------*/
#ifndef dem_pairHistoryList_H
#define dem_pairHistoryList_H

#include "contactHistory.H"
#include "particleStore.H"
#include <vector>

namespace Foam
{
namespace dem
{

class pairHistoryList
{
public:

    typedef particleStore::idType idType;

    //- A contact's history and its particles' ids (the spring as seen
    //- from a)
    struct entry
    {
        contactHistory h;
        idType a;
        idType b;
    };

private:

    //- Per listed pair: its entry, -1 if none
    std::vector<label> slot_;

    //- The entries (released ones included until the next build)
    std::vector<entry> entries_;

    //- Released entries, reused first
    std::vector<label> free_;

    //- Transient bytes of the last assign()
    size_t assignBytes_ = 0;

    //- Room for a quarter more entries (a doubling would leave up to
    //- half of them spare)
    void grow();

public:

    pairHistoryList() = default;

    // Access

        label nPairs() const { return label(slot_.size()); }
        label nEntries() const { return label(entries_.size()); }

        //- Per listed pair: its entry, -1 if none
        label* slots() { return slot_.data(); }
        const label* slots() const { return slot_.data(); }

        //- The entries (valid until the next newEntry)
        entry* entries() { return entries_.data(); }
        const entry* entries() const { return entries_.data(); }

        //- The history of listed pair k (a default one if it has none)
        const contactHistory& history(const label k) const
        {
            static const contactHistory none;
            return slot_[k] < 0 ? none : entries_[slot_[k]].h;
        }

        //- The ids of the active contacts' entries of a build in progress
        //- (after carry(), before assign()): migration edits them
        std::vector<entry>& carried() { return entries_; }

    // Contacts (the pair loop)

        //- A new entry for a contact of ids a and b; returns its index
        label newEntry(const idType a, const idType b)
        {
            if (free_.empty())
            {
                if (entries_.size() == entries_.capacity()) grow();
                entries_.push_back({contactHistory(), a, b});
                return label(entries_.size()) - 1;
            }
            const label e = free_.back();
            free_.pop_back();
            entries_[e] = {contactHistory(), a, b};
            return e;
        }

        //- Release entry e (its contact ended)
        void freeEntry(const label e)
        {
            entries_[e].h = contactHistory();
            free_.push_back(e);
        }

    // Removal of a particle (neighbourSearch::removeParticle)

        //- Pair k is dropped: its entry is released
        void dropPair(const label k)
        {
            if (slot_[k] >= 0) freeEntry(slot_[k]);
        }

        //- Pair from takes index to
        void movePair(const label from, const label to)
        {
            slot_[to] = slot_[from];
        }

        //- The list has n pairs (after the drops and moves)
        void resize(const label n) { slot_.resize(n); }

    // Rebuild

        //- Keep the entries of the active contacts only, each keyed from
        //- the smaller id; the pairs are dropped
        void carry();

        //- Entries for a build in progress from a checkpoint (as carry()
        //- leaves them)
        void setCarried(std::vector<entry>&& e);

        //- The new list of n pairs (particle indices pr, 2 per pair) of
        //- particles of ids id: each pair takes its carried entry if there
        //- is one (the last one carried of its key), the others are dropped
        void assign(const label n, const label* pr, const idType* id);

    // Diagnostics

        //- Bytes held (the containers' capacities)
        size_t slotBytes() const { return slot_.capacity()*sizeof(label); }
        size_t entryBytes() const { return entries_.capacity()*sizeof(entry); }
        size_t freeBytes() const { return free_.capacity()*sizeof(label); }

        //- Transient bytes of the last assign() (its hash table and
        //- permutation)
        size_t assignBytes() const { return assignBytes_; }
};

} // End namespace dem
} // End namespace Foam

#endif
