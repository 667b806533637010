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


Foam::label Foam::dem::placementGrid::levelOf(const scalar r) const
{
    label l = 0;
    while (l + 1 < maxLevels && 2*r <= 0.5*h_*std::ldexp(1.0, -l)) ++l;
    return l;
}


std::int64_t Foam::dem::placementGrid::cellCoord(const scalar c, const scalar h)
{
    return std::int64_t(std::floor(c/h));
}


std::uint64_t Foam::dem::placementGrid::key
(
    std::int64_t i,
    std::int64_t j,
    std::int64_t k
)
{
    // 21 bits per axis, wrapped: cells 2^21 apart share a hash bucket
    // (more candidates, never a missed overlap: the test is on distances)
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
    const label lx = levelOf(r);
    while (label(levels_.size()) <= lx)
    {
        level lv;
        lv.h = h_*std::ldexp(1.0, -label(levels_.size()));
        levels_.push_back(std::move(lv));
    }
    for (label l = 0; l <= lx; ++l)
    {
        level& lv = levels_[l];
        cell& c = lv.cells
        [
            key
            (
                cellCoord(x.x(), lv.h),
                cellCoord(x.y(), lv.h),
                cellCoord(x.z(), lv.h)
            )
        ];
        if (l == lx)
        {
            c.own.push_back(idx);
            lv.rMax = max(lv.rMax, r);
        }
        else
        {
            c.finer.push_back(idx);
        }
    }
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


bool Foam::dem::placementGrid::overlapsOn
(
    const label l,
    const bool finer,
    const scalar range,
    const vector& x,
    const scalar r
) const
{
    const level& lv = levels_[l];
    const std::int64_t i0 = cellCoord(x.x() - range, lv.h);
    const std::int64_t i1 = cellCoord(x.x() + range, lv.h);
    const std::int64_t j0 = cellCoord(x.y() - range, lv.h);
    const std::int64_t j1 = cellCoord(x.y() + range, lv.h);
    const std::int64_t k0 = cellCoord(x.z() - range, lv.h);
    const std::int64_t k1 = cellCoord(x.z() + range, lv.h);
    for (std::int64_t k = k0; k <= k1; ++k)
    for (std::int64_t j = j0; j <= j1; ++j)
    for (std::int64_t i = i0; i <= i1; ++i)
    {
        const auto it = lv.cells.find(key(i, j, k));
        if (it == lv.cells.end()) continue;
        for (const label n : it->second.own)
        {
            if (magSqr(x - x_[n]) < sqr(r + r_[n])) return true;
        }
        if (!finer) continue;
        for (const label n : it->second.finer)
        {
            if (magSqr(x - x_[n]) < sqr(r + r_[n])) return true;
        }
    }
    return false;
}


bool Foam::dem::placementGrid::overlaps(const vector& x, const scalar r) const
{
    const label nL = label(levels_.size());
    if (nL == 0) return false;
    const label q = min(levelOf(r), nL - 1);
    // Coarser levels: their own spheres, cells within r + rMax
    for (label l = 0; l < q; ++l)
    {
        if (levels_[l].rMax > 0 && overlapsOn(l, false, r + levels_[l].rMax, x, r))
        {
            return true;
        }
    }
    // Level q and finer: every such sphere's centre is in a cell of
    // level q, and its radius is at most that of q's own spheres
    scalar rFine = 0;
    for (label l = q; l < nL; ++l) rFine = max(rFine, levels_[l].rMax);
    return overlapsOn(q, true, r + rFine, x, r);
}
