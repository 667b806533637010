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
    (<time>/lagrangian/<cloudName>), the number of particles per cell
    (<time>/particleCount, a volScalarField: decomposePar's weightField to
    balance a parallel run by particles, see doc/parallel.md) and as VTK (VTK/<cloudName>_<i>.vtp
    with the series VTK/<cloudName>.pvd), and print what writing cost.

    Every entry of demProperties must be known: an unknown one (a typo)
    is an error naming the nearest known keyword. Top-level entries used
    as $variables in the file or defined in a file it #includes
    (caseSettings) are case variables and allowed.

    A particle that leaves the domain away from an outlet is removed at
    once and counted as lost (dem::domainGuard): the domain is the box
    'domain { min ..; max ..; }' of demProperties, by default the mesh's
    bounding box (checked after every DEM step), and the mesh itself
    (checked at every fluid step, removeLost()).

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
    Retention: after each checkpoint only the keep latest complete ones
    are kept (demCheckpoint::purge; never the one the run restarted
    from); keep defaults to controlDict's purgeWrite (0: keep all), which
    OpenFOAM applies to the time directories (the lagrangian cloud).
    \table
        Property               | Description                | Required | Default
        checkpoint/write       | write checkpoints          | no       | true
        checkpoint/checkpointWallInterval | wall-clock interval [s], 0 off | no | 0
        checkpoint/keep        | checkpoints kept, 0 all    | no       | purgeWrite
        initialPacking/file    | checkpoint to take the particles from | no |
        initialPacking/phases  | phase names to take        | no       | all
        initialPacking/offset  | translation [m]            | no       | (0 0 0)
    \endtable
    \verbatim
    checkpoint { write true; checkpointWallInterval 3600; keep 2; }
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
#include "meshProcessorDomain.H"
#include "lagrangianCloudWriter.H"
#include "vtkCloudWriter.H"
#include "autoPtr.H"
#include "massLedger.H"
#include <memory>
#include <set>

namespace Foam
{

class demCaseFunctions
{
    const fvMesh& mesh_;
    dem::demCloud& cloud_;
    const dictionary outputDict_;
    const word cloudName_;
    particleLocator locator_;
    //- This processor's subdomain (parallel runs)
    autoPtr<meshProcessorDomain> domain_;
    lagrangianCloudWriter lagWriter_;
    autoPtr<vtkCloudWriter> vtkWriter_;
    std::shared_ptr<dem::massLedger> ledger_;
    const dictionary& demDict_;
    bool writeCheckpoints_;
    scalar wallInterval_;
    scalar lastCheckpointWall_;
    //- Checkpoints kept (0: all); the restart source; files known complete
    label keep_;
    fileName restartFile_;
    std::set<std::string> complete_;

    //- Read the cloud and the functions' state of the start time
    bool readRestart();
    void readState();
    void writeState() const;

    //- Give the domain guard the mesh as its inside test
    void guardMesh();

    //- Write the number of particle centres per cell, particleCount (the
    //- weightField of decomposePar, to balance a run by particles)
    void writeParticleCount() const;

public:

    demCaseFunctions
    (
        const fvMesh& mesh,
        dem::demCloud& cloud,
        const dictionary& demDict,
        const fileName& restartCheckpoint = fileName::null
    );

    //- Check demProperties before anything is built from it: every entry
    //- known (else the nearest known keyword is named), phase and wall
    //- material names unique in the file
    static void check(const dictionary& demDict);

    //- FatalIOError unless deltaT > 0, endTime > startTime and the DEM
    //- step fits in deltaT, in every gasCoupling mode: the fluid step is
    //- at least one DEM step (none: the DEM steps to the end of each fluid
    //- step; coupled: it sub-cycles ceil(deltaT/dtDEM) >= 1 equal steps,
    //- and an adjustable deltaT needs maxCo > 0 and maxDeltaT >= dtDEM);
    //- call once the particles of the start are in the cloud
    void checkTimeSteps();

    //- Write a checkpoint of the current time
    void writeCheckpoint();

    //- Write a checkpoint if the wall-clock interval has passed, and the
    //- one a cloud function asked for (writeRequestedCheckpoint)
    void checkpointIfDue();

    //- The checkpoint a cloud function asked for in this fluid step
    //- (demCloud::requestCheckpoint: a gate's opening, the settled bed),
    //- as checkpoints/<name>_<time>.h5, never purged
    void writeRequestedCheckpoint();

    //- Remove, as lost, the particles outside the mesh that no outlet
    //- claims (see dem::domainGuard; the guard checks the domain box,
    //- by default the mesh's bounding box, after every DEM step).
    //- located: the particle field "cell" is that of the current
    //- positions (gasCouplingModel::locatesParticles), not located again
    void removeLost(const bool located = false);

    //- Print the insertion, discharge and loss summary
    void report(Ostream& os) const;

    //- Write the cloud at the current (write) time
    void write();
};

} // End namespace Foam

#endif
