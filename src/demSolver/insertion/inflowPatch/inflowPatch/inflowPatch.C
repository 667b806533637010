#include "inflowPatch.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(inflowPatch, 0);
    defineRunTimeSelectionTable(inflowPatch, dictionary);
}
}
