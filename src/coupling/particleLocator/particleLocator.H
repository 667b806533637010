/*---------------------------------------------------------------------------*\
Class
    Foam::particleLocator

Description
    Finds the mesh cell that contains each DEM particle centre.

    For every particle the last known cell (the seed) is tried first: a
    walk from it crosses, at each step, the face whose plane the point is
    farthest outside of (one dot product per face with the face planes
    precomputed at construction), for at most maxWalk steps. A point
    inside all face planes of a cell by more than the cell's margin is in
    the cell without further test: the margin is the largest distance of
    a face point from its face's plane (zero for planar faces, plus a
    round-off allowance), and the region inside every plane by more than
    it lies within the cell's tetrahedra (the face triangles lie within
    the margin of their planes, and a segment from the cell centre to such
    a point crosses none of them; a cell whose centre is not itself inside
    by the margin always takes the exact test). Closer to a plane, the
    exact test
    (polyMesh::pointInCell, CELL_TETS) decides. Only if the walk fails
    (no seed, a boundary face, too many steps, or a non-convex cell) is
    the cell octree of meshSearch queried; points outside the mesh
    bounding box are rejected without a search. Particles outside the mesh
    get -1. Containment is that of the decomposition of polyMesh::findCell
    (CELL_TETS), so the results agree with mesh.findCell (tested on a
    mesh with warped faces).

    The face planes and the cells' face lists (compact) are available to
    the void fraction and interpolation (distance(), normal(), cellStart()).

    Located as a store, the cells are the particle field "cell" (declared
    by the first locate), which follows the particles through insertion,
    removal and reordering, so every seed is the particle's own last cell
    (new particles start at -1, a tree search). Located as plain points,
    the seeds are indexed by position in the list.
    The octree is built on the first tree search.

Usage
    Constructed from components, no dictionary:
    \table
        Argument | Description                        | Required | Default
        mesh     | polyMesh to search                 | yes      |
        maxWalk  | walk steps from the seed (>= 0)     | no       | 4
    \endtable

    Example:
    \verbatim
        particleLocator locator(mesh);
        labelList cells;                      // kept between calls (seeds)
        locator.locate(cloud.particles(), cells);
    \endverbatim

SourceFiles
    particleLocator.C
\*---------------------------------------------------------------------------*/
#ifndef particleLocator_H
#define particleLocator_H

#include "meshSearch.H"
#include "boundBox.H"
#include "particleStore.H"

namespace Foam
{

class particleLocator
{
    // Private Data

        //- The mesh
        const polyMesh& mesh_;

        //- Search engine with the cell octree
        meshSearch search_;

        //- Bounding box of the mesh points
        boundBox bounds_;

        //- Maximum number of walk steps from the seed
        label maxWalk_;

        //- The faces of each cell, compact: entries cellStart_[c] to
        //  cellStart_[c+1] of cellFaces_, the face label f as f + 1 where
        //  c owns f and as -(f + 1) where it is f's neighbour
        labelList cellStart_;
        labelList cellFaces_;

        //- The face planes of the entries of cellFaces_, outward from
        //  their cell: unit normal and offset, the signed distance of x
        //  being n & x - offset (each internal face twice, contiguous per
        //  cell)
        List<vector> entryNormal_;
        scalarList entryOffset_;

        //- Per cell: inside every face plane by more than this is inside
        scalarList margin_;

        //- Statistics of the last locate(): seed hits, neighbour hits,
        //  tree searches, exact tests
        mutable label nSeedHits_;
        mutable label nWalkHits_;
        mutable label nTreeSearches_;
        mutable label nExactTests_;


    // Private Member Functions

        //- Planes, compact face lists and margins
        void calcGeometry();

        //- Walk from celli; the cell containing p, or -1 if the walk fails;
        //- depth: the smallest distance of p from the face planes of the
        //- cell returned (inside: positive)
        label walk(const point& p, label celli, scalar& depth) const;

        //- Cell containing p, -1 outside; seed: last known cell or -1;
        //- depth as walk(), 0 if found by the tree search or outside
        label findCell(const point& p, const label seed, scalar& depth) const;

public:

    // Constructors

        //- Construct for a mesh; maxWalk: walk steps before a tree search
        explicit particleLocator
        (
            const polyMesh& mesh,
            const label maxWalk = 4
        );

        //- No copy construct
        particleLocator(const particleLocator&) = delete;

        //- No copy assignment
        void operator=(const particleLocator&) = delete;


    // Member Functions

        const polyMesh& mesh() const { return mesh_; }
        const meshSearch& search() const { return search_; }

        // Geometry

            //- Signed distance of x from the plane of face entry e of
            //- cellFaces() (positive outside the cell of the entry)
            scalar distance(const label e, const point& x) const
            {
                return (entryNormal_[e] & x) - entryOffset_[e];
            }

            //- Outward unit normal of face entry e
            const vector& normal(const label e) const
            {
                return entryNormal_[e];
            }

            //- The normals and offsets of all face entries (distance() of
            //- entry e is (normals()[e] & x) - offsets()[e])
            const vector* normals() const { return entryNormal_.cdata(); }
            const scalar* offsets() const { return entryOffset_.cdata(); }

            //- Face label of face entry e
            label faceOf(const label e) const
            {
                return (cellFaces_[e] > 0 ? cellFaces_[e] : -cellFaces_[e]) - 1;
            }

            //- The cell on the other side of face entry e of cell celli (-1:
            //- a boundary face)
            label across(const label e, const label celli) const
            {
                const label f = faceOf(e);
                if (f >= mesh_.nInternalFaces()) return -1;
                const label o = mesh_.faceOwner()[f];
                return o == celli ? mesh_.faceNeighbour()[f] : o;
            }

            //- Face entries of cell celli: cellStart()[celli] to
            //- cellStart()[celli + 1]
            const labelList& cellStart() const { return cellStart_; }

            //- Inside every face plane of celli by more than this: inside
            scalar margin(const label celli) const { return margin_[celli]; }

        //- Cell containing p, -1 outside; seed: last known cell or -1
        label findCell(const point& p, const label seed = -1) const;

        //- Cell whose centre is nearest to p (octree)
        label nearestCell(const point& p) const;

        //- Locate n points. On input cells holds the seeds (resized to n,
        //  new entries -1); on output the cells (-1 outside). Returns the
        //  number of points outside the mesh.
        label locate(const vector* x, const label n, labelList& cells) const;

        //- Locate the owned particles of a store, seeds by index
        label locate(const dem::particleStore& p, labelList& cells) const
        {
            return locate(p.x(), p.nOwned(), cells);
        }

        //- The particle field "cell" of a store (declared if absent)
        static dem::particleField<label>& cellField(dem::particleStore& p);

        //- The particle field "cellDepth" of a store (declared if absent)
        static dem::particleField<scalar>& depthField(dem::particleStore& p);

        //- Locate the owned particles of a store into its cell field
        //- (its values are the seeds) and, if the store has the field
        //- cellDepth (depthField()), the smallest distance of each from
        //- the face planes of its cell, the walk's, into it [m] (0 where
        //- the tree search found the cell; not migrated: 0 after a
        //- migration). Returns the number outside the mesh
        label locate(dem::particleStore& p) const;

        // Statistics of the last locate()

            label nSeedHits() const { return nSeedHits_; }
            label nWalkHits() const { return nWalkHits_; }
            label nTreeSearches() const { return nTreeSearches_; }
            //- Exact tests (points within a margin of a face plane)
            label nExactTests() const { return nExactTests_; }
};

} // End namespace Foam

#endif
