#include "outletModel.H"
#include "demDictRead.H"

Foam::autoPtr<Foam::dem::outletModel> Foam::dem::outletModel::New
(
    const word& name,
    const dictionary& dict,
    const fileName& surfaceDir,
    const std::shared_ptr<massLedger>& ledger
)
{
    const word modelType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown outlet type " << modelType << " for outlet " << name
            << nl << "Valid types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    wordList known({"type", "checkInterval", "openTime", "closeTime"});
    if (modelType == "plane") known.append(wordList({"point", "normal"}));
    if (modelType == "outsideRegion") known.append(word("region"));
    checkKeywords(dict, known);
    return cstrIter()(name, dict, surfaceDir, ledger);
}
