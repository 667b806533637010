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
    maxWalk_(8),
    nPointsOutside_(0)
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
    const vectorField& Sf = mesh_.faceAreas();
    nf_ = Sf/mag(Sf);
}


Foam::scalar Foam::dividedVoidFraction::farthestFace
(
    const point& x,
    const label celli,
    label& facei
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();

    scalar worst = -GREAT;
    for (const label f : mesh_.cells()[celli])
    {
        // Outward signed distance of x from the face plane
        scalar s = (x - Cf[f]) & nf_[f];
        if (own[f] != celli)
        {
            s = -s;
        }
        if (s > worst)
        {
            worst = s;
            facei = f;
        }
    }
    return worst;
}


Foam::label Foam::dividedVoidFraction::findCell
(
    const point& x,
    label celli
) const
{
    const labelList& own = mesh_.faceOwner();
    const labelList& nbr = mesh_.faceNeighbour();

    for (label step = 0; step < maxWalk_; ++step)
    {
        label facei = -1;
        if (farthestFace(x, celli, facei) <= 0)
        {
            return celli;
        }
        if (!mesh_.isInternalFace(facei))
        {
            // Beyond a boundary face: outside, or (non-convex domain)
            // in another part of the mesh: the locator's search decides
            return locator_.findCell(x);
        }
        celli = (own[facei] == celli ? nbr[facei] : own[facei]);
    }
    return locator_.findCell(x, celli);
}


void Foam::dividedVoidFraction::addParticle
(
    const point& x,
    const scalar d,
    const label celli
)
{
    const scalar R = 0.5*d;
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();
    const labelList& nbr = mesh_.faceNeighbour();

    // The faces whose planes the sphere crosses: only they can separate a
    // satellite point from the cell (the others are at least R away)
    crossing_.clear();
    for (const label f : mesh_.cells()[celli])
    {
        const scalar s = (x - Cf[f]) & nf_[f];
        if ((own[f] == celli ? s : -s) > -R)
        {
            crossing_.append(f);
        }
    }
    if (crossing_.empty())
    {
        append(celli, 1);
        return;
    }

    const label start = cells_.size();
    append(celli, 1);       // the centre, and the shares of lost points
    for (label k = 1; k < nPoints; ++k)
    {
        const point xk(x + R*satellites_[k]);
        scalar worst = 0;
        label worstFace = -1;
        for (const label f : crossing_)
        {
            scalar s = (xk - Cf[f]) & nf_[f];
            if (own[f] != celli)
            {
                s = -s;
            }
            if (s > worst)
            {
                worst = s;
                worstFace = f;
            }
        }

        label c = celli;
        if (worstFace >= 0)
        {
            c =
                mesh_.isInternalFace(worstFace)
              ? findCell
                (
                    xk,
                    own[worstFace] == celli ? nbr[worstFace] : own[worstFace]
                )
              : locator_.findCell(xk);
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
