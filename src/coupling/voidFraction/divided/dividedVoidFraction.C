#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>

namespace Foam
{
    defineTypeNameAndDebug(dividedVoidFraction, 0);
    addToRunTimeSelectionTable(voidFractionModel, dividedVoidFraction, dictionary);
}


Foam::dividedVoidFraction::dividedVoidFraction
(
    const dictionary& dict,
    const fvMesh& mesh,
    const particleLocator& locator
)
:
    voidFractionModel(mesh, locator),
    satellites_(nPoints),
    directions_(14),
    r1_(cbrt(8.0/29.0)),
    r2_(cbrt(22.0/29.0)),
    reach_(r2_),
    nPointsOutside_(0),
    maxWalk_(8)
{
    for (const word& key : dict.toc())
    {
        if (key != "type")
        {
            FatalIOErrorInFunction(dict)
                << "voidFraction divided takes no entry " << key
                << exit(FatalIOError);
        }
    }

    // 6 axis directions and 8 diagonals
    label j = 0;
    for (direction c = 0; c < 3; ++c)
    {
        for (const scalar s : {-1.0, 1.0})
        {
            directions_[j] = Zero;
            directions_[j++][c] = s;
        }
    }
    for (const scalar sx : {-1.0, 1.0})
    {
        for (const scalar sy : {-1.0, 1.0})
        {
            for (const scalar sz : {-1.0, 1.0})
            {
                directions_[j++] = vector(sx, sy, sz)/sqrt(3.0);
            }
        }
    }

    // The work lists for the cell with the most faces
    label maxFaces = 0;
    for (label c = 0; c < mesh.nCells(); ++c)
    {
        maxFaces = max
        (
            maxFaces, locator.cellStart()[c + 1] - locator.cellStart()[c]
        );
    }
    // (those of the particle's cell, then those of a neighbour)
    crossing_.setSize(2*maxFaces);
    crossingDistance_.setSize(2*maxFaces);
    crossingNormal_.setSize(2*maxFaces);
    count_.setSize(maxFaces + 1);

    forAll(directions_, di)
    {
        dirX_[di] = directions_[di].x();
        dirY_[di] = directions_[di].y();
        dirZ_[di] = directions_[di].z();
    }

    label k = 0;
    satellites_[k++] = Zero;
    for (const vector& e : directions_)
    {
        satellites_[k++] = r1_*e;
        satellites_[k++] = r2_*e;
    }
}


void Foam::dividedVoidFraction::beginWeights()
{
    nPointsOutside_ = 0;
    const dem::particleFieldBase* f = store().findField("cellDepth");
    depth_ =
        f && f->info().kind == dem::fieldKind::scalarKind
      ? static_cast<const dem::particleField<scalar>*>(f)->data()
      : nullptr;
}


Foam::label Foam::dividedVoidFraction::findCell
(
    const point& x,
    label celli
) const
{
    const particleLocator& loc = locator_;
    for (label step = 0; step < maxWalk_; ++step)
    {
        // The face whose plane x is farthest outside of
        scalar worst = -GREAT;
        label worstEntry = -1;
        for (label e = loc.cellStart()[celli]; e < loc.cellStart()[celli + 1]; ++e)
        {
            const scalar s = loc.distance(e, x);
            if (s > worst)
            {
                worst = s;
                worstEntry = e;
            }
        }
        if (worst <= 0)
        {
            return celli;
        }
        const label next = loc.across(worstEntry, celli);
        if (next < 0)
        {
            // Beyond a boundary face: outside, or (non-convex domain)
            // in another part of the mesh: the locator's search decides
            return loc.findCell(x);
        }
        celli = next;
    }
    return loc.findCell(x, celli);
}


Foam::label Foam::dividedVoidFraction::crossingPlanes
(
    const point& x,
    const scalar reach,
    const label celli,
    const label facei,
    const label m0
)
{
    const particleLocator& loc = locator_;
    // Raw arrays: the stores below cannot alias them
    const vector* normal = loc.normals();
    const scalar* offset = loc.offsets();
    label* crossing = crossing_.data();
    scalar* distance = crossingDistance_.data();
    vector* crossingNormal = crossingNormal_.data();
    label m = m0;
    const label e1 = loc.cellStart()[celli + 1];
    for (label e = loc.cellStart()[celli]; e < e1; ++e)
    {
        if (facei >= 0 && loc.faceOf(e) == facei) continue;
        // loc.distance(e, x)
        const scalar s = (normal[e] & x) - offset[e];
        if (!(s < -reach))
        {
            crossing[m] = e;
            distance[m] = s;
            crossingNormal[m] = normal[e];
            ++m;
        }
    }
    return m;
}


void Foam::dividedVoidFraction::add
(
    const label start,
    const label c,
    const scalar w
)
{
    for (label e = start; e < cells_.size(); ++e)
    {
        if (cells_[e] == c)
        {
            weights_[e] += w;
            return;
        }
    }
    append(c, w);
}


