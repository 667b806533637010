#include "neighbourSearch.H"
#include "error.H"
#include <algorithm>

Foam::dem::neighbourSearch::neighbourSearch(const scalar skin)
:
    skin_(skin),
    origin_(Zero),
    nParticles_(0),
    buildBytes_(0),
    nBuilds_(0),
    nCandidates_(0)
{}


long double Foam::dem::neighbourSearch::cellsOver
(
    const boundBox& bb, const scalar h
) const
{
    long double nTotal = 1;
    for (direction d = 0; d < 3; ++d) nTotal *= cellsAlong(bb, h, d);
    return nTotal;
}


long double Foam::dem::neighbourSearch::cellsAlong
(
    const boundBox& bb, const scalar h, const direction d
) const
{
    const scalar span = bb.span()[d] + 2*(skin_ + SMALL);
    return std::floor((long double)(span)/h) + 1;
}


void Foam::dem::neighbourSearch::setCells
(
    level& lv, const boundBox& bb, const particleStore& p
) const
{
    long double nTotal = 1, nAxis = 1;
    for (direction d = 0; d < 3; ++d)
    {
        const long double nd = cellsAlong(bb, lv.h, d);
        nAxis = std::max(nAxis, nd);
        nTotal *= nd;
        lv.n[d] = nd < (long double)(maxCellsPerAxis)
            ? std::uint64_t(nd) : maxCellsPerAxis;
    }
    if
    (
        nTotal >= (long double)(maxCells)
     || nAxis >= (long double)(maxCellsPerAxis)
    )
    {
        // Name the particle farthest from the median position: the one
        // that escaped
        const label n = p.size();
        point med;
        for (direction d = 0; d < 3; ++d)
        {
            std::vector<scalar> c(n);
            for (label i = 0; i < n; ++i) c[i] = p.x()[i][d];
            std::nth_element(c.begin(), c.begin() + n/2, c.end());
            med[d] = c[n/2];
        }
        label far = 0;
        for (label i = 0; i < n; ++i)
        {
            if (magSqr(p.x()[i] - med) > magSqr(p.x()[far] - med)) far = i;
        }
        FatalErrorInFunction
            << "The linked cells of " << lv.h << " m (the level's largest "
            << "2 r + skin, or half of it) hold at most 2^63 cells in all and "
            << maxCellsPerAxis << " along an axis (64-bit keys, label "
            << "cell indices); the particles' bounding box " << bb
            << " would need " << double(nTotal) << " cells, "
            << double(nAxis) << " along one axis." << nl
            << "    Particle " << far << " at " << p.x()[far]
            << " stretches the box (has it escaped the domain? remove "
            << "escaped particles with an outlet)" << abort(FatalError);
    }
}


void Foam::dem::neighbourSearch::sortIntoCells
(
    const std::vector<std::uint64_t>& keys,
    const std::vector<label>& levelOf,
    const std::vector<label>& nInLevel,
    const label n
)
{
    forAll(levels_, l)
    {
        level& lv = levels_[l];
        const std::uint64_t nCells = lv.n[0]*lv.n[1]*lv.n[2];
        if (nInLevel[l] == 0) continue;
        if (nCells <= maxCellsPerParticle*std::uint64_t(n))
        {
            // Counting sort: each cell's entries in particle order
            lv.first.assign(nCells + 1, 0);
            lv.members.resize(nInLevel[l]);
            lv.indexed = true;
        }
        else
        {
            lv.cells.reserve(nInLevel[l]);
        }
    }
    for (label i = 0; i < n; ++i)
    {
        level& lv = levels_[levelOf[i]];
        if (lv.indexed)
        {
            ++lv.first[keys[i] + 1];
        }
        else
        {
            lv.cells.push_back({keys[i], i});
        }
    }
    for (level& lv : levels_)
    {
        if (lv.indexed)
        {
            for (size_t c = 1; c < lv.first.size(); ++c)
            {
                lv.first[c] += lv.first[c - 1];
            }
        }
        else
        {
            std::sort(lv.cells.begin(), lv.cells.end());
        }
    }
    // Scatter through each cell's next free entry (first[c], then shifted
    // back by one cell)
    for (label i = 0; i < n; ++i)
    {
        level& lv = levels_[levelOf[i]];
        if (lv.indexed) lv.members[lv.first[keys[i]]++] = i;
    }
    for (level& lv : levels_)
    {
        if (!lv.indexed) continue;
        for (size_t c = lv.first.size() - 1; c > 0; --c)
        {
            lv.first[c] = lv.first[c - 1];
        }
        lv.first[0] = 0;
    }
}


