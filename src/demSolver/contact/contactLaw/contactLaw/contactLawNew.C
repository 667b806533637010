#include "contactLaw.H"

Foam::autoPtr<Foam::dem::contactLaw>
Foam::dem::contactLaw::New(const dictionary& demDict)
{
    const word modelType(demDict.get<word>("contactModel"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(demDict)
            << "Unknown contactModel " << modelType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    Info<< "DEM contact law: " << modelType << endl;
    return autoPtr<contactLaw>
    (
        cstrIter()(demDict.subOrEmptyDict(modelType + "Coeffs"))
    );
}
