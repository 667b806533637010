#include "constantTorque.H"
#include "addToRunTimeSelectionTable.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(constantTorque, 0);
    addToRunTimeSelectionTable(rollingModel, constantTorque, dictionary);
}
}

Foam::dem::constantTorque::constantTorque(const dictionary& dict)
:
    omegaMin_(readScalarInRangeOrDefault(dict, "omegaMin", 1e-6, 0, 1e300, true))
{}
