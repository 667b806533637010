/*---------------------------------------------------------------------------*\
Class
    Foam::dem::neighbourSearch

Description
    Verlet pair list built with multi-level linked cells, for polydisperse
    systems of any size ratio.

    Each particle goes to the level l whose cell size
    \f$ h_l = h_0 2^l \f$, \f$ h_0 = 2 r_{min} + s \f$, is the smallest
    with \f$ 2 r_i + s \le h_l \f$ (s the skin). A particle searches its
    own level and every coarser one, in the cells within
    \f$ r_i + r_{max,l} + s \f$ of its centre; across levels only the
    smaller particle searches, within a level only the pair (i < j) is
    kept. The stencil is then at most 3 cells wide on every level, so the
    candidates per particle do not grow with the size ratio (Ogarko &
    Luding 2012). Cells are keyed by their integer coordinates and found
    by binary search in the sorted keys: memory is O(N) whatever the
    domain's extent.

    A pair (i, j) is listed once (Newton's third law is applied by the
    caller) when its gap is below the skin. The list stays valid until a
    particle has moved more than s/2 since the build.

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
    struct level
    {
        scalar h;
        scalar rMax;
        //- Sorted (cell key, particle) pairs
        std::vector<std::pair<std::uint64_t, label>> cells;
    };

    scalar skin_;
    std::vector<level> levels_;
    std::vector<label> levelOf_;
    point origin_;
    FixedList<std::uint64_t, 3> nCells0_;
    std::vector<vector> x0_;
    std::vector<label> pairs_;
    label nBuilds_;
    label nCandidates_;

    std::uint64_t key(const label i, const label j, const label k) const;

public:

    explicit neighbourSearch(const scalar skin);

    scalar skin() const { return skin_; }
    void setSkin(const scalar s) { skin_ = s; }

    //- Largest displacement since the last build [m]
    scalar maxDisplacement(const particleStore& p) const;

    //- True if the list no longer covers every possible contact
    bool needsRebuild(const particleStore& p) const;

    //- Build the pair list
    void build(const particleStore& p);

    //- Order of the owned particles by the cells of the finest level
    labelList localityOrder(const particleStore& p) const;

    label nPairs() const { return label(pairs_.size()/2); }
    const label* pairs() const { return pairs_.data(); }
    label nLevels() const { return label(levels_.size()); }
    label nBuilds() const { return nBuilds_; }
    //- Candidates examined in the last build (distance tests)
    label nCandidates() const { return nCandidates_; }
};

} // End namespace dem
} // End namespace Foam

#endif
