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
    auto checkPhases = [&perPhase](const dictionary& d)
    {
        if (!d.isDict("phases")) return;
        for (const entry& e : d.subDict("phases"))
        {
            if (e.isDict()) checkKeywords(e.dict(), perPhase);
        }
    };
    checkPhases(dict);
    if (modelType == "fillRegion" && dict.found("stages"))
    {
        // Stages replace the single stage's region and phases
        for (const word k : {"region", "phases"})
        {
            if (dict.found(k))
            {
                FatalIOErrorInFunction(dict)
                    << "Injection " << name << ": give either 'stages' or "
                    << "'region' and 'phases', not both (entry '" << k
                    << "' would be ignored)" << exit(FatalIOError);
            }
        }
        for (const dictionary& sd : dict.get<List<dictionary>>("stages"))
        {
            checkKeywords(sd, wordList({"region", "phases", "U"}));
            checkPhases(sd);
        }
    }
    return cstrIter()(name, dict, cloud, surfaceDir, ledger);
}
