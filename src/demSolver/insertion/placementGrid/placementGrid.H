/*---------------------------------------------------------------------------*\
Class
    Foam::dem::placementGrid

Description
    Hash grid of spheres for non-overlapping random placement. Cells are
    cubes of edge \f$ h \ge d_{max} \f$ [m] (the largest diameter that will
    be stored or queried), so a sphere can only touch spheres in its own
    and the 26 neighbouring cells. A candidate (x, r) overlaps sphere j if
    \f$ |x - x_j| < r + r_j \f$. Cells are hashed (no dense array), so the
    memory is proportional to the number of spheres whatever the extent.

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
    //- Cell edge [m]
    scalar h_;

    //- Stored centres and radii
    std::vector<vector> x_;
    std::vector<scalar> r_;

    //- Sphere indices per hashed cell
    std::unordered_map<std::uint64_t, std::vector<label>> cells_;

    std::int64_t cellCoord(const scalar c) const;
    static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k);

public:

    //- Construct with cell edge h [m] (> 0)
    explicit placementGrid(const scalar h);

    //- Add a sphere
    void add(const vector& x, const scalar r);

    //- Add the owned particles of a store whose spheres meet the box
    void addParticles(const particleStore& p, const boundBox& bb);

    //- True if (x, r) overlaps a stored sphere
    bool overlaps(const vector& x, const scalar r) const;

    label size() const { return label(x_.size()); }
};

} // End namespace dem
} // End namespace Foam

#endif
