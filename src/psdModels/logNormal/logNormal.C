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

#include "logNormal.H"
#include "standardNormal.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{
    defineTypeNameAndDebug(logNormal, 0);
    addToRunTimeSelectionTable(psdModel, logNormal, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::psdModels::logNormal::readParameters(const dictionary& dict)
{
    const bool arithmetic =
        dict.found("mean") || dict.found("standardDeviation");
    const bool logarithmic = dict.found("muLn") || dict.found("sigmaLn");

    if (arithmetic == logarithmic)
    {
        FatalIOErrorInFunction(dict)
            << "Dictionary " << dict.name() << " must give either"
            << " 'mean' and 'standardDeviation' (of d) or"
            << " 'muLn' and 'sigmaLn' (of ln d), not "
            << (arithmetic ? "both" : "neither") << nl
            << exit(FatalIOError);
    }

    if (arithmetic)
    {
        const scalar m = readPositive(dict, "mean");
        const scalar s = readPositive(dict, "standardDeviation");

        sigmaLn_ = std::sqrt(std::log1p(sqr(s/m)));
        muLn_ = std::log(m) - 0.5*sqr(sigmaLn_);
    }
    else
    {
        muLn_ = dict.get<scalar>("muLn");
        sigmaLn_ = readPositive(dict, "sigmaLn");
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::psdModels::logNormal::basisPdf(const scalar d) const
{
    const scalar z = (std::log(d) - muLn_)/sigmaLn_;
    return std::exp(-0.5*z*z)/d;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModels::logNormal::logNormal(const dictionary& dict)
:
    psdModel(dict),
    muLn_(0),
    sigmaLn_(1),
    alpha_(0),
    beta_(0)
{
    readParameters(dict);
    readBounds(dict);

    checkInBounds
    (
        dict,
        dict.found("mean") ? "mean" : "exp(muLn + sigmaLn^2/2)",
        std::exp(muLn_ + 0.5*sqr(sigmaLn_))
    );

    alpha_ = (std::log(minD_) - muLn_)/sigmaLn_;
    beta_ = (std::log(maxD_) - muLn_)/sigmaLn_;

    if (massBasis())
    {
        convertMassBasis(dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModels::logNormal::sample(std::mt19937_64& gen) const
{
    const scalar u = canonical(gen);

    if (massBasis())
    {
        return massToNumber().inverse(u);
    }

    const scalar d = std::exp
    (
        muLn_ + sigmaLn_*standardNormal::sampleTruncated(alpha_, beta_, u)
    );

    return min(max(d, minD_), maxD_);
}


Foam::scalar Foam::psdModels::logNormal::cdf(const scalar d) const
{
    if (massBasis())
    {
        return massToNumber().cdf(d);
    }
    if (d <= minD_)
    {
        return 0;
    }

    return standardNormal::truncatedCdf
    (
        alpha_,
        beta_,
        (std::log(d) - muLn_)/sigmaLn_
    );
}


// ************************************************************************* //
