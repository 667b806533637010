#include "neighbourSearch.H"
#include <algorithm>

Foam::dem::neighbourSearch::neighbourSearch(const scalar skin)
:
    skin_(skin),
    origin_(Zero),
    nCells0_(std::uint64_t(1)),
    nBuilds_(0),
    nCandidates_(0)
{}


std::uint64_t Foam::dem::neighbourSearch::key
(
    const label i, const label j, const label k
) const
{
    // 21 bits per direction: unique for up to 2e6 cells per direction
    return
        (std::uint64_t(i) << 42) | (std::uint64_t(j) << 21) | std::uint64_t(k);
}


Foam::scalar Foam::dem::neighbourSearch::maxDisplacement
(
    const particleStore& p
) const
{
    if (label(x0_.size()) != p.size()) return GREAT;
    scalar m2 = 0;
    const vector* x = p.x();
    for (label i = 0; i < p.size(); ++i)
    {
        m2 = max(m2, magSqr(x[i] - x0_[i]));
    }
    return std::sqrt(m2);
}


bool Foam::dem::neighbourSearch::needsRebuild(const particleStore& p) const
{
    return maxDisplacement(p) > 0.5*skin_;
}


void Foam::dem::neighbourSearch::build(const particleStore& p)
{
    const label n = p.size();
    const vector* x = p.x();
    const scalar* d = p.d();
    x0_.assign(x, x + n);
    pairs_.clear();
    levels_.clear();
    levelOf_.assign(n, 0);
    ++nBuilds_;
    nCandidates_ = 0;
    if (n == 0) return;

    scalar rMin = GREAT;
    boundBox bb(x[0], x[0]);
    for (label i = 0; i < n; ++i)
    {
        rMin = min(rMin, 0.5*d[i]);
        bb.add(x[i]);
    }
    origin_ = bb.min() - vector::uniform(skin_ + SMALL);
    const scalar h0 = 2*rMin + skin_;

    for (label i = 0; i < n; ++i)
    {
        label l = 0;
        while (h0*std::ldexp(1.0, l) < d[i] + skin_) ++l;
        levelOf_[i] = l;
        if (l >= label(levels_.size()))
        {
            const label old = levels_.size();
            levels_.resize(l + 1);
            for (label m = old; m <= l; ++m)
            {
                levels_[m].h = h0*std::ldexp(1.0, m);
                levels_[m].rMax = 0;
            }
        }
        level& lv = levels_[l];
        lv.rMax = max(lv.rMax, 0.5*d[i]);
        const vector rel = (x[i] - origin_)/lv.h;
        lv.cells.push_back
        ({
            key(label(rel.x()), label(rel.y()), label(rel.z())), i
        });
    }
    for (level& lv : levels_)
    {
        std::sort(lv.cells.begin(), lv.cells.end());
    }

    const label nOwned = p.nOwned();
    for (label i = 0; i < n; ++i)
    {
        const scalar ri = 0.5*d[i];
        const label li = levelOf_[i];
        for (label l = li; l < label(levels_.size()); ++l)
        {
            const level& lv = levels_[l];
            if (lv.cells.empty()) continue;
            const scalar c = ri + lv.rMax + skin_;
            const vector lo = (x[i] - origin_ - vector::uniform(c))/lv.h;
            const vector hi = (x[i] - origin_ + vector::uniform(c))/lv.h;
            const label i0 = max(0, label(std::floor(lo.x())));
            const label j0 = max(0, label(std::floor(lo.y())));
            const label k0 = max(0, label(std::floor(lo.z())));
            const label i1 = label(hi.x()), j1 = label(hi.y()), k1 = label(hi.z());
            for (label ci = i0; ci <= i1; ++ci)
            for (label cj = j0; cj <= j1; ++cj)
            {
                const std::uint64_t kLo = key(ci, cj, k0);
                const std::uint64_t kHi = key(ci, cj, k1);
                auto it = std::lower_bound
                (
                    lv.cells.begin(), lv.cells.end(),
                    std::pair<std::uint64_t, label>(kLo, -1)
                );
                for (; it != lv.cells.end() && it->first <= kHi; ++it)
                {
                    const label j = it->second;
                    if (l == li && j <= i) continue;
                    if (i >= nOwned && j >= nOwned) continue;
                    ++nCandidates_;
                    const scalar cut = ri + 0.5*d[j] + skin_;
                    if (magSqr(x[j] - x[i]) < cut*cut)
                    {
                        pairs_.push_back(i);
                        pairs_.push_back(j);
                    }
                }
            }
        }
    }
}


namespace
{
// Spread the low 21 bits of v to every third bit
std::uint64_t spread3(std::uint64_t v)
{
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}
}


Foam::labelList Foam::dem::neighbourSearch::localityOrder
(
    const particleStore& p
) const
{
    const label n = p.nOwned();
    std::vector<std::pair<std::uint64_t, label>> k(n);
    const vector* x = p.x();
    scalar h = GREAT;
    for (label i = 0; i < n; ++i) h = min(h, p.d()[i]);
    h += skin_;
    vector lo = vector::uniform(GREAT);
    for (label i = 0; i < n; ++i) lo = min(lo, x[i]);
    for (label i = 0; i < n; ++i)
    {
        // Morton (Z-order) key of the cell: a space-filling curve
        const vector rel = (x[i] - lo)/h;
        k[i] =
        {
            spread3(std::uint64_t(rel.x()))
          | spread3(std::uint64_t(rel.y())) << 1
          | spread3(std::uint64_t(rel.z())) << 2,
            i
        };
    }
    std::sort(k.begin(), k.end());
    labelList order(n);
    for (label i = 0; i < n; ++i) order[i] = k[i].second;
    return order;
}
