#include "gasCouplingModel.H"

namespace Foam
{
    defineTypeNameAndDebug(gasCouplingModel, 0);
    defineRunTimeSelectionTable(gasCouplingModel, dictionary);
}

Foam::gasCouplingModel::gasCouplingModel
(
    const fvMesh& mesh,
    dem::demCloud& cloud
)
:
    mesh_(mesh),
    cloud_(cloud)
{}
