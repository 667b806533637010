#include "rollingModel.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(rollingModel, 0);
    defineRunTimeSelectionTable(rollingModel, dictionary);
}
}
