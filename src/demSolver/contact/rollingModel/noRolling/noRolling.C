#include "noRolling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(noRolling, 0);
    addToRunTimeSelectionTable(rollingModel, noRolling, dictionary);
}
}
