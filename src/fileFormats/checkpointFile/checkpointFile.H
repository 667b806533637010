/*---------------------------------------------------------------------------*\
Class
    Foam::checkpointFile

Description
    A DEM checkpoint (doc/fileFormats.md) opened for reading: the format
    checks (format name, complete, version), the phase table and the
    particle datasets, each verified. The one reader of the format: the
    checkpoint restart and initialPacking (demCheckpoint, src/coupling)
    and the fromFile size distribution (src/psdModels) read through it.

    Serial: one process reads every particle. Collective (every
    processor of a parallel run, MPI-IO): each processor reads its share
    of the particle rows, contiguous blocks in processor order, and the
    checksums are reduced.

    Versions read: 1 (every checksum positional) and 2 (row datasets with
    keyed checksums, see h5Io.H); version 2 is written.

SourceFiles
    checkpointFile.C
\*---------------------------------------------------------------------------*/
#ifndef checkpointFile_H
#define checkpointFile_H

#include "h5Io.H"
#include "label.H"

namespace Foam
{

class checkpointFile
{
    h5Io::file h_;
    size_t nParticles_;
    std::pair<size_t, size_t> share_;

    [[noreturn]] void bad(const std::string& what) const;

public:

    //- Root attribute format
    static const char* const formatName;

    //- Format version written in the root attribute formatVersion
    static const label formatVersion = 2;

    //- True if the file is HDF5 with the checkpoint's format attribute
    static bool isCheckpoint(const fileName& name);

    //- Open; FatalError naming the file if it is not a complete
    //- checkpoint of a version this build reads
    explicit checkpointFile(const fileName& name, const bool collective = false);

    const h5Io::file& h5() const { return h_; }
    const fileName& name() const { return h_.name(); }

    //- Particles in the file (attribute nParticles)
    size_t nParticles() const { return nParticles_; }

    //- This processor's particle rows [first, first + second)
    const std::pair<size_t, size_t>& share() const { return share_; }

    //- Whether /particles/<field> exists
    bool hasField(const std::string& field) const;

    //- This processor's rows of /particles/<field> (nCols columns)
    std::vector<double> particleDoubles(const std::string& field, const size_t nCols) const;
    std::vector<std::int64_t> particleInts(const std::string& field, const size_t nCols = 1) const;

    //- Phase table
    std::vector<std::string> phaseNames() const;
    std::vector<double> phaseDensities() const;

    //- Index of a phase by name, -1 if the file has none of that name
    label phaseIndex(const std::string& name) const;
};

} // End namespace Foam

#endif
