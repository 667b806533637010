#include "region.H"

Foam::autoPtr<Foam::dem::region> Foam::dem::region::New
(
    const dictionary& dict,
    const fileName& surfaceDir
)
{
    const word regionType(dict.get<word>("type"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(regionType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown region type " << regionType << nl
            << "Valid types: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return cstrIter()(dict, surfaceDir);
}
