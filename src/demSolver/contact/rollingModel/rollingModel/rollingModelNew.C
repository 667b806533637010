#include "rollingModel.H"

Foam::autoPtr<Foam::dem::rollingModel>
Foam::dem::rollingModel::New(const dictionary& demDict)
{
    const word modelType(demDict.getOrDefault<word>("rollingModel", "none"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(demDict)
            << "Unknown rollingModel " << modelType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return autoPtr<rollingModel>
    (
        cstrIter()(demDict.subOrEmptyDict(modelType + "Coeffs"))
    );
}
