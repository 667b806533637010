#include "noGasCoupling.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(noGasCoupling, 0);
    addToRunTimeSelectionTable(gasCouplingModel, noGasCoupling, dictionary);
}

Foam::noGasCoupling::noGasCoupling
(
    const dictionary& dict,
    const fvMesh& mesh,
    dem::demCloud& cloud
)
:
    gasCouplingModel(mesh, cloud)
{}
