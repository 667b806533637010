#include "wall.H"
#include "materialTable.H"
#include "demDictRead.H"

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(wall, 0);
    defineRunTimeSelectionTable(wall, dictionary);
}
}

Foam::dem::wall::wall
(
    const word& name,
    const dictionary& dict,
    const materialTable& materials
)
:
    name_(name),
    material_(materials.index(dict.get<word>("material"), dict)),
    velocity_(dict.getOrDefault<vector>("velocity", Zero)),
    activeFrom_
    (
        readScalarInRangeOrDefault(dict, "activeFrom", -unbounded, -unbounded, unbounded)
    ),
    activeUntil_
    (
        readScalarInRangeOrDefault(dict, "activeUntil", unbounded, -unbounded, unbounded)
    ),
    displacement_(Zero)
{
    if (activeUntil_ <= activeFrom_)
    {
        FatalIOErrorInFunction(dict)
            << "Wall " << name_ << ": activeUntil " << activeUntil_
            << " must be later than activeFrom " << activeFrom_
            << exit(FatalIOError);
    }
}
