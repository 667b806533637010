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

    Writing is atomic: the file is written as <file>.tmp<pid>, flushed,
    closed and renamed; the root attribute \c complete is written last.
    Reading verifies every dataset's checksum; a truncated or corrupted
    file is a FatalError naming the file and the object.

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
    static const label formatVersion = 1;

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
        //- inertia from the file's phase densities
        dem::particleStore particles;
        // Engine: counters and contact histories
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

    //- Gather every processor's particles (restart fields) and contact
    //- histories on the master: all and s there (collective)
    static void gatherState
    (
        const dem::particleStore& p,
        dem::demCloud::engineState& s,
        dem::particleStore& all
    );

    //- Write the cloud (calls cloud.prepareCheckpoint()) atomically; in
    //- parallel the master writes every processor's particles (collective)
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

    //- Read and verify; FatalError if truncated or corrupt. The restart
    //- fields read are the built-in ones and those layout declares
    //- besides (a field missing in the file keeps its default, with a
    //- warning)
    static data read
    (
        const fileName& file,
        const dem::particleStore* layout = nullptr
    );

    //- True if the file reads and verifies; why: the message if not
    static bool valid(const fileName& file, std::string& why);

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

    //- Add the particles in the saved order with their ids (restart)
    static void addParticles(const data& d, dem::demCloud& cloud);

    //- Restore engine, walls, function states and ledger (after
    //  addParticles and after the functions were added)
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
    //  new ids, forces and histories not taken. Dictionary: file, optional
    //  phases (names to take), offset (translation [m]). Returns the
    //  number added
    static label addPacking(const dictionary& dict, dem::demCloud& cloud);

    //- Choose the restart checkpoint for an application before the mesh
    //  is read: with startFrom latestTime the latest complete checkpoint
    //  (falling back, with a warning, past truncated or corrupt ones),
    //  otherwise the one of the start time; sets the run time to the
    //  checkpoint's. Returns the file, or empty (no checkpoint)
    static fileName selectStart(Time& runTime);
};

} // End namespace Foam

#endif
