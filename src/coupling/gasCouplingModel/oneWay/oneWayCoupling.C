#include "oneWayCoupling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(oneWayCoupling, 0);
    addToRunTimeSelectionTable(gasCouplingModel, oneWayCoupling, dictionary);
}

Foam::oneWayCoupling::oneWayCoupling
(
    const dictionary& dict,
    const fvMesh& mesh,
    dem::demCloud& cloud
)
:
    vansCoupling(dict, mesh, cloud, false)
{}
