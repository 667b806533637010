#include "meshProcessorDomain.H"
#include "Pstream.H"

Foam::meshProcessorDomain::meshProcessorDomain(const particleLocator& locator)
:
    locator_(locator),
    bounds_(Pstream::nProcs())
{
    bounds_[Pstream::myProcNo()] = boundBox(locator.mesh().points(), false);
    Pstream::gatherList(bounds_);
    Pstream::scatterList(bounds_);
}


bool Foam::meshProcessorDomain::contains(const point& x, label& cell) const
{
    cell = locator_.findCell(x, cell);
    return cell >= 0;
}
