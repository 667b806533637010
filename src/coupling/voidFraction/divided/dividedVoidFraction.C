#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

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
    reach_(cbrt(22.0/29.0)),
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
    List<vector> dirs(14);
    label j = 0;
    for (direction c = 0; c < 3; ++c)
    {
        for (const scalar s : {-1.0, 1.0})
        {
            dirs[j] = Zero;
            dirs[j++][c] = s;
        }
    }
    for (const scalar sx : {-1.0, 1.0})
    {
        for (const scalar sy : {-1.0, 1.0})
        {
            for (const scalar sz : {-1.0, 1.0})
            {
                dirs[j++] = vector(sx, sy, sz)/sqrt(3.0);
            }
        }
    }

    const scalar r1 = cbrt(8.0/29.0);
    const scalar r2 = cbrt(22.0/29.0);
    label k = 0;
    satellites_[k++] = Zero;
    for (const vector& e : dirs)
    {
        satellites_[k++] = r1*e;
        satellites_[k++] = r2*e;
    }
}


void Foam::dividedVoidFraction::beginWeights()
{
    nPointsOutside_ = 0;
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


bool Foam::dividedVoidFraction::clear
(
    const point& x,
    const scalar reach,
    const label celli,
    const label facei
) const
{
    const particleLocator& loc = locator_;
    for (label e = loc.cellStart()[celli]; e < loc.cellStart()[celli + 1]; ++e)
    {
        if (loc.faceOf(e) != facei && !(loc.distance(e, x) < -reach))
        {
            return false;
        }
    }
    return true;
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

    // The faces whose planes the satellite points can cross: only they can
    // separate a point from the cell (the others are farther than reach)
    crossing_.clear();
    crossingDistance_.clear();
    crossingNormal_.clear();
    for (label e = loc.cellStart()[celli]; e < loc.cellStart()[celli + 1]; ++e)
    {
        const scalar s = loc.distance(e, x);
        if (!(s < -reach))
        {
            crossing_.append(e);
            crossingDistance_.append(s);
            crossingNormal_.append(loc.normal(e));
        }
    }
    if (crossing_.empty())
    {
        // The whole sphere of points is in the cell
        append(celli, 1);
        return;
    }
    // Per crossing face: the cell beyond it if every point beyond the
    // face lies in that cell (the points are inside its other planes), -2
    // not known yet, -1 not so
    beyond_.setSize(crossing_.size());
    beyond_ = -2;

    const label start = cells_.size();
    append(celli, 1);       // the centre, and the shares of lost points
    for (label k = 1; k < nPoints; ++k)
    {
        // Signed distances of the point from the crossing planes, from
        // the centre's
        const vector o(R*satellites_[k]);
        scalar worst = 0;
        label worstJ = -1;
        forAll(crossing_, j)
        {
            const scalar s = crossingDistance_[j] + (o & crossingNormal_[j]);
            if (s > worst)
            {
                worst = s;
                worstJ = j;
            }
        }
        const point xk(x + o);

        label c = celli;
        if (worstJ >= 0)
        {
            const label next = loc.across(crossing_[worstJ], celli);
            if (next < 0)
            {
                c = loc.findCell(xk);
            }
            else
            {
                if (beyond_[worstJ] == -2)
                {
                    beyond_[worstJ] =
                        clear(x, reach, next, loc.faceOf(crossing_[worstJ]))
                      ? next : -1;
                }
                // The walk's first step ends in next, or it walks on
                c = beyond_[worstJ] >= 0 ? next : findCell(xk, next);
            }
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
        label e = start;
        while (e < cells_.size() && cells_[e] != c)
        {
            ++e;
        }
        if (e < cells_.size())
        {
            weights_[e] += 1;
        }
        else
        {
            append(c, 1);
        }
    }
}
