#include "inflowPatch.H"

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
    return cstrIter()(dict);
}
