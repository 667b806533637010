/*---------------------------------------------------------------------------*\
Class
    Foam::meshProcessorDomain

Description
    The subdomain of this processor as its part of the decomposed OpenFOAM
    mesh (processor<N>/constant/polyMesh, made by decomposePar): a
    particle belongs to the processor whose cells hold its centre, so that
    the gas coupling (void fraction, drag) finds every particle's cell
    locally. Cells are found by particleLocator (a walk from the
    particle's last cell, the octree otherwise), with the cell
    decomposition of polyMesh::findCell.

    The bounding box of every processor's mesh (gathered once) selects
    where ghosts go.

SourceFiles
    meshProcessorDomain.C
\*---------------------------------------------------------------------------*/
#ifndef meshProcessorDomain_H
#define meshProcessorDomain_H

#include "processorDomain.H"
#include "particleLocator.H"

namespace Foam
{

class meshProcessorDomain
:
    public dem::processorDomain
{
    const particleLocator& locator_;
    List<boundBox> bounds_;

public:

    //- Construct for the locator of this processor's mesh (collective)
    explicit meshProcessorDomain(const particleLocator& locator);

    bool contains(const point& x, label& cell) const override;

    const List<boundBox>& bounds() const override { return bounds_; }
};

} // End namespace Foam

#endif
