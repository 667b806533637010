#include "voidFractionModel.H"

Foam::autoPtr<Foam::voidFractionModel> Foam::voidFractionModel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const particleLocator& locator
)
{
    if (!dict.found("type"))
    {
        FatalIOErrorInFunction(dict)
            << "voidFraction: missing entry type (valid: "
            << dictionaryConstructorTablePtr_->sortedToc() << ')'
            << exit(FatalIOError);
    }
    const word modelType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown voidFraction type " << modelType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    Info<< "Void fraction: " << modelType << endl;
    return autoPtr<voidFractionModel>(cstrIter()(dict, mesh, locator));
}
