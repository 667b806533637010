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

#include "normal.H"
#include "standardNormal.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{
    defineTypeNameAndDebug(normal, 0);
    addToRunTimeSelectionTable(psdModel, normal, dictionary);
}
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::psdModels::normal::basisPdf(const scalar d) const
{
    const scalar z = (d - mu_)/sigma_;
    return std::exp(-0.5*z*z);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModels::normal::normal(const dictionary& dict)
:
    psdModel(dict),
    mu_(dict.get<scalar>("mean")),
    sigma_(readPositive(dict, "standardDeviation")),
    alpha_(0),
    beta_(0)
{
    readBounds(dict);
    checkInBounds(dict, "mean", mu_);

    alpha_ = (minD_ - mu_)/sigma_;
    beta_ = (maxD_ - mu_)/sigma_;

    if (massBasis())
    {
        convertMassBasis(dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModels::normal::sample(std::mt19937_64& gen) const
{
    const scalar u = canonical(gen);

    if (massBasis())
    {
        return massToNumber().inverse(u);
    }

    const scalar d =
        mu_ + sigma_*standardNormal::sampleTruncated(alpha_, beta_, u);

    return min(max(d, minD_), maxD_);
}


Foam::scalar Foam::psdModels::normal::cdf(const scalar d) const
{
    if (massBasis())
    {
        return massToNumber().cdf(d);
    }

    return standardNormal::truncatedCdf(alpha_, beta_, (d - mu_)/sigma_);
}


// ************************************************************************* //
