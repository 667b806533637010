#include "inflowPatch.H"
#include "demDictRead.H"

Foam::autoPtr<Foam::dem::inflowPatch> Foam::dem::inflowPatch::New
(
    const dictionary& dict
)
{
    const word patchType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(patchType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown inflow patch type " << patchType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    wordList known({"type"});
    if (patchType == "disc") known.append(wordList({"centre", "normal", "radius"}));
    if (patchType == "polygon") known.append(word("points"));
    checkKeywords(dict, known);
    return cstrIter()(dict);
}
