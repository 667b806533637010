#include "triSurfaceWall.H"
#include "stlCheck.H"
#include "triangleClosestPoint.H"
#include "triSurface.H"
#include "OSspecific.H"
#include "addToRunTimeSelectionTable.H"
#include "demDictRead.H"
#include <unordered_map>

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(triSurfaceWall, 0);
    addToRunTimeSelectionTable(wall, triSurfaceWall, dictionary);
}
}


void Foam::dem::triSurfaceWall::buildTopology()
{
    std::unordered_map<std::uint64_t, label> edgeIds;
    triEdges_.resize(tris_.size());
    nEdges_ = 0;
    for (size_t t = 0; t < tris_.size(); ++t)
    {
        for (label k = 0; k < 3; ++k)
        {
            std::uint64_t a = tris_[t][k], b = tris_[t][(k + 1) % 3];
            if (a > b) std::swap(a, b);
            const auto ins = edgeIds.emplace((a << 32) | b, nEdges_);
            if (ins.second) ++nEdges_;
            triEdges_[t][k] = ins.first->second;
        }
    }
}


void Foam::dem::triSurfaceWall::buildPlanes()
{
    planes_.resize(tris_.size());
    for (size_t t = 0; t < tris_.size(); ++t)
    {
        const point& a = points_[tris_[t][0]];
        const vector nA =
            (points_[tris_[t][1]] - a) ^ (points_[tris_[t][2]] - a);
        const scalar mA = mag(nA);
        const vector n = mA > VSMALL ? nA/mA : vector::zero;
        planes_[t] = {n.x(), n.y(), n.z(), n & a};
    }
}


Foam::scalar Foam::dem::triSurfaceWall::nBins(const scalar h) const
{
    const vector span = bb_.span() + vector::uniform(SMALL);
    scalar n = 1;
    for (direction d = 0; d < 3; ++d) n *= max(scalar(1), std::ceil(span[d]/h));
    return n;
}


void Foam::dem::triSurfaceWall::buildGrid(const scalar binSize)
{
    scalar meanSize = 0;
    for (const auto& t : tris_)
    {
        boundBox tb(points_[t[0]], points_[t[0]]);
        tb.add(points_[t[1]]);
        tb.add(points_[t[2]]);
        meanSize += cmptMax(tb.span());
    }
    meanSize /= max(label(tris_.size()), 1);

    const vector span = bb_.span() + vector::uniform(SMALL);
    h_ = binSize > 0 ? binSize : max(meanSize, SMALL);
    while (nBins(h_) > maxBins_) h_ *= 1.25;
    for (label d = 0; d < 3; ++d)
    {
        nCells_[d] = max(1, label(std::ceil(span[d]/h_)));
    }
    const label nc = nCells_[0]*nCells_[1]*nCells_[2];

    // Two passes: count, then fill (CSR)
    std::vector<label> count(nc + 1, 0);
    for (label pass = 0; pass < 2; ++pass)
    {
        for (size_t t = 0; t < tris_.size(); ++t)
        {
            boundBox tb(points_[tris_[t][0]], points_[tris_[t][0]]);
            tb.add(points_[tris_[t][1]]);
            tb.add(points_[tris_[t][2]]);
            FixedList<label, 3> lo, hi;
            for (label d = 0; d < 3; ++d)
            {
                lo[d] = min(nCells_[d] - 1, label((tb.min()[d] - bb_.min()[d])/h_));
                hi[d] = min(nCells_[d] - 1, label((tb.max()[d] - bb_.min()[d])/h_));
            }
            // Only the cells of the box the triangle's plane cuts: a cell
            // holding a point of the triangle has its centre within half
            // its diagonal of the plane (with a margin far above the
            // rounding)
            const FixedList<scalar, 4>& pl = planes_[t];
            const scalar reach =
                0.5*std::sqrt(3.0)*h_ + 1e-9*(h_ + mag(pl[3]));
            for (label k = lo[2]; k <= hi[2]; ++k)
            for (label j = lo[1]; j <= hi[1]; ++j)
            for (label i = lo[0]; i <= hi[0]; ++i)
            {
                const point c = bb_.min() + h_*vector(i + 0.5, j + 0.5, k + 0.5);
                if
                (
                    mag(pl[0]*c.x() + pl[1]*c.y() + pl[2]*c.z() - pl[3])
                  > reach
                )
                {
                    continue;
                }
                const label ci = cellIndex(i, j, k);
                if (pass == 0) ++count[ci + 1];
                else cellTris_[count[ci]++] = label(t);
            }
        }
        if (pass == 0)
        {
            for (label ci = 0; ci < nc; ++ci) count[ci + 1] += count[ci];
            cellStart_ = count;
            cellTris_.resize(count[nc]);
        }
    }
    stamp_.assign(tris_.size(), -1);
    stampValue_ = 0;
}


