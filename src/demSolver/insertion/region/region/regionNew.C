#include "region.H"
#include "demDictRead.H"

Foam::autoPtr<Foam::dem::region> Foam::dem::region::New
(
    const dictionary& dict,
    const fileName& surfaceDir
)
{
    const word regionType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(regionType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown region type " << regionType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    wordList known({"type"});
    if (regionType == "box") known.append(wordList({"min", "max"}));
    if (regionType == "cylinder")
    {
        known.append(wordList({"point1", "point2", "radius"}));
    }
    if (regionType == "triSurface") known.append(word("file"));
    checkKeywords(dict, known);
    return cstrIter()(dict, surfaceDir);
}
