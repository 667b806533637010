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
    nTreeSearches_(0),
    nExactTests_(0)
{
    if (maxWalk_ < 0)
    {
        FatalErrorInFunction
            << "maxWalk " << maxWalk_ << " < 0" << exit(FatalError);
    }
    calcGeometry();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::particleLocator::calcGeometry()
{
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const pointField& pts = mesh_.points();
    const faceList& faces = mesh_.faces();
    const cellList& cells = mesh_.cells();
    const labelList& own = mesh_.faceOwner();

    // Face planes: unit normal (out of the owner) and offset
    List<vector> faceNormal(mesh_.nFaces());
    scalarList faceOffset(mesh_.nFaces());
    // Largest distance of a face point from the face's plane
    scalarList warp(mesh_.nFaces(), Zero);
    forAll(faces, f)
    {
        faceNormal[f] = Sf[f]/mag(Sf[f]);
        faceOffset[f] = faceNormal[f] & Cf[f];
        for (const label pi : faces[f])
        {
            warp[f] = max(warp[f], mag((faceNormal[f] & pts[pi]) - faceOffset[f]));
        }
    }

    // Round-off of a signed distance: a few ulps of the coordinates
    const scalar roundOff = 1e-12*(mag(bounds_.max()) + mag(bounds_.min()));
    cellStart_.setSize(mesh_.nCells() + 1);
    cellStart_[0] = 0;
    const label nEntries = 2*mesh_.nInternalFaces() + mesh_.nBoundaryFaces();
    cellFaces_.setSize(nEntries);
    entryNormal_.setSize(nEntries);
    entryOffset_.setSize(nEntries);
    margin_.setSize(mesh_.nCells());
    label e = 0;
    forAll(cells, c)
    {
        scalar m = 0;
        for (const label f : cells[c])
        {
            const bool owner = (own[f] == c);
            cellFaces_[e] = (owner ? f + 1 : -(f + 1));
            entryNormal_[e] = owner ? faceNormal[f] : -faceNormal[f];
            entryOffset_[e] = owner ? faceOffset[f] : -faceOffset[f];
            ++e;
            m = max(m, warp[f]);
        }
        cellStart_[c + 1] = e;
        margin_[c] = m + roundOff + 1e-10*cbrt(mesh_.cellVolumes()[c]);
        // The argument needs the cell centre inside the margin (a valid
        // cell); otherwise every point of the cell takes the exact test
        for (label k = cellStart_[c]; k < e; ++k)
        {
            if (distance(k, mesh_.cellCentres()[c]) >= -margin_[c])
            {
                margin_[c] = GREAT;
            }
        }
    }
}


Foam::label Foam::particleLocator::walk
(
    const point& p,
    label celli,
    scalar& depth
) const
{
    for (label step = 0; step <= maxWalk_; ++step)
    {
        // Face whose plane p is farthest outside of (outward normals)
        scalar worst = -GREAT;
        label worstEntry = -1;
        for (label e = cellStart_[celli]; e < cellStart_[celli + 1]; ++e)
        {
            const scalar s = distance(e, p);
            if (s > worst)
            {
                worst = s;
                worstEntry = e;
            }
        }

        depth = -worst;
        if (worst < -margin_[celli])
        {
            return celli;
        }
        if (worst <= 0)
        {
            ++nExactTests_;
            return
                mesh_.pointInCell(p, celli, polyMesh::CELL_TETS) ? celli : -1;
        }
        const label next = across(worstEntry, celli);
        if (next < 0 || step == maxWalk_)
        {
            return -1;
        }
        celli = next;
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
    scalar depth;
    return findCell(p, seed, depth);
}


Foam::label Foam::particleLocator::findCell
(
    const point& p,
    const label seed,
    scalar& depth
) const
{
    if (seed >= 0 && seed < mesh_.nCells())
    {
        const label celli = walk(p, seed, depth);
        if (celli >= 0)
        {
            ++(celli == seed ? nSeedHits_ : nWalkHits_);
            return celli;
        }
    }
    depth = 0;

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
    nExactTests_ = 0;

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


Foam::dem::particleField<Foam::scalar>& Foam::particleLocator::depthField
(
    dem::particleStore& p
)
{
    if (p.findField("cellDepth"))
    {
        return p.field<scalar>("cellDepth");
    }
    // Not migrated: 0 (no shortcut) until the next locate
    return p.addField<scalar>("cellDepth", "m", 0, 0);
}


Foam::label Foam::particleLocator::locate(dem::particleStore& p) const
{
    label* cells = cellField(p).data();
    scalar* depth =
        p.findField("cellDepth") ? depthField(p).data() : nullptr;
    nSeedHits_ = 0;
    nWalkHits_ = 0;
    nTreeSearches_ = 0;
    nExactTests_ = 0;
    label nOutside = 0;
    const vector* x = p.x();
    for (label i = 0; i < p.nOwned(); ++i)
    {
        cells[i] =
            depth
          ? findCell(x[i], cells[i], depth[i])
          : findCell(x[i], cells[i]);
        if (cells[i] < 0) ++nOutside;
    }
    return nOutside;
}


// ************************************************************************* //