Foam::dem::triSurfaceWall::triSurfaceWall
(
    const word& name,
    const dictionary& dict,
    const fileName& surfaceDir,
    const materialTable& materials
)
:
    wall(name, dict, materials),
    nEdges_(0),
    h_(0),
    stampValue_(0),
    binSize_(0),
    maxBins_(1e6),
    searchRange_(0)
{
    fileName file(dict.get<fileName>("file"));
    file.expand();
    if (!file.isAbsolute())
    {
        file = surfaceDir/file;
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": surface file " << file << " not found"
            << exit(FatalIOError);
    }
    checkStlFile(file, dict, "Wall " + name);
    const triSurface surf(file);
    if (surf.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": no triangles in " << file
            << exit(FatalIOError);
    }
    const pointField& pts = surf.points();
    points_.assign(pts.begin(), pts.end());
    tris_.resize(surf.size());
    forAll(surf, t)
    {
        for (label k = 0; k < 3; ++k) tris_[t][k] = surf[t][k];
    }
    bb_ = boundBox(pts);
    buildTopology();
    buildPlanes();
    binSize_ = readScalarInRangeOrDefault(dict, "binSize", 0, 0, unbounded);
    // At most 1e9: the cell starts are labels (4 GB of them at 1e9)
    maxBins_ = readScalarInRangeOrDefault(dict, "maxBins", 1e6, 1, 1e9);
    if (binSize_ > 0 && nBins(binSize_) > maxBins_)
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name << ": binSize " << binSize_ << " m needs "
            << nBins(binSize_) << " search cells over the surface's "
            << "bounding box " << bb_ << ", more than maxBins " << maxBins_
            << exit(FatalIOError);
    }
    buildGrid(binSize_);
    Info<< "DEM wall " << name << ": " << file.name() << ", " << tris_.size()
        << " triangles, " << nEdges_ << " edges, " << points_.size()
        << " points, search cell " << h_ << " m" << endl;
}


void Foam::dem::triSurfaceWall::setSearchRange(const scalar range)
{
    if (binSize_ > 0 || range <= searchRange_) return;
    searchRange_ = range;
    if (h_ > 4*range || h_ < range)
    {
        cellStart_.clear();
        cellTris_.clear();
        buildGrid(2*range);
    }
}


Foam::boundBox Foam::dem::triSurfaceWall::bounds() const
{
    return boundBox(bb_.min() + displacement_, bb_.max() + displacement_);
}


void Foam::dem::triSurfaceWall::findCandidates
(
    const point& c,
    const scalar range,
    DynamicList<label>& prims
) const
{
    const point q = c - displacement_;
    FixedList<label, 3> lo, hi;
    for (label d = 0; d < 3; ++d)
    {
        const scalar a = (q[d] - range - bb_.min()[d])/h_;
        const scalar b = (q[d] + range - bb_.min()[d])/h_;
        if (b < 0 || a >= nCells_[d]) return;
        lo[d] = max(0, label(a));
        hi[d] = min(nCells_[d] - 1, label(b));
    }
    ++stampValue_;
    for (label k = lo[2]; k <= hi[2]; ++k)
    for (label j = lo[1]; j <= hi[1]; ++j)
    for (label i = lo[0]; i <= hi[0]; ++i)
    {
        const label ci = cellIndex(i, j, k);
        for (label s = cellStart_[ci]; s < cellStart_[ci + 1]; ++s)
        {
            const label t = cellTris_[s];
            if (stamp_[t] == stampValue_) continue;
            stamp_[t] = stampValue_;
            // Beyond range of its plane: not within range (as in contacts)
            const FixedList<scalar, 4>& pl = planes_[t];
            const scalar sd =
                pl[0]*q.x() + pl[1]*q.y() + pl[2]*q.z() - pl[3];
            if (mag(sd) > range + 1e-9*(range + mag(pl[3]))) continue;
            label feature;
            const point p = triangleClosestPoint
            (
                q, points_[tris_[t][0]], points_[tris_[t][1]],
                points_[tris_[t][2]], feature
            );
            if (magSqr(p - q) < range*range)
            {
                prims.append(t);
            }
        }
    }
}


