#include "particleForce.H"

Foam::autoPtr<Foam::dem::particleForce> Foam::dem::particleForce::New
(
    const word& type,
    const dictionary& dict,
    const vector& g
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown particle force " << type << nl
            << "    Valid particle forces: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return cstrIter()(type, dict, g);
}
