/*---------------------------------------------------------------------------*\
Class
    Foam::dem::placementGrid

Description
    Multi-level hash grid of spheres for non-overlapping random placement,
    for any size ratio. Level l has cubic cells of edge
    \f$ h_l = h\, 2^{-l} \f$ (h [m] the largest diameter that will be
    stored or queried); a sphere of diameter d lives on the finest level
    with \f$ h_l \ge d \f$ (at most maxLevels levels). A candidate (x, r)
    overlaps sphere j if \f$ |x - x_j| < r + r_j \f$.

    Every cell keeps its own level's spheres, and the spheres of all finer
    levels whose centres lie in it. A query of radius r on level q (the
    level it would be stored on) tests the own spheres of every coarser
    level in the cells within \f$ r + r_{max,l} \f$ (at most 3 per axis),
    and the spheres of level q and finer in the cells of level q within
    \f$ r + h_q/2 \f$ (at most 3 per axis): the cost per query does not
    grow with the size ratio. Cells are hashed (no dense array): memory is
    proportional to the number of spheres times the levels below each.

SourceFiles
    placementGrid.C
\*---------------------------------------------------------------------------*/
#ifndef dem_placementGrid_H
#define dem_placementGrid_H

#include "vector.H"
#include "boundBox.H"
#include <unordered_map>
#include <vector>
#include <cstdint>

namespace Foam
{
namespace dem
{

class particleStore;

class placementGrid
{
public:

    //- Most levels: a size ratio of 2^19 against h. Smaller spheres go to
    //  the finest level (still exact, more candidates per query)
    static constexpr label maxLevels = 20;

private:

    struct cell
    {
        //- Spheres of this cell's level
        std::vector<label> own;
        //- Spheres of the finer levels with their centre in this cell
        std::vector<label> finer;
    };

    struct level
    {
        scalar h = 0;
        //- Largest radius of the level's own spheres
        scalar rMax = 0;
        std::unordered_map<std::uint64_t, cell> cells;
    };

    //- Coarsest cell edge [m]
    scalar h_;

    std::vector<level> levels_;

    //- Stored centres and radii
    std::vector<vector> x_;
    std::vector<scalar> r_;

    //- Level a sphere of radius r is stored on
    label levelOf(const scalar r) const;

    static std::int64_t cellCoord(const scalar c, const scalar h);
    static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k);

    //- True if (x, r) overlaps a sphere of the lists (own or finer) of
    //  level l's cells within range of x
    bool overlapsOn
    (
        const label l,
        const bool finer,
        const scalar range,
        const vector& x,
        const scalar r
    ) const;

public:

    //- Construct with the coarsest cell edge h [m] (> 0)
    explicit placementGrid(const scalar h);

    //- Add a sphere
    void add(const vector& x, const scalar r);

    //- Add the owned particles of a store whose spheres meet the box
    void addParticles(const particleStore& p, const boundBox& bb);

    //- True if (x, r) overlaps a stored sphere
    bool overlaps(const vector& x, const scalar r) const;

    label size() const { return label(x_.size()); }

    //- Levels in use
    label nLevels() const { return label(levels_.size()); }
};

} // End namespace dem
} // End namespace Foam

#endif
