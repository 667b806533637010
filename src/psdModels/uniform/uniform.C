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

#include "uniform.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{
    defineTypeNameAndDebug(uniform, 0);
    addToRunTimeSelectionTable(psdModel, uniform, dictionary);
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::psdModels::uniform::basisPdf(const scalar d) const
{
    return (d >= minD_ && d <= maxD_) ? 1 : 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModels::uniform::uniform(const dictionary& dict)
:
    psdModel(dict)
{
    readBounds(dict);

    if (massBasis())
    {
        convertMassBasis(dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModels::uniform::sample(std::mt19937_64& gen) const
{
    const scalar u = canonical(gen);

    if (massBasis())
    {
        return massToNumber().inverse(u);
    }

    return minD_ + (maxD_ - minD_)*u;
}


Foam::scalar Foam::psdModels::uniform::cdf(const scalar d) const
{
    if (massBasis())
    {
        return massToNumber().cdf(d);
    }

    return min(max((d - minD_)/(maxD_ - minD_), scalar(0)), scalar(1));
}


// ************************************************************************* //
