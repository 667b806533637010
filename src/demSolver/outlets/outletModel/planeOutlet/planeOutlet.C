#include "planeOutlet.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(planeOutlet, 0);
    addToRunTimeSelectionTable(outletModel, planeOutlet, dictionary);
}
}


Foam::dem::planeOutlet::planeOutlet
(
    const word& name,
    const dictionary& dict,
    const fileName&,
    const std::shared_ptr<massLedger>& ledger
)
:
    outletModel(name, dict, ledger),
    point_(dict.get<point>("point")),
    normal_(dict.get<vector>("normal"))
{
    if (mag(normal_) <= VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'normal' must be non-zero" << exit(FatalIOError);
    }
    normal_ /= mag(normal_);
}
