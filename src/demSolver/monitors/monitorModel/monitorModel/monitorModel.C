#include "monitorModel.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(monitorModel, 0);
    defineRunTimeSelectionTable(monitorModel, dictionary);
}
}


Foam::dem::monitorModel::monitorModel
(
    const word& name,
    const fileName& outputDir,
    const std::shared_ptr<massLedger>& ledger
)
:
    cloudFunction(name),
    ledger_(ledger),
    outputDir_(outputDir)
{
    if (!ledger_)
    {
        FatalErrorInFunction
            << "Monitor " << name << ": no mass ledger" << abort(FatalError);
    }
}
