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

#include "psdModel.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(psdModel, 0);
    defineRunTimeSelectionTable(psdModel, dictionary);
}


const Foam::Enum<Foam::psdModel::basis> Foam::psdModel::basisNames
({
    { basis::number, "number" },
    { basis::mass, "mass" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::scalar;
using Foam::label;

//- Number of quadrature intervals between the bounds
constexpr label nQuadratureIntervals = 4096;

//- Five-point Gauss-Legendre rule on [-1, 1]
constexpr scalar glNode[5] =
{
    -0.9061798459386640, -0.5384693101056831, 0.0,
    0.5384693101056831, 0.9061798459386640
};
constexpr scalar glWeight[5] =
{
    0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
    0.4786286704993665, 0.2369268850561891
};

//- Geometric quadrature grid containing every break point
Foam::scalarList quadratureGrid(const Foam::scalarList& breaks)
{
    const scalar logRange = std::log(breaks.last()/breaks.first());

    Foam::DynamicList<scalar> grid(nQuadratureIntervals + breaks.size());
    grid.append(breaks.first());

    for (label i = 0; i < breaks.size() - 1; ++i)
    {
        const scalar ratio = breaks[i + 1]/breaks[i];
        const label n = Foam::max
        (
            label(2),
            label(std::ceil(nQuadratureIntervals*std::log(ratio)/logRange))
        );
        for (label j = 1; j < n; ++j)
        {
            grid.append(breaks[i]*std::pow(ratio, scalar(j)/n));
        }
        grid.append(breaks[i + 1]);
    }

    return Foam::scalarList(std::move(grid));
}

} // End anonymous namespace


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::psdModel::canonical(std::mt19937_64& gen)
{
    // 53 random bits, offset by half a unit: never 0, never 1
    return (scalar(gen() >> 11) + 0.5)*0x1.0p-53;
}


Foam::scalar Foam::psdModel::readPositive
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);

    if (!(value > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value << " in dictionary "
            << dict.name() << " must be > 0" << nl
            << exit(FatalIOError);
    }

    return value;
}


void Foam::psdModel::readBounds(const dictionary& dict)
{
    minD_ = readPositive(dict, "minDiameter");
    maxD_ = readPositive(dict, "maxDiameter");

    if (minD_ >= maxD_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minDiameter' = " << minD_
            << " must be smaller than 'maxDiameter' = " << maxD_
            << " in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }
}


void Foam::psdModel::checkInBounds
(
    const dictionary& dict,
    const word& key,
    const scalar value
) const
{
    if (value < minD_ || value > maxD_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << value
            << " in dictionary " << dict.name()
            << " lies outside [minDiameter, maxDiameter] = ["
            << minD_ << ", " << maxD_ << "]" << nl
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::psdModel::basisPdf(const scalar) const
{
    FatalErrorInFunction
        << "psdModel " << type() << " has no density" << nl
        << abort(FatalError);

    return 0;
}


Foam::scalarList Foam::psdModel::breakPoints() const
{
    return scalarList({minD_, maxD_});
}


Foam::scalar Foam::psdModel::numberPdf(const scalar d) const
{
    const scalar f = basisPdf(d);
    return massBasis() ? f/(d*d*d) : f;
}


Foam::scalar Foam::psdModel::numberIntegral
(
    const label k,
    const scalar c
) const
{
    const scalarList grid(quadratureGrid(breakPoints()));

    scalar sum = 0;
    for (label i = 0; i < grid.size() - 1; ++i)
    {
        const scalar half = 0.5*(grid[i + 1] - grid[i]);
        const scalar mid = 0.5*(grid[i + 1] + grid[i]);

        scalar s = 0;
        for (label q = 0; q < 5; ++q)
        {
            const scalar d = mid + half*glNode[q];
            s += glWeight[q]*numberPdf(d)*std::pow(d - c, scalar(k));
        }
        sum += half*s;
    }

    return sum;
}


void Foam::psdModel::convertMassBasis(const dictionary& dict)
{
    const scalarList grid(quadratureGrid(breakPoints()));

    scalarList F(grid.size(), Zero);
    for (label i = 0; i < grid.size() - 1; ++i)
    {
        const scalar half = 0.5*(grid[i + 1] - grid[i]);
        const scalar mid = 0.5*(grid[i + 1] + grid[i]);

        scalar s = 0;
        for (label q = 0; q < 5; ++q)
        {
            s += glWeight[q]*numberPdf(mid + half*glNode[q]);
        }
        F[i + 1] = F[i] + half*s;
    }

    if (!(F.last() > 0) || !std::isfinite(F.last()))
    {
        FatalIOErrorInFunction(dict)
            << "The mass distribution of dictionary " << dict.name()
            << " cannot be converted to a number distribution:"
            << " integral of f_m(d)/d^3 = " << F.last() << nl
            << exit(FatalIOError);
    }

    massToNumber_.reset(new psdTable(grid, F));
}


const Foam::psdTable& Foam::psdModel::massToNumber() const
{
    return *massToNumber_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModel::psdModel(const dictionary& dict)
:
    dictName_(dict.name()),
    basis_(basisNames.getOrDefault("basis", dict, basis::number)),
    minD_(0),
    maxD_(0),
    massToNumber_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModel::numberMean() const
{
    return numberIntegral(1, 0)/numberIntegral(0, 0);
}


Foam::scalar Foam::psdModel::numberStdDev() const
{
    const scalar mean = numberMean();
    return std::sqrt(numberIntegral(2, mean)/numberIntegral(0, 0));
}


Foam::scalar Foam::psdModel::massMean() const
{
    return numberIntegral(4, 0)/numberIntegral(3, 0);
}


void Foam::psdModel::report(Ostream& os) const
{
    os  << "Particle size distribution " << type()
        << " (" << dictName_ << ")" << nl
        << "    basis                  " << basisNames[basis_] << nl
        << "    diameter bounds [m]    " << minD_ << " " << maxD_ << nl
        << "    number mean [m]        " << numberMean() << nl
        << "    number std dev [m]     " << numberStdDev() << nl
        << "    mass mean d43 [m]      " << massMean() << nl;
}


// ************************************************************************* //
