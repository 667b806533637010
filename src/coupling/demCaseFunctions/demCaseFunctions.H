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

    Checkpoints (HDF5, see demCheckpoint and doc/fileFormats.md): at every
    write time, and every checkpointWallInterval seconds of wall-clock
    time, <case>/checkpoints/demState_<time>.h5. A restart (see
    demCheckpoint::selectStart) continues exactly from it. A fresh start
    can take the particles of another case's checkpoint (initialPacking).
    \table
        Property               | Description                | Required | Default
        checkpoint/write       | write checkpoints          | no       | true
        checkpoint/checkpointWallInterval | wall-clock interval [s], 0 off | no | 0
        initialPacking/file    | checkpoint to take the particles from | no |
        initialPacking/phases  | phase names to take        | no       | all
        initialPacking/offset  | translation [m]            | no       | (0 0 0)
    \endtable
    \verbatim
    checkpoint { write true; checkpointWallInterval 3600; }
    initialPacking { file "../settled/checkpoints/demState_0.5.h5"; }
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
    lagrangianCloudWriter lagWriter_;
    autoPtr<vtkCloudWriter> vtkWriter_;
    std::shared_ptr<dem::massLedger> ledger_;
    const dictionary& demDict_;
    bool writeCheckpoints_;
    scalar wallInterval_;
    scalar lastCheckpointWall_;

    //- Read the cloud and the functions' state of the start time
    bool readRestart();
    void readState();
    void writeState() const;

public:

    demCaseFunctions
    (
        const fvMesh& mesh,
        dem::demCloud& cloud,
        const dictionary& demDict,
        const fileName& restartCheckpoint = fileName::null
    );

    //- Write a checkpoint of the current time
    void writeCheckpoint();

    //- Write a checkpoint if the wall-clock interval has passed
    void checkpointIfDue();

    //- Print the insertion and discharge summary
    void report(Ostream& os) const;

    //- Write the cloud at the current (write) time
    void write();
};

} // End namespace Foam

#endif
