/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | dpmFoam: CFD-DEM on OpenFOAM
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of dpmFoam, built on OpenFOAM (GPL v3 or later).
\*---------------------------------------------------------------------------*/

#include "dragModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}


const Foam::Enum<Foam::dragModel::formulation>
Foam::dragModel::formulationNames
({
    { formulation::A, "A" },
    { formulation::B, "B" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModel::dragModel
(
    const dictionary& dict,
    const dictionary& coeffs,
    const formulation form
)
:
    alphaMin_(alphaMinDefault),
    formulation_(form)
{
    // alphaMin in the law's Coeffs wins over the coupling dictionary's
    const dictionary& src = coeffs.found("alphaMin") ? coeffs : dict;
    alphaMin_ = src.getOrDefault<scalar>("alphaMin", alphaMinDefault);

    if (!(alphaMin_ > 0 && alphaMin_ < 1))
    {
        FatalIOErrorInFunction(src)
            << "Entry 'alphaMin' = " << alphaMin_ << " in dictionary "
            << src.name() << " must lie in (0, 1): it is the lower limit"
            << " of the gas fraction seen by the drag law" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dragModel::Cd
(
    const scalar Re,
    const scalar alpha,
    const scalar y
) const
{
    return 24*sqr(alpha)*F(Re, alpha, y)/Re;
}


void Foam::dragModel::diameterRatios
(
    const labelUList& cell,
    const UList<scalar>& d,
    const label nCells,
    UList<scalar>& dSauter,
    UList<scalar>& y
)
{
    if
    (
        cell.size() != d.size() || y.size() != d.size()
     || dSauter.size() != nCells
    )
    {
        FatalErrorInFunction
            << "Sizes differ: " << cell.size() << " cells, " << d.size()
            << " diameters, " << y.size() << " ratios; " << dSauter.size()
            << " Sauter diameters for " << nCells << " cells"
            << abort(FatalError);
    }

    scalarField sumD2(nCells, Zero);
    dSauter = Zero;
    forAll(d, i)
    {
        const label c = cell[i];
        if (c >= 0)
        {
            const scalar d2 = sqr(d[i]);
            sumD2[c] += d2;
            dSauter[c] += d2*d[i];
        }
    }
    forAll(dSauter, c)
    {
        if (sumD2[c] > 0)
        {
            dSauter[c] /= sumD2[c];
        }
    }
    forAll(d, i)
    {
        const label c = cell[i];
        y[i] = c >= 0 ? d[i]/dSauter[c] : 1;
    }
}


void Foam::dragModel::report(Ostream& os) const
{
    os  << "Drag: " << type() << ", formulation "
        << formulationNames[formulation_] << ", alphaMin " << alphaMin_
        << endl;
}


// ************************************************************************* //
