/*---------------------------------------------------------------------------*\
Class
    Foam::dem::processorDomain

Description
    The subdomain of this processor, as the DEM engine sees it in a
    parallel run: a particle belongs to the processor whose subdomain
    holds its centre. The engine knows no mesh: the coupling library
    implements this with the processor's part of the OpenFOAM mesh
    (meshProcessorDomain: a particle belongs to the processor of its cell),
    so that ownership follows decomposePar's decomposition, whatever its
    method (simple, hierarchical, scotch: arbitrary processor boundaries).

    bounds() are the bounding boxes of every processor's subdomain (the
    same list on every processor): the ghost selection sends a particle to
    each processor whose box lies within interaction range, a superset of
    the processors that need it.

SourceFiles
    (abstract)
\*---------------------------------------------------------------------------*/
#ifndef dem_processorDomain_H
#define dem_processorDomain_H

#include "boundBox.H"
#include "List.H"

namespace Foam
{
namespace dem
{

class processorDomain
{
public:

    virtual ~processorDomain() = default;

    //- True if x lies in this processor's subdomain. cell: the particle's
    //- last known cell on input (-1: none), its cell on output (-1 if not
    //- in this subdomain)
    virtual bool contains(const point& x, label& cell) const = 0;

    //- Bounding boxes of every processor's subdomain
    virtual const List<boundBox>& bounds() const = 0;
};

} // End namespace dem
} // End namespace Foam

#endif
