/*---------------------------------------------------------------------------*\
Namespace
    Foam::h5Io

Description
    Thin layer over the HDF5 C API for the DEM checkpoint: one file, one
    contiguous dataset per field, every numeric dataset of 8-byte elements
    (float64 or int64) with shape [N] or [N, c], and attributes.

    Every dataset carries an attribute \c checksum (uint64):
    \f[
        C = \sum_k \mathrm{mix}\big(w_k + \phi\,(k + 1)\big) \bmod 2^{64}
    \f]
    over the dataset's bytes read as little-endian 64-bit words \f$ w_k \f$
    (zero-padded), k the global word index, \f$ \phi \f$ =
    0x9E3779B97F4A7C15 and mix the splitmix64 finaliser. The sum does not
    depend on the order in which slices are added, so ranks of a parallel
    write can checksum their own slices (at their global offsets) and
    reduce. Reading verifies it.

    Errors while reading (a missing object, an HDF5 failure, a checksum
    mismatch) are FatalErrors naming the file and the object; the HDF5
    error stack is not printed.

SourceFiles
    h5Io.C
\*---------------------------------------------------------------------------*/
#ifndef h5Io_H
#define h5Io_H

#include "fileName.H"
#include "vector.H"
#include <hdf5.h>
#include <cstdint>
#include <string>
#include <vector>

namespace Foam
{
namespace h5Io
{

//- Order-independent checksum of bytes starting at a global word offset
std::uint64_t checksum
(
    const void* data,
    const size_t nBytes,
    const std::uint64_t wordOffset = 0
);

//- Owner of an HDF5 identifier (closed on destruction)
class handle
{
    hid_t id_;
public:
    explicit handle(hid_t id = -1) : id_(id) {}
    handle(handle&& h) : id_(h.id_) { h.id_ = -1; }
    handle& operator=(handle&& h);
    handle(const handle&) = delete;
    handle& operator=(const handle&) = delete;
    ~handle();
    hid_t id() const { return id_; }
    bool valid() const { return id_ >= 0; }
    void close();
};

//- An HDF5 file opened for writing or reading
class file
{
    fileName name_;
    handle id_;

    [[noreturn]] void fail(const std::string& what) const;
    handle openDataset(const std::string& path) const;

public:

    //- Create (truncate) for writing
    static file create(const fileName& name);

    //- Open for reading; FatalError if it is not a readable HDF5 file
    static file open(const fileName& name);

    file(const fileName& name, handle&& id);
    file(file&&) = default;

    const fileName& name() const { return name_; }
    hid_t id() const { return id_.id(); }

    //- Close (flushes); the destructor also closes
    void close();

    // Write

        void createGroup(const std::string& path);

        void write
        (
            const std::string& path,
            const double* data,
            const size_t n,
            const size_t nCols,
            const std::string& units = ""
        );
        void write
        (
            const std::string& path,
            const std::int64_t* data,
            const size_t n,
            const size_t nCols,
            const std::string& units = ""
        );
        void write(const std::string& path, const std::vector<vector>& v, const std::string& units);
        void write(const std::string& path, const std::vector<double>& v, const std::string& units = "");
        void write(const std::string& path, const std::vector<std::int64_t>& v, const std::string& units = "");
        //- Scalar string dataset (e.g. dictionary text)
        void writeString(const std::string& path, const std::string& s);
        //- One-dimensional dataset of fixed-length strings
        void writeStrings(const std::string& path, const std::vector<std::string>& s);

        void attribute(const std::string& obj, const std::string& name, const double v);
        void attribute(const std::string& obj, const std::string& name, const std::int64_t v);
        void attribute(const std::string& obj, const std::string& name, const std::string& v);
        void attribute(const std::string& obj, const std::string& name, const std::vector<double>& v);

    // Read (verify the checksum; FatalError naming the object)

        bool exists(const std::string& path) const;

        //- Float64 dataset; nCols: expected columns (1 for [N])
        std::vector<double> readDoubles(const std::string& path, const size_t nCols) const;
        std::vector<std::int64_t> readInts(const std::string& path, const size_t nCols) const;
        std::vector<vector> readVectors(const std::string& path) const;
        std::string readString(const std::string& path) const;
        std::vector<std::string> readStrings(const std::string& path) const;

        double attrDouble(const std::string& obj, const std::string& name) const;
        std::int64_t attrInt(const std::string& obj, const std::string& name) const;
        std::string attrString(const std::string& obj, const std::string& name) const;
        std::vector<double> attrDoubles(const std::string& obj, const std::string& name) const;
        bool hasAttr(const std::string& obj, const std::string& name) const;
};

} // End namespace h5Io
} // End namespace Foam

#endif
