#include "monitorModel.H"
#include "demDictRead.H"

Foam::autoPtr<Foam::dem::monitorModel> Foam::dem::monitorModel::New
(
    const word& name,
    const dictionary& dict,
    const demCloud& cloud,
    const fileName& outputDir,
    const std::shared_ptr<massLedger>& ledger
)
{
    const word modelType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown monitor type " << modelType << " for monitor " << name
            << nl << "Valid types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    if (modelType == "discharge")
    {
        checkKeywords
        (
            dict,
            wordList({"type", "fines", "nSamples", "startTime", "startWith", "writeInterval"})
        );
    }
    if (modelType == "bed")
    {
        checkKeywords
        (
            dict,
            wordList({"type", "origin", "direction", "fraction", "writeInterval"})
        );
    }
    return cstrIter()(name, dict, cloud, outputDir, ledger);
}
