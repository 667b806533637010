/*---------------------------------------------------------------------------*\
Class
    Foam::particleInterpolation

Description
    Mesh -> particle: interpolates gas fields (velocity, void fraction,
    the pressure gradient) to every owned particle at its position, in its
    cell (the particle field "cell" set by particleLocator::locate), with
    OpenFOAM's interpolation<Type> classes:

      - cell: the value of the particle's cell (interpolationCell);
      - cellPoint: linear in the tetrahedron (cell centre, face triangle)
        that contains the particle, with the point values of
        volPointInterpolation (interpolationCellPoint); exact for a linear
        field at interior points of a uniform mesh.

    setPositions() takes the particles' cells and, for cellPoint, finds
    the tetrahedron of each particle and its barycentric coordinates, once
    for all the fields interpolated at these positions: the tetrahedron
    of the particle's last setPositions() (particle fields tetFace and
    tetPt, which follow the particles, with the cell it was found in and
    its three face points, tetCell and tetPoint0-2, so that a particle
    still in that cell needs no face lookup) if it is of the same cell and
    still holds the point (all coordinates >= 0); otherwise the face whose
    pyramid (apex the cell centre) contains the point is the one of the
    largest ((x - C) & S_f)/((C_f - C) & S_f), and its triangles are
    tested first; if none contains the point, every tetrahedron of the
    cell is tested and the one with the largest smallest barycentric
    coordinate taken (as before the shortcut). interpolate() then needs,
    per field, the point values (volPointInterpolation, as
    interpolationCellPoint) and per particle the weighted sum of its
    cell's and three points' values, which is interpolationCellPoint's
    value to the last bit. Particles outside the mesh (cell -1) get zero
    and are counted.

    Parallel: values are those of the processor's own mesh.

Usage
    \table
        Property      | Description              | Required | Default
        interpolation | cell or cellPoint        | no       | cell
    \endtable

    \verbatim
        interpolation   cellPoint;
    \endverbatim

    In code:
    \verbatim
        particleInterpolation interp(dict, mesh);
        List<vector> Ug;                 // kept between calls
        interp.setPositions(store);      // once for the fields below
        interp.interpolate(U, Ug);
        interp.interpolateGradient(p, gradP);
    \endverbatim

SourceFiles
    particleInterpolation.C
\*---------------------------------------------------------------------------*/
#ifndef particleInterpolation_H
#define particleInterpolation_H

#include "fvMesh.H"
#include "volFields.H"
#include "particleStore.H"
#include "barycentric.H"
#include "triFace.H"
#include "tetIndices.H"

namespace Foam
{

class particleInterpolation
{
    const fvMesh& mesh_;

    //- cell or cellPoint
    word scheme_;

    //- At the positions of the last setPositions(): each particle's cell
    //- (-1 outside) and, for cellPoint, the three face points of its
    //- tetrahedron and its barycentric coordinates (cell centre first)
    labelList cell_;
    List<triFace> tri_;
    List<barycentric> coordinates_;
    label nOutside_;

    //- Tetrahedron of x in celli, its face points and the coordinates of x
    void findTet
    (
        const point& x,
        const label celli,
        tetIndices& tet,
        triFace& tri,
        barycentric& b
    ) const;

    //- Whether tet (face facei, point tetPti) is one of celli's
    bool isTetOf(const label facei, const label tetPti, const label celli)
    const;

public:

    //- Construct reading interpolation (default cell) from dict
    particleInterpolation(const dictionary& dict, const fvMesh& mesh);

    const word& scheme() const { return scheme_; }

    //- Take the positions and cells (field "cell") of the owned particles
    //- of p, for the following interpolate() calls. Returns the number of
    //- particles outside the mesh
    label setPositions(dem::particleStore& p);

    //- Values of field at the positions of the last setPositions()
    //- (values resized to their number). Returns the number outside
    template<class Type>
    label interpolate
    (
        const GeometricField<Type, fvPatchField, volMesh>& field,
        List<Type>& values
    ) const;

    //- The same into values[0] to values[n - 1], n the number of positions
    template<class Type>
    label interpolate
    (
        const GeometricField<Type, fvPatchField, volMesh>& field,
        Type* values
    ) const;

    //- Values of field at the owned particles of p (setPositions(p) and
    //- interpolate(field, values))
    template<class Type>
    label interpolate
    (
        const GeometricField<Type, fvPatchField, volMesh>& field,
        dem::particleStore& p,
        List<Type>& values
    )
    {
        setPositions(p);
        return interpolate(field, values);
    }

    //- fvc::grad(field) (the fvSchemes' gradSchemes), interpolated at the
    //- positions of the last setPositions()
    label interpolateGradient
    (
        const volScalarField& field,
        List<vector>& values
    ) const;

    //- The same into values[0] to values[n - 1]
    label interpolateGradient
    (
        const volScalarField& field,
        vector* values
    ) const;

    //- fvc::grad(field) interpolated at the owned particles of p
    label interpolateGradient
    (
        const volScalarField& field,
        dem::particleStore& p,
        List<vector>& values
    )
    {
        setPositions(p);
        return interpolateGradient(field, values);
    }
};

} // End namespace Foam

#include "particleInterpolationTemplates.C"

#endif
