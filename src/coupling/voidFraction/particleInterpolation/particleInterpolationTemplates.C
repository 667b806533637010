#include "volPointInterpolation.H"

template<class Type>
Foam::label Foam::particleInterpolation::interpolate
(
    const GeometricField<Type, fvPatchField, volMesh>& field,
    List<Type>& values
) const
{
    values.setSize(cell_.size());
    return interpolate(field, values.data());
}


template<class Type>
Foam::label Foam::particleInterpolation::interpolate
(
    const GeometricField<Type, fvPatchField, volMesh>& field,
    Type* values
) const
{
    const label n = cell_.size();
    const Field<Type>& psi = field.primitiveField();
    if (scheme_ == "cell")
    {
        for (label i = 0; i < n; ++i)
        {
            values[i] = cell_[i] < 0 ? Zero : psi[cell_[i]];
        }
        return nOutside_;
    }

    // The point values of interpolationCellPoint
    const tmp<GeometricField<Type, pointPatchField, pointMesh>> tpsip =
        volPointInterpolation::New(mesh_).interpolate
        (
            field,
            "volPointInterpolate(" + field.name() + ')',
            true
        );
    const Field<Type>& psip = tpsip().primitiveField();
    for (label i = 0; i < n; ++i)
    {
        if (cell_[i] < 0)
        {
            values[i] = Zero;
            continue;
        }
        const barycentric& b = coordinates_[i];
        const triFace& t = tri_[i];
        values[i] =
            psi[cell_[i]]*b[0]
          + psip[t[0]]*b[1]
          + psip[t[1]]*b[2]
          + psip[t[2]]*b[3];
    }
    return nOutside_;
}
