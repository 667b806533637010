#include "injectionModel.H"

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
    return cstrIter()(name, dict, cloud, surfaceDir, ledger);
}
