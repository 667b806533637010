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
#include "checkpointFile.H"
#include <memory>
#include <cstring>
#include <cstdint>
#include <vector>
#include "OSspecific.H"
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
    const bool hdf5 = given.hasExt("h5") || given.hasExt("hdf5");
    // The entries of the other format would be ignored: an error
    for
    (
        const word k
      : hdf5 ? wordList({"column", "header", "separator"})
             : wordList({"dataset", "phase"})
    )
    {
        if (dict.found(k))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << k << "' in dictionary " << dict.name()
                << " does not apply to " << (hdf5 ? "an HDF5" : "a CSV")
                << " file " << given << ": an HDF5 file (.h5, .hdf5) takes "
                << "'dataset' and 'phase', a CSV file 'column', 'header' "
                << "and 'separator'" << nl << exit(FatalIOError);
        }
    }
    if (hdf5)
    {
        return readHdf5Diameters(dict);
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
         || !readNumber(fields[col], di)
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


Foam::scalarList Foam::psdModels::fromFile::readHdf5Diameters
(
    const dictionary& dict
)
{
    fileName file(dict.get<fileName>("file"));
    file.expand();
    // A path: a quoted string ("/particles/d" is not a valid word)
    const std::string dsName
    (
        dict.getOrDefault<string>("dataset", "/particles/d")
    );
    if (dsName.empty() || dsName[0] != '/')
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dataset' = \"" << dsName.c_str() << "\" must be an "
            << "absolute HDF5 path such as \"/particles/d\"" << nl
            << exit(FatalIOError);
    }
    const bool byPhase = dict.found("phase");
    const word phaseName(byPhase ? dict.get<word>("phase") : word::null);
    auto fail = [&](const std::string& what)
    {
        FatalIOErrorInFunction(dict)
            << "HDF5 file " << file << " (entry 'file' of " << dict.name()
            << "): " << what.c_str() << nl << exit(FatalIOError);
    };
    if (!isFile(file)) fail("not found");
    if (H5Fis_hdf5(file.c_str()) <= 0) fail("not an HDF5 file, or truncated");
    const bool checkpoint = checkpointFile::isCheckpoint(file);
    if (byPhase && !checkpoint)
    {
        fail("'phase' selects from a dpmFoam DEM checkpoint, which this is not");
    }

    // A checkpoint through its reader (format checks, every dataset
    // verified); another HDF5 file's dataset verified if it has a checksum
    std::unique_ptr<checkpointFile> cp;
    std::unique_ptr<h5Io::file> other;
    if (checkpoint)
    {
        cp.reset(new checkpointFile(file));
    }
    else
    {
        other.reset(new h5Io::file(h5Io::file::open(file)));
        other->requireChecksums(false);
    }
    const h5Io::file& h = checkpoint ? cp->h5() : *other;
    if (!h.exists(dsName)) fail("no dataset " + dsName);
    const std::vector<double> all = h.readDoubles(dsName, 1);
    std::vector<double> d;
    if (byPhase)
    {
        const label phase = cp->phaseIndex(phaseName);
        if (phase < 0)
        {
            std::string names;
            for (const std::string& nm : cp->phaseNames()) names += " " + nm;
            fail("no phase '" + phaseName + "' (entry 'phase'); the file's phases:" + names);
        }
        const std::string path = dsName.substr(0, dsName.rfind('/')) + "/phase";
        if (!h.exists(path)) fail("no dataset " + path);
        const std::vector<std::int64_t> ph = h.readInts(path, 1);
        if (ph.size() != all.size()) fail(path + " and " + dsName + " differ in length");
        for (size_t i = 0; i < all.size(); ++i)
        {
            if (ph[i] == phase) d.push_back(all[i]);
        }
    }
    else
    {
        d = all;
    }
    if (d.empty()) fail("holds no diameters" + (byPhase ? " of phase " + phaseName : std::string()));
    scalarList out(label(d.size()));
    forAll(out, i)
    {
        if (!(d[i] > 0)) fail("diameter " + std::to_string(i) + " is not positive");
        out[i] = d[i];
    }
    return out;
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
