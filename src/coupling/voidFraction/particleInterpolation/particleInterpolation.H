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

    The interpolator is built once per field and call (for cellPoint that
    is the point field); the tetrahedron of each particle is found over
    the cell's face decomposition without any per-particle allocation,
    and passed to interpolation<Type>::interpolate(barycentric, tetIndices).
    Particles outside the mesh (cell -1) get zero and are counted.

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
        interp.interpolate(U, store, Ug);
        interp.interpolateGradient(p, store, gradP);
    \endverbatim

SourceFiles
    particleInterpolation.C
\*---------------------------------------------------------------------------*/
#ifndef particleInterpolation_H
#define particleInterpolation_H

#include "fvMesh.H"
#include "volFields.H"
#include "particleStore.H"

namespace Foam
{

class particleInterpolation
{
    const fvMesh& mesh_;

    //- cell or cellPoint
    word scheme_;

public:

    //- Construct reading interpolation (default cell) from dict
    particleInterpolation(const dictionary& dict, const fvMesh& mesh);

    const word& scheme() const { return scheme_; }

    //- Values of field at the owned particles of p (values resized to
    //- nOwned). Returns the number of particles outside the mesh
    template<class Type>
    label interpolate
    (
        const GeometricField<Type, fvPatchField, volMesh>& field,
        const dem::particleStore& p,
        List<Type>& values
    ) const;

    //- fvc::grad(field) (the fvSchemes' gradSchemes), interpolated
    label interpolateGradient
    (
        const volScalarField& field,
        const dem::particleStore& p,
        List<vector>& values
    ) const;
};

} // End namespace Foam

#include "particleInterpolationTemplates.C"

#endif