void Foam::dem::neighbourSearch::build(const particleStore& p)
{
    const label n = p.size();
    const vector* x = p.x();
    const scalar* d = p.d();
    // The pairs' room of the last build is kept (a build of about as many
    // pairs does not reallocate)
    pairs_.clear();
    levels_.clear();
    std::vector<label> levelOf(n, 0);
    nParticles_ = n;
    ++nBuilds_;
    nCandidates_ = 0;
    if (n == 0) return;

    scalar rMin = 0.5*d[0];
    boundBox bb(x[0], x[0]);
    for (label i = 0; i < n; ++i)
    {
        rMin = min(rMin, 0.5*d[i]);
        bb.add(x[i]);
    }
    origin_ = bb.min() - vector::uniform(skin_ + SMALL);
    const scalar h0 = 2*rMin + skin_;

    // Each particle's level (the size class h0 2^l), the levels' largest
    // radii
    std::vector<label> nInLevel;
    std::vector<scalar> rMaxOf;
    for (label i = 0; i < n; ++i)
    {
        label l = 0;
        while (h0*std::ldexp(1.0, l) < d[i] + skin_) ++l;
        levelOf[i] = l;
        if (l >= label(nInLevel.size()))
        {
            nInLevel.resize(l + 1, 0);
            rMaxOf.resize(l + 1, 0);
        }
        ++nInLevel[l];
        rMaxOf[l] = max(rMaxOf[l], 0.5*d[i]);
    }
    // The cells of a level: half its largest cutoff 2 r_max + s where the
    // direct index allows it (a query's box is then (2c + h)^3 instead of
    // (3c)^3 at most, c = r_i + r_max + s), else all of it
    levels_.resize(nInLevel.size());
    forAll(levels_, l)
    {
        level& lv = levels_[l];
        lv.rMax = rMaxOf[l];
        lv.n[0] = lv.n[1] = lv.n[2] = 1;
        if (nInLevel[l] == 0) continue;
        const scalar cut = 2*lv.rMax + skin_;
        lv.h = 0.5*cut;
        if (cellsOver(bb, lv.h) > (long double)(maxCellsPerParticle*n))
        {
            lv.h = cut;
        }
        setCells(lv, bb, p);
    }
    std::vector<std::uint64_t> keys(n);
    for (label i = 0; i < n; ++i)
    {
        const level& lv = levels_[levelOf[i]];
        const vector rel = (x[i] - origin_)/lv.h;
        keys[i] = key(lv, label(rel.x()), label(rel.y()), label(rel.z()));
    }
    sortIntoCells(keys, levelOf, nInLevel, n);
    buildBytes_ = capacityBytes(levelOf) + capacityBytes(keys);
    std::vector<std::uint64_t>().swap(keys);

    const label nOwned = p.nOwned();
    for (label i = 0; i < n; ++i)
    {
        const scalar ri = 0.5*d[i];
        const label li = levelOf[i];
        for (label l = li; l < label(levels_.size()); ++l)
        {
            const level& lv = levels_[l];
            if (lv.empty()) continue;
            const scalar c = ri + lv.rMax + skin_;
            const vector lo = (x[i] - origin_ - vector::uniform(c))/lv.h;
            const vector hi = (x[i] - origin_ + vector::uniform(c))/lv.h;
            const label i0 = max(0, label(std::floor(lo.x())));
            const label j0 = max(0, label(std::floor(lo.y())));
            const label k0 = max(0, label(std::floor(lo.z())));
            // Clamped to the box: a key past the last cell of an axis
            // would alias a cell of the next row
            const label i1 = min(label(hi.x()), label(lv.n[0]) - 1);
            const label j1 = min(label(hi.y()), label(lv.n[1]) - 1);
            const label k1 = min(label(hi.z()), label(lv.n[2]) - 1);
            // Candidate j of cell range (i, j, k0..k1)
            auto test = [&](const label j)
            {
                if (l == li && j <= i) return;
                if (i >= nOwned && j >= nOwned) return;
                ++nCandidates_;
                const scalar cut = ri + 0.5*d[j] + skin_;
                if (magSqr(x[j] - x[i]) < cut*cut)
                {
                    pairs_.push_back(i);
                    pairs_.push_back(j);
                }
            };
            for (label ci = i0; ci <= i1; ++ci)
            for (label cj = j0; cj <= j1; ++cj)
            {
                const std::uint64_t kLo = key(lv, ci, cj, k0);
                const std::uint64_t kHi = key(lv, ci, cj, k1);
                if (lv.indexed)
                {
                    const label e1 = lv.first[kHi + 1];
                    for (label e = lv.first[kLo]; e < e1; ++e)
                    {
                        test(lv.members[e]);
                    }
                    continue;
                }
                auto it = std::lower_bound
                (
                    lv.cells.begin(), lv.cells.end(),
                    std::pair<std::uint64_t, label>(kLo, -1)
                );
                for (; it != lv.cells.end() && it->first <= kHi; ++it)
                {
                    test(it->second);
                }
            }
        }
    }

    // The cells are the build's alone; the pairs keep at most a quarter
    // spare (a vector's doubling leaves up to a half)
    for (level& lv : levels_)
    {
        buildBytes_ +=
            capacityBytes(lv.cells) + capacityBytes(lv.members)
          + capacityBytes(lv.first);
        std::vector<std::pair<std::uint64_t, label>>().swap(lv.cells);
        std::vector<label>().swap(lv.members);
        std::vector<label>().swap(lv.first);
    }
    const size_t nEntries = pairs_.size();
    if (pairs_.capacity() > nEntries + nEntries/4 + 64)
    {
        std::vector<label> v;
        v.reserve(nEntries + nEntries/16 + 64);
        v.assign(pairs_.begin(), pairs_.end());
        pairs_.swap(v);
    }
}