void Foam::dividedVoidFraction::addParticle
(
    const point& x,
    const scalar d,
    const label celli
)
{
    const particleLocator& loc = locator_;
    const scalar R = 0.5*d;
    // No satellite point is farther than this from the centre (with a
    // margin for the round-off of the points' coordinates)
    const scalar reach = R*(reach_ + 1e-12) + 1e-15*mag(x);

    // The locate's depth (the smallest distance of the centre from the
    // cell's planes, from the same signed distances): the whole sphere of
    // points is inside all of them, as crossingPlanes would find
    if (depth_ && depth_[currentParticle()] > reach)
    {
        append(celli, 1);
        return;
    }

    // The faces whose planes the satellite points can cross: only they can
    // separate a point from the cell (the others are farther than reach)
    const label m = crossingPlanes(x, reach, celli, -1, 0);
    if (m == 0)
    {
        // The whole sphere of points is in the cell
        append(celli, 1);
        return;
    }

    // Each point's crossing face of the largest positive signed distance
    // (the walk's first step; the first such face on a tie), or m if it is
    // inside all of them. The distance of the points along direction e
    // from a plane of normal n is the centre's plus r (e & n), r = R r1 or
    // R r2: one product per point and plane, with branch-free selects on
    // pairs of directions (GCC vector extensions: the same operations per
    // lane as the scalar expressions); the faces are held as doubles (a
    // 64-bit integer comparison is not in SSE2)
    typedef double v2d __attribute__((vector_size(16)));
    typedef long long v2l __attribute__((vector_size(16)));
    const v2d R1 = {R*r1_, R*r1_};
    const v2d R2 = {R*r2_, R*r2_};
    const v2d zero = {0, 0};
    const v2d none = {scalar(m), scalar(m)};
    v2d worst1[7], worst2[7];
    v2d beyond1[7], beyond2[7];
    for (label v = 0; v < 7; ++v)
    {
        worst1[v] = zero;
        worst2[v] = zero;
        beyond1[v] = none;
        beyond2[v] = none;
    }
    for (label j = 0; j < m; ++j)
    {
        const vector& n = crossingNormal_[j];
        const v2d nx = {n.x(), n.x()};
        const v2d ny = {n.y(), n.y()};
        const v2d nz = {n.z(), n.z()};
        const v2d dj = {crossingDistance_[j], crossingDistance_[j]};
        const v2d jj = {scalar(j), scalar(j)};
        for (label v = 0; v < 7; ++v)
        {
            // directions_[di] & n for di = 2 v, 2 v + 1
            const v2d ex = {dirX_[2*v], dirX_[2*v + 1]};
            const v2d ey = {dirY_[2*v], dirY_[2*v + 1]};
            const v2d ez = {dirZ_[2*v], dirZ_[2*v + 1]};
            const v2d q = ex*nx + ey*ny + ez*nz;
            const v2d s1 = dj + R1*q;
            const v2d s2 = dj + R2*q;
            const v2l b1 = (s1 > worst1[v]);
            const v2l b2 = (s2 > worst2[v]);
            worst1[v] = b1 ? s1 : worst1[v];
            worst2[v] = b2 ? s2 : worst2[v];
            beyond1[v] = b1 ? jj : beyond1[v];
            beyond2[v] = b2 ? jj : beyond2[v];
        }
    }
    // Counted per face by comparisons (an increment of a counter per
    // point would chain through memory)
    label nBeyond = 0;
    for (label j = 0; j < m; ++j)
    {
        const v2d jj = {scalar(j), scalar(j)};
        v2l c = {0, 0};
        for (label v = 0; v < 7; ++v)
        {
            // A true comparison is -1
            c -= (beyond1[v] == jj);
            c -= (beyond2[v] == jj);
        }
        count_[j] = label(c[0] + c[1]);
        nBeyond += count_[j];
    }
    count_[m] = nPoints - 1 - nBeyond;
    // Per satellite point k = 1 + 2 di + shell, when needed
    bool pointsSet = false;
    const auto setPoints = [&]()
    {
        for (label v = 0; v < 7; ++v)
        {
            for (label l = 0; l < 2; ++l)
            {
                beyondOf_[1 + 2*(2*v + l)] = label(beyond1[v][l]);
                beyondOf_[2 + 2*(2*v + l)] = label(beyond2[v][l]);
            }
        }
        pointsSet = true;
    };

    // The centre, the points inside every crossing plane, and the shares
    // of lost points
    const label start = cells_.size();
    append(celli, 1 + count_[m]);
    for (label j = 0; j < m; ++j)
    {
        if (!count_[j]) continue;
        const label next = loc.across(crossing_[j], celli);
        // The planes of next, other than the face to celli, that the
        // points can cross: a point beyond j inside them is in next (the
        // walk's first step ends there)
        const label mNext =
            next < 0
          ? m
          : crossingPlanes(x, reach, next, loc.faceOf(crossing_[j]), m);
        if (next >= 0 && mNext == m)
        {
            add(start, next, count_[j]);
            continue;
        }
        if (!pointsSet) setPoints();
        label nNext = 0;
        for (label k = 1; k < nPoints; ++k)
        {
            if (beyondOf_[k] != j) continue;
            const vector o(R*satellites_[k]);
            const point xk(x + o);
            label c = -1;
            if (next < 0)
            {
                // Beyond a boundary face: outside, or (non-convex domain)
                // in another part of the mesh: the locator's search decides
                c = loc.findCell(xk);
            }
            else
            {
                bool inNext = true;
                for (label p = m; p < mNext && inNext; ++p)
                {
                    inNext = !(crossingDistance_[p] + (o & crossingNormal_[p]) > 0);
                }
                if (inNext)
                {
                    ++nNext;
                    continue;
                }
                c = findCell(xk, next);
            }
            if (c < 0)
            {
                if (Pstream::parRun())
                {
                    // Maybe in another processor's cells
                    appendRemote(xk, 1);
                    continue;
                }
                ++nPointsOutside_;
                c = celli;
            }
            add(start, c, 1);
        }
        if (nNext)
        {
            add(start, next, nNext);
        }
    }
}
