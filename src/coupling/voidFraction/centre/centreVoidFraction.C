#include "centreVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
    defineTypeNameAndDebug(centreVoidFraction, 0);
    addToRunTimeSelectionTable(voidFractionModel, centreVoidFraction, dictionary);
}


Foam::centreVoidFraction::centreVoidFraction
(
    const dictionary& dict,
    const fvMesh& mesh,
    const particleLocator& locator
)
:
    voidFractionModel(mesh, locator),
    nLarge_(0),
    warned_(false)
{
    for (const word& key : dict.toc())
    {
        if (key != "type")
        {
            FatalIOErrorInFunction(dict)
                << "voidFraction centre takes no entry " << key
                << exit(FatalIOError);
        }
    }
}


void Foam::centreVoidFraction::addParticle
(
    const point&,
    const scalar d,
    const label celli
)
{
    if (pow3(d) > mesh_.V()[celli])
    {
        ++nLarge_;
    }
    append(celli, 1);
}


void Foam::centreVoidFraction::endWeights()
{
    if (nLarge_ > 0 && !warned_)
    {
        warned_ = true;
        WarningInFunction
            << "voidFraction centre: " << nLarge_ << " particles are larger"
               " than their cells (d^3 > cell volume); their cells' solid"
               " fraction may exceed 1. Use voidFraction divided (particles"
               " about the cell size) or kernel (particles larger than the"
               " cells)" << endl;
    }
}
