#include "outsideRegion.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(outsideRegion, 0);
    addToRunTimeSelectionTable(outletModel, outsideRegion, dictionary);
}
}


Foam::dem::outsideRegion::outsideRegion
(
    const word& name,
    const dictionary& dict,
    const fileName& surfaceDir,
    const std::shared_ptr<massLedger>& ledger
)
:
    outletModel(name, dict, ledger),
    region_(region::New(dict.subDict("region"), surfaceDir))
{}
