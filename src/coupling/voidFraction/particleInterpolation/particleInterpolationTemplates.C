#include "interpolation.H"
#include "tetIndices.H"
#include "voidFractionModel.H"

template<class Type>
Foam::label Foam::particleInterpolation::interpolate
(
    const GeometricField<Type, fvPatchField, volMesh>& field,
    const dem::particleStore& p,
    List<Type>& values
) const
{
    const label n = p.nOwned();
    const label* cell = voidFractionModel::cells(p);
    const vector* x = p.x();
    values.setSize(n);

    autoPtr<interpolation<Type>> interp =
        interpolation<Type>::New(scheme_, field);
    const bool cellPoint = (scheme_ == "cellPoint");

    label nOutside = 0;
    for (label i = 0; i < n; ++i)
    {
        const label celli = cell[i];
        if (celli < 0)
        {
            values[i] = Zero;
            ++nOutside;
        }
        else if (!cellPoint)
        {
            values[i] = interp->interpolate(x[i], celli);
        }
        else
        {
            // The tet of the cell's decomposition containing x (the one
            // with the largest smallest barycentric coordinate: >= 0 inside)
            tetIndices best;
            barycentric bBest(-GREAT, -GREAT, -GREAT, -GREAT);
            scalar mBest = -GREAT;
            for (const label facei : mesh_.cells()[celli])
            {
                const label nTets = mesh_.faces()[facei].size() - 2;
                for (label tetPti = 1; tetPti <= nTets; ++tetPti)
                {
                    const tetIndices tetIs(celli, facei, tetPti);
                    const barycentric b =
                        tetIs.tet(mesh_).pointToBarycentric(x[i]);
                    const scalar m = cmptMin(b);
                    if (m > mBest)
                    {
                        mBest = m;
                        bBest = b;
                        best = tetIs;
                    }
                }
                if (mBest >= 0)
                {
                    break;
                }
            }
            values[i] = interp->interpolate(bBest, best);
        }
    }
    return nOutside;
}
