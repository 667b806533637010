/*---------------------------------------------------------------------------*\
Class
    Foam::dividedVoidFraction

Description
    Satellite-point void fraction (CFDEM's dividedVoidFraction, Lethe's
    satellite point method SPM): the sphere is represented by 29 points,
    each standing for 1/29 of its volume, and each point's share goes to
    the cell that contains it.

    The point set, for a particle of radius R at x:
      - the centre x (the inner sphere of radius R (1/29)^(1/3));
      - two shells of 14 points each, x + r_s e_j, with the directions e_j
        the 6 axis directions (+-1,0,0), (0,+-1,0), (0,0,+-1) and the 8
        cube diagonals (+-1,+-1,+-1)/sqrt(3), at the radius that halves the
        volume of the shell the 14 points represent:
        r_1 = R (8/29)^(1/3) = 0.6510 R (shell between (1/29)^(1/3) R and
        (15/29)^(1/3) R) and r_2 = R (22/29)^(1/3) = 0.9120 R (shell
        between (15/29)^(1/3) R and R).
    CFDEM's set has the same structure (1 + 2 x 14 points) with radii
    0.6239 R and 0.9179 R and, instead of the cube diagonals, 8 directions
    at polar angles pi/4 and 3pi/4, whose second moment is anisotropic;
    with the cube diagonals every direction's second moment is 1/3, as
    for the sphere's surface.
    Volumes are conserved exactly; the split across a plane is resolved to
    within the point resolution: the fraction beyond a plane at distance h
    from the centre differs from the spherical-cap fraction
    (1 - h/R)^2 (2 + h/R)/4 by at most 4.5/29 = 0.155 (half of the 9
    points on the plane through the centre, h -> 0) and by 0.04 on average
    over 0 < h < R (both tested).

    Each satellite point is located by a walk from the particle's cell
    across the face whose plane it is farthest outside of (the walk of
    particleLocator, its face planes) until it is inside all face planes
    of a cell: exact for cells with planar faces, as blockMesh's; for
    warped faces the planes of the face centres and area vectors decide.
    Shortcuts that give the walk's result without walking: a particle
    whose outer shell (radius 0.912 R) lies inside all face planes of its
    cell puts its whole volume there (known without a plane when the
    locate's depth, the particle field cellDepth, exceeds that radius); otherwise only the planes the outer
    shell crosses are tested, the points' distances from them formed from
    the centre's and the directions' projections on the normal; a point
    beyond such a face goes to the cell across it without a walk when it
    is inside that cell's other planes the outer shell crosses (all of
    the face's points at once when there are none). A point beyond a
    boundary face, or a walk longer than 8 steps, is left to the
    particleLocator's search (exact; needed only where the domain is not
    convex). In a parallel run a point outside this processor's mesh goes
    to the cell of the processor that holds it (voidFractionModel's shares
    on other processors); a point outside the whole mesh (beyond a wall)
    gives its share back to the particle's own cell, so the solid volume
    is conserved.
    The mesh must not move (the locator's planes are those of the start).

Usage
    \verbatim
    voidFraction
    {
        type    divided;    // no further entries
    }
    \endverbatim

SourceFiles
    dividedVoidFraction.C
\*---------------------------------------------------------------------------*/
#ifndef dividedVoidFraction_H
#define dividedVoidFraction_H

#include "voidFractionModel.H"
#include "FixedList.H"

namespace Foam
{

class dividedVoidFraction
:
    public voidFractionModel
{
    //- Offsets of the satellite points for a unit radius (the centre first)
    List<vector> satellites_;

    //- The 14 unit directions of the shells; satellite point 1 + 2 d is
    //- at radius r1_ along direction d, point 2 + 2 d at r2_
    List<vector> directions_;
    //- Their components
    FixedList<scalar, 14> dirX_;
    FixedList<scalar, 14> dirY_;
    FixedList<scalar, 14> dirZ_;
    scalar r1_;
    scalar r2_;

    //- Radius of the outer shell of points, for a unit radius
    scalar reach_;

    //- The particle field cellDepth of the store (set by the locate), or
    //- nullptr
    const scalar* depth_ = nullptr;

    //- Satellite points that fell outside the mesh at the last weights()
    label nPointsOutside_;

    //- Walk steps before the locator's search
    label maxWalk_;

    //- Work lists, sized for the cell with the most faces: the face
    //- entries of the particle's cell whose planes the points can cross,
    //- the centre's signed distances from them, their outward normals,
    //- and the number of points beyond each (the last entry: in the cell)
    labelList crossing_;
    scalarList crossingDistance_;
    List<vector> crossingNormal_;
    labelList count_;

    //- Per satellite point of the current particle: the crossing face it
    //- is farthest beyond (or the number of crossing faces: inside all)
    FixedList<label, 29> beyondOf_;

    //- Cell of a satellite point (-1 outside), walking from celli
    label findCell(const point& x, label celli) const;

    //- The face entries of celli, except that of facei, whose planes the
    //- sphere of radius reach at x crosses (or touches), into crossing_,
    //- crossingDistance_ and crossingNormal_ from entry m0; the new size
    label crossingPlanes
    (
        const point& x,
        const scalar reach,
        const label celli,
        const label facei,
        const label m0
    );

    //- Add w to the current particle's entry of cell c (from entry start)
    void add(const label start, const label c, const scalar w);

    void beginWeights() override;
    void addParticle(const point& x, const scalar d, const label celli) override;

public:

    TypeName("divided");

    //- Number of satellite points (including the centre)
    static const label nPoints = 29;

    dividedVoidFraction
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const particleLocator& locator
    );

    //- Satellite-point offsets for a unit radius
    const List<vector>& satelliteOffsets() const { return satellites_; }

    //- Satellite points outside the mesh at the last weights() (their
    //- shares went to the particles' own cells)
    label nPointsOutside() const { return nPointsOutside_; }
};

} // End namespace Foam

#endif
