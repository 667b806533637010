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

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include "psdModel.H"
#include "IFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::psdModel::dataFile(const dictionary& dict)
{
    fileName file(dict.get<fileName>("file"));
    file.expand();

    if (!isFile(file))
    {
        FatalIOErrorInFunction(dict)
            << "Cannot find the file '" << file
            << "' of entry 'file' in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }

    return file;
}


bool Foam::psdModel::readNumber(const std::string& text, scalar& value)
{
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos) return false;
    const char* begin = text.c_str() + first;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || errno == ERANGE) return false;
    while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
    if (*end != '\0' || !std::isfinite(v) || std::abs(v) >= 1e300)
    {
        return false;
    }
    value = v;
    return true;
}


Foam::List<Foam::psdModel::dataLine> Foam::psdModel::readDataLines
(
    const dictionary& dict,
    const fileName& file
)
{
    IFstream is(file);

    if (!is.good())
    {
        FatalIOErrorInFunction(dict)
            << "Cannot read the file '" << file
            << "' of entry 'file' in dictionary " << dict.name() << nl
            << exit(FatalIOError);
    }

    DynamicList<dataLine> lines;
    std::string line;
    label lineNo = 0;

    while (std::getline(is.stdStream(), line))
    {
        ++lineNo;

        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#')
        {
            continue;
        }
        const auto last = line.find_last_not_of(" \t\r");

        lines.append(dataLine(lineNo, line.substr(first, last - first + 1)));
    }

    return List<dataLine>(std::move(lines));
}


// ************************************************************************* //
