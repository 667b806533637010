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

#include "fixed.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{
    defineTypeNameAndDebug(fixed, 0);
    addToRunTimeSelectionTable(psdModel, fixed, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModels::fixed::fixed(const dictionary& dict)
:
    psdModel(dict)
{
    minD_ = readPositive(dict, "diameter");
    maxD_ = minD_;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModels::fixed::sample(std::mt19937_64&) const
{
    return minD_;
}


Foam::scalar Foam::psdModels::fixed::numberMean() const
{
    return minD_;
}


Foam::scalar Foam::psdModels::fixed::numberStdDev() const
{
    return 0;
}


Foam::scalar Foam::psdModels::fixed::massMean() const
{
    return minD_;
}


Foam::scalar Foam::psdModels::fixed::cdf(const scalar d) const
{
    return d < minD_ ? 0 : 1;
}


// ************************************************************************* //
