/*---------------------------------------------------------------------------*\
Class
    Foam::cloudPositions

Description
    The legacy lagrangian `positions` file of an OpenFOAM cloud, as written
    by particle::writePosition in v1912 and read by ParaView's
    vtkOpenFOAMReader:
    \verbatim
        FoamFile { ... class Cloud<passiveParticle>; object positions; }
        N
        (
        (x y z) celli
        ...
        )
    \endverbatim
    In binary format each entry is the raw block (x y z celli) of
    3 scalars and one label, as OpenFOAM writes it. The write format and
    compression follow the IOobject's Time (controlDict writeFormat,
    writeCompression).

    Writing uses external arrays (no copy); reading fills own lists.

Usage
    \verbatim
        cloudPositions pos(io, x, cells, n);     // io: NO_READ
        pos.write();
        cloudPositions in(ioMustRead);            // reads in the constructor
        const List<vector>& x = in.positions();
    \endverbatim

SourceFiles
    cloudPositions.C
\*---------------------------------------------------------------------------*/
#ifndef cloudPositions_H
#define cloudPositions_H

#include "regIOobject.H"
#include "vectorList.H"
#include "labelList.H"

namespace Foam
{

class cloudPositions
:
    public regIOobject
{
    // Private Data

        //- Positions to write (not owned)
        const vector* xOut_;

        //- Cells to write (not owned)
        const label* cellOut_;

        //- Number of entries to write
        label nOut_;

        //- Positions read
        List<vector> x_;

        //- Cells read
        labelList cells_;

public:

    //- Header class name: that of a passiveParticle cloud
    static const word cloudClassName;


    // Constructors

        //- Construct for writing n entries of x and cells
        cloudPositions
        (
            const IOobject& io,
            const vector* x,
            const label* cells,
            const label n
        );

        //- Construct and read (io must be MUST_READ)
        explicit cloudPositions(const IOobject& io);


    // Member Functions

        //- Header class name
        virtual const word& type() const { return cloudClassName; }

        //- Positions read
        const List<vector>& positions() const { return x_; }

        //- Cells read
        const labelList& cells() const { return cells_; }

        //- Read the list (ASCII or binary)
        virtual bool readData(Istream& is);

        //- Write the list
        virtual bool writeData(Ostream& os) const;
};

} // End namespace Foam

#endif
