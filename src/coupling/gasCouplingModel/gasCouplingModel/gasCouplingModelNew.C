#include "gasCouplingModel.H"

Foam::autoPtr<Foam::gasCouplingModel> Foam::gasCouplingModel::New
(
    const dictionary& demDict,
    const fvMesh& mesh,
    dem::demCloud& cloud
)
{
    const word modelType(demDict.getOrDefault<word>("gasCoupling", "none"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(demDict)
            << "Unknown gasCoupling " << modelType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    Info<< "Gas coupling: " << modelType << endl;
    return autoPtr<gasCouplingModel>
    (
        cstrIter()(demDict.subOrEmptyDict(modelType + "Coeffs"), mesh, cloud)
    );
}
