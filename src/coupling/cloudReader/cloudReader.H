/*---------------------------------------------------------------------------*\
Class
    Foam::cloudReader

Description
    Reads a cloud written by lagrangianCloudWriter back from
    <case>/<time>/lagrangian/<cloudName>/ (positions, d, U, omega, phase,
    id) into lists, for a restart (startFrom latestTime). ASCII or binary,
    compressed or not, as OpenFOAM's IOField reads them. The sizes of all
    files must agree (FatalError otherwise).

Usage
    \table
        Argument  | Description                      | Required | Default
        mesh      | registry of the case (polyMesh)   | yes      |
        cloudName | name of the lagrangian cloud       | yes      |
        timeName  | time folder                        | no  | current time
    \endtable

    Example:
    \verbatim
        if (cloudReader::found(mesh, "demCloud"))
        {
            cloudReader in(mesh, "demCloud");
            in.addTo(cloud.particles(), cloud.materials());
        }
    \endverbatim

SourceFiles
    cloudReader.C
\*---------------------------------------------------------------------------*/
#ifndef cloudReader_H
#define cloudReader_H

#include "polyMesh.H"
#include "particleStore.H"
#include "materialTable.H"
#include "vectorList.H"
#include "scalarList.H"

namespace Foam
{

class cloudReader
{
    // Private Data

        //- The particles: positions and every field a particle store
        //- declares for both output and restart
        dem::particleStore particles_;

        //- Cells of the positions file
        labelList cells_;


public:

    // Static Functions

        //- Is there a cloud (a positions file) at timeName?
        static bool found
        (
            const polyMesh& mesh,
            const word& cloudName,
            const word& timeName = word::null
        );


    // Constructors

        //- Read the cloud at timeName (default: the current time)
        cloudReader
        (
            const polyMesh& mesh,
            const word& cloudName,
            const word& timeName = word::null
        );


    // Member Functions

        label size() const { return particles_.nOwned(); }
        //- The particles read, in file order (mass and inertia unset)
        const dem::particleStore& particles() const { return particles_; }
        const labelList& cells() const { return cells_; }

        //- Largest id read (-1 if none)
        dem::particleStore::idType maxId() const;

        //- Add all particles to p with their ids (addWithId), densities
        //  from the materials; FatalError for an unknown phase
        void addTo
        (
            dem::particleStore& p,
            const dem::materialTable& materials
        ) const;
};

} // End namespace Foam

#endif
