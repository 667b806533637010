#include "particleLocator.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleLocator::particleLocator
(
    const polyMesh& mesh,
    const label maxWalk
)
:
    mesh_(mesh),
    search_(mesh, polyMesh::CELL_TETS),
    bounds_(mesh.bounds()),
    maxWalk_(maxWalk),
    nSeedHits_(0),
    nWalkHits_(0),
    nTreeSearches_(0)
{
    if (maxWalk_ < 0)
    {
        FatalErrorInFunction
            << "maxWalk " << maxWalk_ << " < 0" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::particleLocator::walk(const point& p, label celli) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelList& own = mesh_.faceOwner();
    const labelList& nbr = mesh_.faceNeighbour();

    for (label step = 0; step <= maxWalk_; ++step)
    {
        // Face whose plane p is farthest outside of (outward normals)
        scalar worst = 0;
        label worstFace = -1;
        for (const label facei : mesh_.cells()[celli])
        {
            scalar s = ((p - Cf[facei]) & Sf[facei])/mag(Sf[facei]);
            if (own[facei] != celli)
            {
                s = -s;
            }
            if (s > worst)
            {
                worst = s;
                worstFace = facei;
            }
        }

        if (worstFace < 0)
        {
            return
                mesh_.pointInCell(p, celli, polyMesh::CELL_TETS) ? celli : -1;
        }
        if (!mesh_.isInternalFace(worstFace) || step == maxWalk_)
        {
            return -1;
        }
        celli = (own[worstFace] == celli ? nbr[worstFace] : own[worstFace]);
    }

    return -1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::particleLocator::findCell
(
    const point& p,
    const label seed
) const
{
    if (seed >= 0 && seed < mesh_.nCells())
    {
        const label celli = walk(p, seed);
        if (celli >= 0)
        {
            ++(celli == seed ? nSeedHits_ : nWalkHits_);
            return celli;
        }
    }

    if (!bounds_.contains(p))
    {
        return -1;
    }

    ++nTreeSearches_;
    return search_.cellTree().findInside(p);
}


Foam::label Foam::particleLocator::nearestCell(const point& p) const
{
    return search_.findNearestCell(p);
}


Foam::label Foam::particleLocator::locate
(
    const vector* x,
    const label n,
    labelList& cells
) const
{
    const label n0 = cells.size();
    cells.setSize(n);
    for (label i = n0; i < n; ++i)
    {
        cells[i] = -1;
    }

    nSeedHits_ = 0;
    nWalkHits_ = 0;
    nTreeSearches_ = 0;

    label nOutside = 0;
    for (label i = 0; i < n; ++i)
    {
        cells[i] = findCell(x[i], cells[i]);
        if (cells[i] < 0)
        {
            ++nOutside;
        }
    }

    return nOutside;
}


Foam::dem::particleField<Foam::label>& Foam::particleLocator::cellField
(
    dem::particleStore& p
)
{
    dem::particleFieldBase* f = p.findField("cell");
    if (f)
    {
        return p.field<label>("cell");
    }
    // Not migrated: cell labels are local to a processor's mesh
    return p.addField<label>("cell", "", 0, -1);
}


Foam::label Foam::particleLocator::locate(dem::particleStore& p) const
{
    label* cells = cellField(p).data();
    nSeedHits_ = 0;
    nWalkHits_ = 0;
    nTreeSearches_ = 0;
    label nOutside = 0;
    const vector* x = p.x();
    for (label i = 0; i < p.nOwned(); ++i)
    {
        cells[i] = findCell(x[i], cells[i]);
        if (cells[i] < 0) ++nOutside;
    }
    return nOutside;
}


// ************************************************************************* //
