#include "twoWayCoupling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(twoWayCoupling, 0);
    addToRunTimeSelectionTable(gasCouplingModel, twoWayCoupling, dictionary);
}

Foam::twoWayCoupling::twoWayCoupling
(
    const dictionary& dict,
    const fvMesh& mesh,
    dem::demCloud& cloud
)
:
    vansCoupling(dict, mesh, cloud, true)
{}
