/*---------------------------------------------------------------------------*\
Class
    Foam::demCheckpoint

Description
    Checkpoint and exact restart of the DEM state in HDF5: one file per
    checkpoint (<case>/checkpoints/demState_<timeName>.h5), one contiguous
    dataset per field. The layout is in doc/fileFormats.md; the Python
    reader is tools/python/demCheckpoint.py.

    What is saved: every particle (every field the particle store declares
    with the restart flag: id, x, U, omega, f, t, d, phase and those a model
    adds; in the store's order), the pair histories (two ids, spring), the wall
    histories (id, wall, feature, spring), the engine counters (time, step,
    time step, skin, neighbour builds, displacement bound), the wall
    displacements, the state dictionary of every cloudFunction (OpenFOAM
    dictionary text, 17 digits), the mass ledger (counts, fixed-point
    masses, removal events, lost particles), the phase table and demProperties (text and
    FNV-1a hash).

    Exact restart: write() first calls demCloud::prepareCheckpoint() (a
    neighbour-list rebuild without reorder, in the running simulation),
    restore() rebuilds the same way from the identical state, so a serial
    run interrupted at a checkpoint and restarted is bitwise identical to
    the uninterrupted one (which also wrote the checkpoint).

    Writing is atomic: the file is written as <file>.tmp<pid> (the
    master's pid), closed, fsync'ed and renamed by the master; the root
    attribute \c complete is written last. Reading verifies every
    dataset's checksum; a truncated or corrupted file is a FatalError
    naming the file and the object.

    Parallel: one file, written collectively (parallel HDF5, MPI-IO):
    every processor writes its particles and contact histories as its
    rows at its offset, with checksums keyed by the particle ids (and a
    pair's ids, a wall contact's id, wall and feature) and reduced, so the
    same state written on any number of processors has the same checksums
    (h5Io.H). readShare() reads collectively, each processor a block of the
    rows; addParticles() sends each particle to the processor that owns
    it (demCloud::ownersOfLocal) and restore() each contact history to the
    owners of its particles. So a checkpoint restarts on any number of
    processors. The same loader (load()) adds the particles of
    initialPacking; checkpointFile (src/fileFormats) is the one reader of
    the format, also for the fromFile size distribution.

SourceFiles
    demCheckpoint.C
\*---------------------------------------------------------------------------*/
#ifndef demCheckpoint_H
#define demCheckpoint_H

#include "demCloud.H"
#include "massLedger.H"
#include "fileName.H"
#include <string>
#include <vector>
#include <utility>
#include <set>

namespace Foam
{

class Time;

class demCheckpoint
{
public:

    //- Format version written in the root attribute formatVersion
    static const label formatVersion = 2;

    //- Everything a checkpoint holds
    struct data
    {
        fileName file;
        // Root attributes
        scalar runTime = 0;
        label timeIndex = 0;
        std::string timeName;
        std::string demProperties;
        std::string demPropertiesHash;
        std::int64_t nextId = 0;
        // Phase table
        std::vector<std::string> phaseNames;
        std::vector<double> phaseDensity;
        //- Particles: every restart field, in the saved order; mass and
        //- inertia from the file's phase densities. Of a distributed read
        //- this processor's share of the rows only
        dem::particleStore particles;
        //- Particles in the file
        label nTotal = 0;
        //- Particles and contact histories are this processor's share
        //- of the file's rows (readShare in parallel)
        bool distributed = false;
        // Engine: counters and contact histories (distributed: a share)
        dem::demCloud::engineState engine;
        // Walls
        std::vector<std::string> wallNames;
        std::vector<vector> wallDisplacement;
        // Functions: name, state dictionary text
        std::vector<std::pair<std::string, std::string>> functions;
        // Ledger
        bool hasLedger = false;
        std::vector<label> nInserted, nRemoved;
        std::vector<dem::massLedger::exactMass> mInserted, mRemoved;
        std::vector<dem::massLedger::event> events;
        //- Lost particles (absent from files of earlier versions: zero)
        std::vector<label> nLost;
        std::vector<dem::massLedger::exactMass> mLost;

        label size() const { return particles.nOwned(); }
    };

    //- FNV-1a 64-bit hash as 16 hex digits
    static std::string hash(const std::string& s);

    //- Dictionary as text with 17 significant digits
    static std::string toText(const dictionary& d);

    //- Create the checkpoint directory if needed; FatalError naming the
    //  cause if it cannot be (a file of that name, permissions)
    static void checkDirectory(const fileName& dir);

