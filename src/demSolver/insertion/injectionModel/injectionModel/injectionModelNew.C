#include "injectionModel.H"
#include "demDictRead.H"

Foam::autoPtr<Foam::dem::injectionModel> Foam::dem::injectionModel::New
(
    const word& name,
    const dictionary& dict,
    demCloud& cloud,
    const fileName& surfaceDir,
    const std::shared_ptr<massLedger>& ledger
)
{
    const word modelType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown injection type " << modelType << " for injection "
            << name << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    // Entries of each model, and of its per-phase sub-dictionaries
    wordList known({"type", "seed", "phases"}), perPhase({"sizeDistribution"});
    if (modelType == "massInflow")
    {
        known.append
        (
            wordList
            ({
                "patch", "startTime", "endTime", "thickness",
                "insertionInterval", "maxAttempts"
            })
        );
        perPhase.append(wordList({"U", "alpha", "massFlowRate", "totalMass"}));
    }
    else if (modelType == "fillRegion")
    {
        known.append
        (
            wordList({"startTime", "maxFailures", "U", "region", "stages"})
        );
        perPhase.append(wordList({"mass", "number", "volumeFraction"}));
    }
    else
    {
        return cstrIter()(name, dict, cloud, surfaceDir, ledger);
    }
    checkKeywords(dict, known);
    if (dict.isDict("phases"))
    {
        for (const entry& e : dict.subDict("phases"))
        {
            if (e.isDict()) checkKeywords(e.dict(), perPhase);
        }
    }
    return cstrIter()(name, dict, cloud, surfaceDir, ledger);
}
