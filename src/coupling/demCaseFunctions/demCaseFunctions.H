/*---------------------------------------------------------------------------*\
Class
    Foam::demCaseFunctions

Description
    What an OpenFOAM case does around the DEM cloud: on start, read the
    cloud of the start time if there is one (startFrom latestTime continues
    a run from its written positions, velocities, diameters, phases and
    ids); create the insertion, outlet and monitor functions of
    demProperties; at each write time, locate the particles in the mesh
    and write the cloud as an OpenFOAM lagrangian cloud
    (<time>/lagrangian/<cloudName>) and as VTK (VTK/<cloudName>_<i>.vtp
    with the series VTK/<cloudName>.pvd), and print what writing cost.

Usage
    In constant/demProperties:
    \table
        Property         | Description                        | Required | Default
        cloudName        | name of the written cloud          | no       | demCloud
        writeVTK         | also write .vtp/.pvd               | no       | true
        compressionLevel | zlib level of the .vtp, 1..9        | no       | 1
    \endtable
    \verbatim
    output { cloudName demCloud; writeVTK true; compressionLevel 1; }
    \endverbatim

SourceFiles
    demCaseFunctions.C
\*---------------------------------------------------------------------------*/
#ifndef demCaseFunctions_H
#define demCaseFunctions_H

#include "demCloud.H"
#include "fvMesh.H"
#include "particleLocator.H"
#include "lagrangianCloudWriter.H"
#include "vtkCloudWriter.H"
#include "autoPtr.H"
#include "massLedger.H"
#include <memory>

namespace Foam
{

class demCaseFunctions
{
    const fvMesh& mesh_;
    dem::demCloud& cloud_;
    const dictionary outputDict_;
    const word cloudName_;
    particleLocator locator_;
    labelList cells_;
    lagrangianCloudWriter lagWriter_;
    autoPtr<vtkCloudWriter> vtkWriter_;
    std::shared_ptr<dem::massLedger> ledger_;

    //- Read the cloud and the functions' state of the start time
    bool readRestart();
    void readState();
    void writeState() const;

public:

    demCaseFunctions
    (
        const fvMesh& mesh,
        dem::demCloud& cloud,
        const dictionary& demDict
    );

    //- Print the insertion and discharge summary
    void report(Ostream& os) const;

    //- Write the cloud at the current (write) time
    void write();
};

} // End namespace Foam

#endif
