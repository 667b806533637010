#include "checkpointFile.H"
#include "error.H"
#include <algorithm>

const char* const Foam::checkpointFile::formatName = "dpmFoam DEM checkpoint";


bool Foam::checkpointFile::isCheckpoint(const fileName& name)
{
    if (H5Fis_hdf5(name.c_str()) <= 0) return false;
    const h5Io::file h = h5Io::file::open(name);
    return h.hasAttr("/", "format") && h.attrString("/", "format") == formatName;
}


void Foam::checkpointFile::bad(const std::string& what) const
{
    FatalErrorInFunction
        << "Checkpoint " << h_.name() << ": " << what.c_str() << exit(FatalError);
    std::abort();
}


Foam::checkpointFile::checkpointFile(const fileName& name, const bool collective)
:
    h_(h5Io::file::open(name, collective)),
    nParticles_(0),
    share_(0, 0)
{
    if (!h_.hasAttr("/", "format") || h_.attrString("/", "format") != formatName)
    {
        bad("not a dpmFoam DEM checkpoint (no format attribute)");
    }
    if (!h_.hasAttr("/", "complete") || h_.attrInt("/", "complete") != 1)
    {
        bad("incomplete (the write did not finish): truncated or corrupt");
    }
    const std::int64_t v = h_.attrInt("/", "formatVersion");
    if (v < 1 || v > formatVersion)
    {
        bad("format version " + std::to_string(v) + ", this build reads 1 to "
          + std::to_string(formatVersion));
    }
    const std::int64_t n = h_.attrInt("/", "nParticles");
    if (n < 0) bad("negative nParticles (corrupt)");
    nParticles_ = size_t(n);
    share_ = h_.share(nParticles_);
}


bool Foam::checkpointFile::hasField(const std::string& field) const
{
    return h_.exists("/particles/" + field);
}


std::vector<double> Foam::checkpointFile::particleDoubles
(
    const std::string& field,
    const size_t nCols
) const
{
    const std::string path = "/particles/" + field;
    if (h_.rows(path) != nParticles_) bad("particle datasets of different lengths (corrupt)");
    return h_.readDoubleRows(path, nCols, share_.first, share_.second);
}


std::vector<std::int64_t> Foam::checkpointFile::particleInts
(
    const std::string& field,
    const size_t nCols
) const
{
    const std::string path = "/particles/" + field;
    if (h_.rows(path) != nParticles_) bad("particle datasets of different lengths (corrupt)");
    return h_.readIntRows(path, nCols, share_.first, share_.second);
}


std::vector<std::string> Foam::checkpointFile::phaseNames() const
{
    return h_.readStrings("/phases/name");
}


std::vector<double> Foam::checkpointFile::phaseDensities() const
{
    return h_.readDoubles("/phases/density", 1);
}


Foam::label Foam::checkpointFile::phaseIndex(const std::string& name) const
{
    const std::vector<std::string> names(phaseNames());
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : label(it - names.begin());
}
