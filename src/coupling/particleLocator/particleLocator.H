/*---------------------------------------------------------------------------*\
Class
    Foam::particleLocator

Description
    Finds the mesh cell that contains each DEM particle centre.

    For every particle the last known cell (the seed) is tried first: a
    walk from it crosses, at each step, the face whose plane the point is
    farthest outside of (cheap: one dot product per face), for at most
    maxWalk steps. The cell where the point is inside all face planes is
    confirmed with the exact test. Only if the walk fails (no seed, a
    boundary face, too many steps, or a non-convex cell) is the cell
    octree of meshSearch queried; points outside the mesh bounding box are
    rejected without a search. Particles outside the mesh get -1.
    Containment uses the same cell decomposition as polyMesh::findCell
    (CELL_TETS), so the results agree with mesh.findCell.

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

        //- Statistics of the last locate(): seed hits, neighbour hits,
        //  tree searches
        mutable label nSeedHits_;
        mutable label nWalkHits_;
        mutable label nTreeSearches_;


    // Private Member Functions

        //- Walk from celli; the cell containing p, or -1 if the walk fails
        label walk(const point& p, label celli) const;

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

        //- Locate the owned particles of a store into its cell field
        //- (its values are the seeds). Returns the number outside the mesh
        label locate(dem::particleStore& p) const;

        // Statistics of the last locate()

            label nSeedHits() const { return nSeedHits_; }
            label nWalkHits() const { return nWalkHits_; }
            label nTreeSearches() const { return nTreeSearches_; }
};

} // End namespace Foam

#endif