namespace
{
// Morton keys interleave 21 bits per axis (63 bits)
constexpr std::uint64_t mortonMax = (1ULL << 21) - 1;

// Spread the low 21 bits of v to every third bit
std::uint64_t spread3(std::uint64_t v)
{
    v &= mortonMax;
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
    if (n == 0) return labelList();
    scalar h = p.d()[0];
    for (label i = 0; i < n; ++i) h = min(h, p.d()[i]);
    h += skin_;
    vector lo = x[0];
    for (label i = 0; i < n; ++i) lo = min(lo, x[i]);
    // Cells past 2^21 per axis (a box of 2e6 cells) are clamped to the
    // last: only the order's locality suffers, not the lists
    auto cell = [h](const scalar c)
    {
        return std::uint64_t(min(c/h, scalar(mortonMax)));
    };
    for (label i = 0; i < n; ++i)
    {
        // Morton (Z-order) key of the cell: a space-filling curve
        const vector rel = x[i] - lo;
        k[i] =
        {
            spread3(cell(rel.x()))
          | spread3(cell(rel.y())) << 1
          | spread3(cell(rel.z())) << 2,
            i
        };
    }
    std::sort(k.begin(), k.end());
    labelList order(n);
    for (label i = 0; i < n; ++i) order[i] = k[i].second;
    return order;
}


void Foam::dem::neighbourSearch::orientGhostPairs(const particleStore& p)
{
    const label nOwned = p.nOwned();
    const particleStore::idType* id = p.id();
    for (size_t k = 0; k < pairs_.size(); k += 2)
    {
        const label i = pairs_[k], j = pairs_[k + 1];
        if ((i >= nOwned || j >= nOwned) && id[i] > id[j])
        {
            std::swap(pairs_[k], pairs_[k + 1]);
        }
    }
}


void Foam::dem::neighbourSearch::memoryUsage(memoryList& m) const
{
    m.push_back({"search.pairs", capacityBytes(pairs_)});
    m.push_back({"search.levels", capacityBytes(levels_)});
    m.push_back({"rebuild.cells", buildBytes_});
}