void Foam::dem::triSurfaceWall::contacts
(
    const point& c,
    const scalar r,
    const label* prims,
    const label nPrims,
    DynamicList<wallContactPoint>& out
) const
{
    const point q = c - displacement_;
    const label nTri = label(tris_.size());

    // Touched features: (triangle, feature, closest point). A triangle
    // whose plane is farther than r from the centre is not touched (its
    // closest point is no nearer than its plane); the margin, 1e-9 of r
    // and of the plane's offset, is far above the plane distance's
    // rounding, so the features kept are those of the full test
    DynamicList<hit>& hits = hits_;
    hits.clear();
    for (label s = 0; s < nPrims; ++s)
    {
        const label t = prims[s];
        const FixedList<scalar, 4>& pl = planes_[t];
        const scalar sd = pl[0]*q.x() + pl[1]*q.y() + pl[2]*q.z() - pl[3];
        if (mag(sd) > r + 1e-9*(r + mag(pl[3]))) continue;
        label feature;
        const point p = triangleClosestPoint
        (
            q, points_[tris_[t][0]], points_[tris_[t][1]],
            points_[tris_[t][2]], feature
        );
        const scalar dist = mag(p - q);
        if (dist < r && dist > VSMALL)
        {
            hits.append({t, feature, p, dist});
        }
    }
    if (hits.empty()) return;

    const label start = out.size();
    auto keep = [&](const hit& h, const label key)
    {
        const vector n = (h.p - q)/h.dist;
        out.append({h.p + displacement_, n, h.dist, key});
    };
    auto keptKey = [&](const label key)
    {
        for (label k = start; k < out.size(); ++k)
        {
            if (out[k].key == key) return true;
        }
        return false;
    };
    // Faces kept
    for (const hit& h : hits)
    {
        if (h.feature == 0) keep(h, h.t);
    }
    const label nFaceContacts = out.size() - start;
    auto faceOwnsEdge = [&](const label e)
    {
        for (label k = start; k < start + nFaceContacts; ++k)
        {
            const auto& te = triEdges_[out[k].key];
            if (te[0] == e || te[1] == e || te[2] == e) return true;
        }
        return false;
    };
    // Edges: once each, not if a face contact owns them
    for (const hit& h : hits)
    {
        if (h.feature >= 1 && h.feature <= 3)
        {
            const label e = triEdges_[h.t][h.feature - 1];
            if (!keptKey(nTri + e) && !faceOwnsEdge(e)) keep(h, nTri + e);
        }
    }
    const label nFaceEdge = out.size() - start;
    auto ownsVertex = [&](const label v)
    {
        for (label k = start; k < start + nFaceEdge; ++k)
        {
            const label key = out[k].key;
            if (key < nTri)
            {
                const auto& tv = tris_[key];
                if (tv[0] == v || tv[1] == v || tv[2] == v) return true;
            }
        }
        return false;
    };
    // Vertices: once each, not if a kept face or edge owns them
    for (const hit& h : hits)
    {
        if (h.feature >= 4)
        {
            const label v = tris_[h.t][h.feature - 4];
            bool edgeOwns = false;
            for (label k = start + nFaceContacts; k < start + nFaceEdge; ++k)
            {
                // Edge keys: find the triangle edge with this vertex
                const label e = out[k].key - nTri;
                for (const hit& g : hits)
                {
                    for (label m = 0; m < 3; ++m)
                    {
                        if
                        (
                            triEdges_[g.t][m] == e
                         && (tris_[g.t][m] == v || tris_[g.t][(m + 1) % 3] == v)
                        )
                        {
                            edgeOwns = true;
                        }
                    }
                }
            }
            const label key = nTri + nEdges_ + v;
            if (!edgeOwns && !keptKey(key) && !ownsVertex(v)) keep(h, key);
        }
    }
}
