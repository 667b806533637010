#include "placementGrid.H"
#include "particleStore.H"
#include "error.H"
#include <cmath>

Foam::dem::placementGrid::placementGrid(const scalar h)
:
    h_(h)
{
    if (!(h_ > 0))
    {
        FatalErrorInFunction
            << "Cell size " << h_ << " must be > 0" << abort(FatalError);
    }
}


std::int64_t Foam::dem::placementGrid::cellCoord(const scalar c) const
{
    return std::int64_t(std::floor(c/h_));
}


std::uint64_t Foam::dem::placementGrid::key
(
    std::int64_t i,
    std::int64_t j,
    std::int64_t k
)
{
    const std::uint64_t m = (1ULL << 21) - 1;
    return (std::uint64_t(i) & m)
         | ((std::uint64_t(j) & m) << 21)
         | ((std::uint64_t(k) & m) << 42);
}


void Foam::dem::placementGrid::add(const vector& x, const scalar r)
{
    const label idx = label(x_.size());
    x_.push_back(x);
    r_.push_back(r);
    cells_[key(cellCoord(x.x()), cellCoord(x.y()), cellCoord(x.z()))]
        .push_back(idx);
}


void Foam::dem::placementGrid::addParticles
(
    const particleStore& p,
    const boundBox& bb
)
{
    for (label i = 0; i < p.nOwned(); ++i)
    {
        const vector& x = p.x()[i];
        const scalar r = 0.5*p.d()[i];
        bool meets = true;
        for (direction d = 0; d < 3; ++d)
        {
            if (x[d] + r < bb.min()[d] || x[d] - r > bb.max()[d]) meets = false;
        }
        if (meets) add(x, r);
    }
}


bool Foam::dem::placementGrid::overlaps(const vector& x, const scalar r) const
{
    const std::int64_t ci = cellCoord(x.x());
    const std::int64_t cj = cellCoord(x.y());
    const std::int64_t ck = cellCoord(x.z());
    for (std::int64_t k = ck - 1; k <= ck + 1; ++k)
    for (std::int64_t j = cj - 1; j <= cj + 1; ++j)
    for (std::int64_t i = ci - 1; i <= ci + 1; ++i)
    {
        const auto it = cells_.find(key(i, j, k));
        if (it == cells_.end()) continue;
        for (const label n : it->second)
        {
            if (magSqr(x - x_[n]) < sqr(r + r_[n])) return true;
        }
    }
    return false;
}