    //- checkpoints/demState_<timeName>.h5 under dir
    static fileName fileFor(const fileName& dir, const word& timeName);

    //- Write the cloud (calls cloud.prepareCheckpoint()) atomically; in
    //- parallel collectively, every processor its rows
    static void write
    (
        const fileName& file,
        dem::demCloud& cloud,
        const dem::massLedger* ledger,
        const dictionary& demDict,
        const scalar runTime = 0,
        const label timeIndex = 0,
        const word& timeName = word::null
    );

    //- Read and verify every row on this process (independent of the
    //- other processors); FatalError if truncated or corrupt. The restart
    //- fields read are the built-in ones and those layout declares
    //- besides (a field missing in the file keeps its default, with a
    //- warning)
    static data read
    (
        const fileName& file,
        const dem::particleStore* layout = nullptr
    );

    //- As read, but in parallel collectively: each processor reads a
    //- block of the particle and contact-history rows (distributed);
    //- serial: read
    static data readShare
    (
        const fileName& file,
        const dem::particleStore* layout = nullptr
    );

    //- True if the file verifies (verifyFile); why: the message if not
    static bool valid(const fileName& file, std::string& why);

    //- Format checks, every dataset of the layout present and every
    //- checksum verified, one dataset in memory at a time; FatalError
    static void verifyFile(const fileName& file);

    //- Checkpoints in dir by time (from the root attribute), ascending
    static std::vector<std::pair<scalar, fileName>> list(const fileName& dir);

    //- The latest checkpoint of dir that verifies (warning for every
    //  newer one that does not); empty if none
    static fileName latestValid(const fileName& dir);

    //- Retention: delete the checkpoints of dir that are older than the
    //  keep (>= 1) latest complete ones at or before time t. Checkpoints
    //  after t (of an earlier, longer run) are left alone, and so is
    //  protect (the one the run restarted from). A file in complete (those
    //  this run wrote) counts as complete, any other is verified (read())
    //  once and added to complete if it verifies. Returns the deleted files
    static std::vector<fileName> purge
    (
        const fileName& dir,
        const label keep,
        const scalar t,
        const fileName& protect,
        std::set<std::string>& complete
    );

    //- Delete <dir>/demState_*.h5.tmp<pid> files that an interrupted
    //  write left (their process no longer runs); returns them
    static std::vector<fileName> removeStaleTmp(const fileName& dir);

    //- FatalError unless the file's phase table equals the case's
    //  (names in order, densities), naming the mismatch
    static void checkPhases(const data& d, const dem::materialTable& m);

    //- Add rows of particles (every restart field, ids kept) to the
    //- cloud: in serial in row order; in parallel each on the processor
    //- that owns it, in row order, those outside every subdomain on the
    //- master (collective). replicated: every processor holds the same
    //- rows (the master's are taken), else each its own. Mass and inertia
    //- from the case's densities
    static void load
    (
        const dem::particleStore& rows,
        dem::demCloud& cloud,
        const bool replicated
    );

    //- Add the particles with their ids (restart; load()): in serial in
    //- the saved order
    static void addParticles(const data& d, dem::demCloud& cloud);

    //- Restore engine, walls, function states and ledger (after
    //  addParticles and after the functions were added); the contact
    //  histories of a distributed read go to the owners of their
    //  particles (collective)
    static void restore
    (
        const data& d,
        dem::demCloud& cloud,
        dem::massLedger* ledger
    );

    //- Restart: checkPhases, addParticles, restore (functions must exist)
    static void restart
    (
        const fileName& file,
        dem::demCloud& cloud,
        dem::massLedger* ledger
    );

    //- Add the particles of a checkpoint of another case: phases by name,
    //  new ids in file order, forces and histories not taken; read with
    //  readShare and added with load(). Dictionary: file, optional
    //  phases (names to take), offset (translation [m]). Returns the
    //  number added
    static label addPacking(const dictionary& dict, dem::demCloud& cloud);

    //- Choose the restart checkpoint for an application before the mesh
    //  is read: with startFrom latestTime the latest complete checkpoint
    //  (falling back, with a warning, past truncated or corrupt ones),
    //  otherwise the one of the start time; sets the run time to the
    //  checkpoint's. Returns the file, or empty (no checkpoint)
    static fileName selectStart(Time& runTime);

private:

    static data readPart
    (
        const fileName& file,
        const dem::particleStore* layout,
        const bool collective
    );
};

} // End namespace Foam

#endif
