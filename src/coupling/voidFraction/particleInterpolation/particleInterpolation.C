#include "particleInterpolation.H"
#include "fvcGrad.H"

Foam::particleInterpolation::particleInterpolation
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    scheme_(dict.getOrDefault<word>("interpolation", "cell"))
{
    if (scheme_ != "cell" && scheme_ != "cellPoint")
    {
        FatalIOErrorInFunction(dict)
            << "Unknown interpolation " << scheme_
            << " (valid: cell, cellPoint)" << exit(FatalIOError);
    }
}


Foam::label Foam::particleInterpolation::interpolateGradient
(
    const volScalarField& field,
    const dem::particleStore& p,
    List<vector>& values
) const
{
    const tmp<volVectorField> tgrad(fvc::grad(field));
    return interpolate(tgrad(), p, values);
}
