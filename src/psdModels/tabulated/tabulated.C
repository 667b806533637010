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

#include "tabulated.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{
    defineTypeNameAndDebug(tabulated, 0);
    addToRunTimeSelectionTable(psdModel, tabulated, dictionary);
}
}


const Foam::Enum<Foam::psdModels::tabulated::tableType>
Foam::psdModels::tabulated::tableTypeNames
({
    { tableType::pdf, "pdf" },
    { tableType::cdf, "cdf" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::psdTable> Foam::psdModels::tabulated::readTable
(
    const dictionary& dict
)
{
    const tableType kind = tableTypeNames.get("tableType", dict);
    const fileName file(dataFile(dict));
    const List<dataLine> lines(readDataLines(dict, file));

    scalarList d(lines.size());
    scalarList v(lines.size());

    forAll(lines, i)
    {
        std::string text(lines[i].second);
        std::replace(text.begin(), text.end(), ',', ' ');
        std::istringstream fields(text);

        std::string dStr, vStr, extra;
        fields >> dStr >> vStr >> extra;

        if
        (
            vStr.empty() || !extra.empty()
         || !readNumber(dStr, d[i]) || !readNumber(vStr, v[i])
        )
        {
            FatalIOErrorInFunction(dict)
                << "File " << file << " (entry 'file' of " << dict.name()
                << "), line " << lines[i].first
                << ": expected two numbers 'diameter value', got '"
                << lines[i].second.c_str() << "'" << nl
                << exit(FatalIOError);
        }

        if (!(d[i] > 0) || (i > 0 && !(d[i] > d[i - 1])))
        {
            FatalIOErrorInFunction(dict)
                << "File " << file << " (entry 'file' of " << dict.name()
                << "), line " << lines[i].first << ": diameter " << d[i]
                << " must be positive and strictly ascending" << nl
                << exit(FatalIOError);
        }
    }

    if (d.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "File " << file << " (entry 'file' of " << dict.name()
            << ") has " << d.size() << " data rows; at least 2 needed" << nl
            << exit(FatalIOError);
    }

    scalarList F(d.size(), Zero);

    if (kind == tableType::cdf)
    {
        if (v.first() != 0)
        {
            FatalIOErrorInFunction(dict)
                << "File " << file << " (entry 'file' of " << dict.name()
                << ", tableType cdf): first value " << v.first()
                << " must be 0" << nl
                << exit(FatalIOError);
        }
        for (label i = 1; i < v.size(); ++i)
        {
            if (v[i] < v[i - 1])
            {
                FatalIOErrorInFunction(dict)
                    << "File " << file << " (entry 'file' of "
                    << dict.name() << ", tableType cdf), line "
                    << lines[i].first << ": value " << v[i]
                    << " is smaller than the previous " << v[i - 1]
                    << "; a CDF must be nondecreasing" << nl
                    << exit(FatalIOError);
            }
        }
        F = v;
    }
    else
    {
        forAll(v, i)
        {
            if (!(v[i] >= 0))
            {
                FatalIOErrorInFunction(dict)
                    << "File " << file << " (entry 'file' of "
                    << dict.name() << ", tableType pdf), line "
                    << lines[i].first << ": value " << v[i]
                    << " must be non-negative" << nl
                    << exit(FatalIOError);
            }
            if (i > 0)
            {
                F[i] = F[i - 1] + 0.5*(v[i] + v[i - 1])*(d[i] - d[i - 1]);
            }
        }
    }

    if (!(F.last() > 0))
    {
        FatalIOErrorInFunction(dict)
            << "File " << file << " (entry 'file' of " << dict.name()
            << ", tableType " << tableTypeNames[kind]
            << ") cannot be normalised: total " << F.last()
            << " must be positive" << nl
            << exit(FatalIOError);
    }

    return autoPtr<psdTable>(new psdTable(d, F));
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::psdModels::tabulated::basisPdf(const scalar d) const
{
    return table_->pdf(d);
}


Foam::scalarList Foam::psdModels::tabulated::breakPoints() const
{
    return table_->diameters();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModels::tabulated::tabulated(const dictionary& dict)
:
    psdModel(dict),
    table_(readTable(dict))
{
    minD_ = table_->diameters().first();
    maxD_ = table_->diameters().last();

    if (massBasis())
    {
        convertMassBasis(dict);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModels::tabulated::sample(std::mt19937_64& gen) const
{
    const scalar u = canonical(gen);

    return massBasis() ? massToNumber().inverse(u) : table_->inverse(u);
}


Foam::scalar Foam::psdModels::tabulated::cdf(const scalar d) const
{
    return massBasis() ? massToNumber().cdf(d) : table_->cdf(d);
}


// ************************************************************************* //
