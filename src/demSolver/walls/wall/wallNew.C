#include "wall.H"
#include "demDictRead.H"

Foam::autoPtr<Foam::dem::wall> Foam::dem::wall::New
(
    const word& name,
    const dictionary& dict,
    const fileName& surfaceDir,
    const materialTable& materials
)
{
    const word wallType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(wallType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown wall type " << wallType << " for wall " << name << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    wordList known({"type", "material", "velocity", "activeFrom", "activeUntil", "openWhen"});
    if (wallType == "plane") known.append(wordList({"point", "normal"}));
    if (wallType == "triSurface") known.append(wordList({"file", "binSize", "maxBins"}));
    checkKeywords(dict, known);
    return autoPtr<wall>(cstrIter()(name, dict, surfaceDir, materials));
}
