/*---------------------------------------------------------------------------*\
Class
    Foam::dem::neighbourSearch

Description
    Verlet pair list built with multi-level linked cells, for polydisperse
    systems of any size ratio.

    Each particle goes to the level l, the size class
    \f$ H_l = H_0 2^l \f$, \f$ H_0 = 2 r_{min} + s \f$ (s the skin), the
    smallest with \f$ 2 r_i + s \le H_l \f$. A level's cells are half its
    largest cutoff \f$ 2 r_{max,l} + s \f$ (all of it where the cells
    would exceed maxCellsPerParticle per particle of the build). A
    particle searches its own level and every coarser one, in the cells
    within \f$ r_i + r_{max,l} + s \f$ of its centre; across levels only
    the smaller particle searches, within a level only the pair (i < j)
    is kept. The stencil is then at most 5 cells wide on every level, so
    the candidates per particle do not grow with the size ratio (Ogarko &
    Luding 2012). Cells are keyed by their integer coordinates and found
    directly (a level of at most maxCellsPerParticle cells per particle:
    a counting sort into the cells and each cell's first entry, the cells
    of every k of an (i, j) column contiguous) or, in a sparser box, by
    binary search in the sorted keys: memory is O(N) whatever the
    domain's extent. Both order a cell's particles by index, so both give
    the same list in the same order. A key is the mixed-radix number
    (i n_y + j) n_z + k of the level's cell counts, 64 bits: the
    particles' bounding box may hold up to 2^63 cells of a level, and
    labelMax along an axis (for example 2e6 cells per axis, or 2e9 along
    a thin column). A box beyond that (a particle escaped far from the
    domain) is a FatalError naming the particle.

    A pair (i, j) is listed once (Newton's third law is applied by the
    caller) when its gap is below the skin. The list stays valid until a
    particle has moved more than s/2 since the build (the caller keeps the
    displacement bound). Between builds only the pairs are held (8 bytes
    a pair); the cells are a build's transient.

SourceFiles
    neighbourSearch.C
\*---------------------------------------------------------------------------*/
#ifndef dem_neighbourSearch_H
#define dem_neighbourSearch_H

#include "particleStore.H"
#include "boundBox.H"
#include <vector>

namespace Foam
{
namespace dem
{

class neighbourSearch
{
    //- Most cells of one level in the bounding box: 64-bit keys
    static constexpr std::uint64_t maxCells = 1ULL << 63;

    //- Most cells along one axis: cell indices are labels
    static constexpr std::uint64_t maxCellsPerAxis = std::uint64_t(labelMax);

    //- Most cells of a directly indexed level per particle of the build
    //  (4 bytes a cell: up to 128 bytes per particle during a build, a
    //  hopper's box holds about 9 finest cells per particle); a sparser
    //  level is searched by binary search in its sorted keys
    static constexpr std::uint64_t maxCellsPerParticle = 32;

    struct level
    {
        scalar h;
        scalar rMax;
        //- Cells along x, y, z over the bounding box
        std::uint64_t n[3];
        //- Sorted (cell key, particle) pairs (during a build; a sparse
        //  level only)
        std::vector<std::pair<std::uint64_t, label>> cells;
        //- A direct level (during a build): its particles by cell, and
        //  the first entry of each cell (nCells + 1 entries)
        std::vector<label> members;
        std::vector<label> first;
        //- Indexed directly (members and first) in the last build
        bool indexed = false;

        bool empty() const { return cells.empty() && members.empty(); }
    };

    scalar skin_;
    std::vector<level> levels_;
    point origin_;
    std::vector<label> pairs_;
    //- Particles of the last build
    label nParticles_;
    //- Bytes of the last build's cells and levels (transient)
    size_t buildBytes_;
    label nBuilds_;
    label nCandidates_;

    //- Key of cell (i, j, k) of a level: mixed radix over the level's
    //  cell counts, ordered by (i, j, k), so the cells (i, j, k0..k1) are
    //  one contiguous range of keys
    static std::uint64_t key
    (
        const level& lv, const label i, const label j, const label k
    )
    {
        return (std::uint64_t(i)*lv.n[1] + std::uint64_t(j))*lv.n[2]
          + std::uint64_t(k);
    }

    //- Sort the particles of each level into its cells (keys: the
    //  particles' cells; levelOf: their levels)
    void sortIntoCells
    (
        const std::vector<std::uint64_t>& keys,
        const std::vector<label>& levelOf,
        const std::vector<label>& nInLevel,
        const label n
    );

    //- Cells of size h over the box along axis d, and in all
    long double cellsAlong
    (
        const boundBox& bb, const scalar h, const direction d
    ) const;
    long double cellsOver(const boundBox& bb, const scalar h) const;

    //- Cell counts of a level over the box; FatalError past the limits
    //  naming the particle farthest from the median position
    void setCells
    (
        level& lv, const boundBox& bb, const particleStore& p
    ) const;

public:

    explicit neighbourSearch(const scalar skin);

    scalar skin() const { return skin_; }
    void setSkin(const scalar s) { skin_ = s; }

    //- Build the pair list
    void build(const particleStore& p);

    //- List each pair of an owned particle and a ghost from the smaller
    //- global id (both processors then evaluate it alike)
    void orientGhostPairs(const particleStore& p);

    //- Remove particle i from the list as particleStore::remove removes
    //- it (particle last takes index i): its pairs are dropped, the
    //- others compacted in order, move(from, to) called for each pair
    //- that changes index and drop(k) for each dropped one (to keep data
    //- aligned with the pairs)
    template<class MovePair, class DropPair>
    void removeParticle
    (
        const label i,
        const label last,
        MovePair move,
        DropPair drop
    )
    {
        const label n = nPairs();
        label q = 0;
        for (label k = 0; k < n; ++k)
        {
            const label a = pairs_[2*k], b = pairs_[2*k + 1];
            if (a == i || b == i)
            {
                drop(k);
                continue;
            }
            pairs_[2*q] = (a == last ? i : a);
            pairs_[2*q + 1] = (b == last ? i : b);
            if (q != k) move(k, q);
            ++q;
        }
        pairs_.resize(2*q);
        --nParticles_;
    }

    //- Number of particles of the last build
    label nParticles() const { return nParticles_; }

    //- Order of the owned particles by the cells of the finest level
    labelList localityOrder(const particleStore& p) const;

    label nPairs() const { return label(pairs_.size()/2); }
    const label* pairs() const { return pairs_.data(); }
    label nLevels() const { return label(levels_.size()); }
    //- Cell size of level l in the last build [m]
    scalar cellSize(const label l) const { return levels_[l].h; }
    //- Whether level l's cells were indexed directly in the last build
    //- (else searched in its sorted keys)
    bool indexed(const label l) const { return levels_[l].indexed; }
    label nBuilds() const { return nBuilds_; }
    //- Candidates examined in the last build (distance tests)
    label nCandidates() const { return nCandidates_; }

    //- Bytes of the lists ("search.<structure>"; "rebuild.cells": the
    //- last build's transient cells), appended to m
    void memoryUsage(memoryList& m) const;
};

} // End namespace dem
} // End namespace Foam

#endif
