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

#include "fromFile.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace psdModels
{
    defineTypeNameAndDebug(fromFile, 0);
    addToRunTimeSelectionTable(psdModel, fromFile, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Split a CSV line at sep; trim white space and double quotes of fields
std::vector<std::string> splitFields(const std::string& line, const char sep)
{
    std::vector<std::string> fields;
    std::string::size_type start = 0;

    while (true)
    {
        const auto end = line.find(sep, start);
        std::string f(line.substr(start, end - start));

        const auto first = f.find_first_not_of(" \t\r\"");
        const auto last = f.find_last_not_of(" \t\r\"");
        fields.push_back
        (
            first == std::string::npos ? "" : f.substr(first, last - first + 1)
        );

        if (end == std::string::npos)
        {
            break;
        }
        start = end + 1;
    }

    return fields;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalarList Foam::psdModels::fromFile::readDiameters
(
    const dictionary& dict
)
{
    const fileName given(dict.get<fileName>("file"));
    if (given.hasExt("h5") || given.hasExt("hdf5"))
    {
        FatalIOErrorInFunction(dict)
            << "File " << given << " (entry 'file' of " << dict.name()
            << "): HDF5 input is not yet supported; give a CSV file" << nl
            << exit(FatalIOError);
    }

    const fileName file(dataFile(dict));

    // Column: name or 0-based index
    token colToken(dict.lookup("column"));
    std::string colName;
    label col = -1;
    if (colToken.isLabel())
    {
        col = colToken.labelToken();
    }
    else if (colToken.isWord())
    {
        colName = colToken.wordToken();
    }
    else if (colToken.isString())
    {
        colName = colToken.stringToken();
    }
    if (col < 0 && colName.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'column' in dictionary " << dict.name()
            << " must be a column name or a non-negative index" << nl
            << exit(FatalIOError);
    }

    const bool header = dict.getOrDefault<bool>("header", !colName.empty());
    if (!colName.empty() && !header)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'column' = " << colName.c_str() << " in dictionary "
            << dict.name() << " is a name, which needs 'header true'" << nl
            << exit(FatalIOError);
    }

    const string sepStr(dict.getOrDefault<string>("separator", ","));
    if (sepStr.size() != 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'separator' = \"" << sepStr.c_str()
            << "\" in dictionary " << dict.name()
            << " must be one character" << nl
            << exit(FatalIOError);
    }
    const char sep = sepStr[0];

    const List<dataLine> lines(readDataLines(dict, file));
    label first = 0;

    if (header)
    {
        if (lines.empty())
        {
            FatalIOErrorInFunction(dict)
                << "File " << file << " (entry 'file' of " << dict.name()
                << ") has no header line" << nl
                << exit(FatalIOError);
        }
        first = 1;

        if (!colName.empty())
        {
            const std::vector<std::string> names
            (
                splitFields(lines[0].second, sep)
            );
            const auto iter = std::find(names.begin(), names.end(), colName);
            if (iter == names.end())
            {
                FatalIOErrorInFunction(dict)
                    << "File " << file << " (entry 'file' of "
                    << dict.name() << "): no column '" << colName.c_str()
                    << "' (entry 'column') in the header line '"
                    << lines[0].second.c_str() << "'" << nl
                    << exit(FatalIOError);
            }
            col = label(iter - names.begin());
        }
    }

    scalarList d(lines.size() - first);

    for (label i = first; i < lines.size(); ++i)
    {
        const std::vector<std::string> fields
        (
            splitFields(lines[i].second, sep)
        );

        scalar& di = d[i - first];
        if
        (
            col >= label(fields.size())
         || !readScalar(fields[col], di)
         || !(di > 0)
        )
        {
            FatalIOErrorInFunction(dict)
                << "File " << file << " (entry 'file' of " << dict.name()
                << "), line " << lines[i].first << ": column " << col
                << " (entry 'column') is missing or not a positive"
                << " diameter in '" << lines[i].second.c_str() << "'" << nl
                << exit(FatalIOError);
        }
    }

    if (d.empty())
    {
        FatalIOErrorInFunction(dict)
            << "File " << file << " (entry 'file' of " << dict.name()
            << ") holds no diameters" << nl
            << exit(FatalIOError);
    }

    return d;
}


Foam::scalar Foam::psdModels::fromFile::weightedSum
(
    const label k,
    const scalar c
) const
{
    scalar sum = 0;
    scalar prev = 0;
    forAll(sorted_, i)
    {
        sum += (cumWeight_[i] - prev)*std::pow(sorted_[i] - c, scalar(k));
        prev = cumWeight_[i];
    }

    return sum;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::psdModels::fromFile::fromFile(const dictionary& dict)
:
    psdModel(dict),
    diameters_(readDiameters(dict)),
    sorted_(diameters_),
    cumWeight_(diameters_.size())
{
    std::sort(sorted_.begin(), sorted_.end());
    minD_ = sorted_.first();
    maxD_ = sorted_.last();

    scalar sum = 0;
    forAll(sorted_, i)
    {
        sum += massBasis() ? 1/std::pow(sorted_[i], 3) : 1;
        cumWeight_[i] = sum;
    }
    for (scalar& w : cumWeight_)
    {
        w /= sum;
    }
    cumWeight_.last() = 1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::psdModels::fromFile::sample(std::mt19937_64& gen) const
{
    const scalar u = canonical(gen);

    label i =
        std::upper_bound(cumWeight_.begin(), cumWeight_.end(), u)
      - cumWeight_.begin();

    return sorted_[min(i, sorted_.size() - 1)];
}


Foam::scalar Foam::psdModels::fromFile::numberMean() const
{
    return weightedSum(1, 0);
}


Foam::scalar Foam::psdModels::fromFile::numberStdDev() const
{
    return std::sqrt(weightedSum(2, numberMean()));
}


Foam::scalar Foam::psdModels::fromFile::massMean() const
{
    return weightedSum(4, 0)/weightedSum(3, 0);
}


Foam::scalar Foam::psdModels::fromFile::cdf(const scalar d) const
{
    const label n =
        std::upper_bound(sorted_.begin(), sorted_.end(), d) - sorted_.begin();

    return n ? cumWeight_[n - 1] : 0;
}


// ************************************************************************* //
