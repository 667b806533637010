/*---------------------------------------------------------------------------*\
Class
    Foam::lagrangianCloudWriter

Description
    Writes the owned DEM particles as an OpenFOAM lagrangian cloud in
    <case>/<time>/lagrangian/<cloudName>/ (processor<N>/ in parallel), so
    that ParaView's built-in OpenFOAM reader (vtkOpenFOAMReader, also the
    ".foam" reader) and OpenFOAM's own tools show them:
    \table
        File      | Type          | Content
        positions | Cloud<passiveParticle> | (x y z) cell per particle [m]
        d         | scalarField   | diameter [m]
        mass      | scalarField   | mass [kg]
        speed     | scalarField   | mag(U) [m/s]
        U         | vectorField   | velocity [m/s]
        omega     | vectorField   | angular velocity [rad/s]
        phase     | labelField    | solid phase index (materialTable)
        id        | labelField    | global particle id
        inMesh    | labelField    | 1 inside the mesh, 0 outside
    \endtable
    All files go through IOField/regIOobject, so the controlDict
    writeFormat (ascii/binary), writePrecision and writeCompression apply.
    ASCII restarts are exact only with writePrecision 17; binary always.

    Particles outside the mesh (located cell -1) are written too, at their
    true position, so that a restart keeps them; their `positions` cell is
    the cell with the nearest centre (OpenFOAM's own cloud reading aborts
    on cell -1; ParaView's reader ignores the cell) and inMesh is 0, to
    filter them out in ParaView (Threshold on inMesh).

Usage
    \table
        Property  | Description                    | Required | Default
        cloudName | name of the lagrangian cloud    | no       | demCloud
    \endtable

    Example:
    \verbatim
        particleLocator locator(mesh);
        lagrangianCloudWriter writer(locator, "demCloud");
        labelList cells;
        locator.locate(cloud.particles(), cells);
        if (runTime.writeTime()) writer.write(cloud.particles(), cells);
    \endverbatim

SourceFiles
    lagrangianCloudWriter.C
\*---------------------------------------------------------------------------*/
#ifndef lagrangianCloudWriter_H
#define lagrangianCloudWriter_H

#include "particleLocator.H"
#include "cloudPositions.H"
#include "dictionary.H"

namespace Foam
{

class lagrangianCloudWriter
{
    // Private Data

        //- Locator (mesh, nearest cell of outside particles)
        const particleLocator& locator_;

        //- Name of the cloud
        word cloudName_;

public:

    // Constructors

        //- Construct from components
        lagrangianCloudWriter
        (
            const particleLocator& locator,
            const word& cloudName = "demCloud"
        );

        //- Construct from a dictionary (see Usage)
        lagrangianCloudWriter
        (
            const particleLocator& locator,
            const dictionary& dict
        );


    // Member Functions

        const word& cloudName() const { return cloudName_; }

        //- Write the owned particles of p at the mesh's current time;
        //  cells: located cells of the owned particles (-1 outside).
        //  Returns the cloud directory.
        fileName write
        (
            const dem::particleStore& p,
            const labelUList& cells
        ) const;
};

} // End namespace Foam

#endif
