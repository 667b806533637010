/*---------------------------------------------------------------------------*\
Namespace
    Foam::h5Io

Description
    Thin layer over the HDF5 C API for the DEM checkpoint: one file, one
    contiguous dataset per field, every numeric dataset of 8-byte elements
    (float64 or int64) with shape [N] or [N, c], and attributes.

    A file is serial (one process, the default driver) or collective
    (every processor of a parallel run, MPI-IO on MPI_COMM_WORLD, the
    communicator of OpenFOAM's Pstream): then every processor makes every
    call, in the same order. Replicated datasets and attributes hold the
    master's values (broadcast first); row datasets (writeRows) hold each
    processor's rows at its offset, the exclusive prefix sum of the row
    counts, written with collective MPI-IO transfers.

    Every dataset carries an attribute \c checksum (uint64), a sum mod
    2^64 of splitmix64-mixed words (mix; \f$ \phi \f$ = 0x9E3779B97F4A7C15)
    over the dataset's bytes read as little-endian 64-bit words:
      - positional: \f$ C = \sum_k \mathrm{mix}(w_k + \phi (k + 1)) \f$,
        k the word index (zero-padded bytes);
      - keyed (row datasets, attribute \c checksumKey naming datasets of
        the same group): row r of c words with key \f$ K_r \f$,
        \f$ C = \sum_r \sum_{j<c} \mathrm{mix}(w_{rj} + \phi (c K_r + j + 1)) \f$.
        The key folds the words of row r of the key datasets in order:
        \f$ K = v_0 \f$, then \f$ K \leftarrow \mathrm{mix}(K) \oplus v_i \f$
        (a particle's id; a pair's two ids; a wall contact's particle id,
        wall and feature).
    Neither depends on the order in which slices are added, and a keyed
    one not on the order of the rows: the same rows written from any
    number of processors, in any order, have the same checksum. Reading
    verifies it (reduced over the processors for a collective read).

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
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace Foam
{
namespace h5Io
{

//- splitmix64 finaliser
std::uint64_t mix(std::uint64_t z);

//- Positional checksum of bytes starting at a global word offset
std::uint64_t checksum
(
    const void* data,
    const size_t nBytes,
    const std::uint64_t wordOffset = 0
);

//- Keyed checksum of nRows rows of rowWords 64-bit words
std::uint64_t checksumRows
(
    const void* data,
    const size_t nRows,
    const size_t rowWords,
    const std::uint64_t* keys
);

//- Row keys folded from key columns: cols[i] = (data, words per row)
std::vector<std::uint64_t> rowKeys
(
    const size_t nRows,
    const std::vector<std::pair<const std::int64_t*, size_t>>& cols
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
    bool collective_;
    //- A dataset without a checksum attribute is an error (else read
    //- unverified: HDF5 files of other programs)
    bool requireChecksums_;
    //- Key rows read for keyed checksums, by group, datasets and rows
    mutable std::map<std::string, std::vector<std::uint64_t>> keys_;

    [[noreturn]] void fail(const std::string& what) const;
    handle openDataset(const std::string& path) const;

    //- Rows [start, start + count) of a numeric dataset, unverified;
    //- nCols 0: any
    void readRaw
    (
        const std::string& path,
        hid_t memType,
        const size_t start,
        const size_t count,
        const size_t nCols,
        void* buf
    ) const;

    //- The keys of rows [start, start + count) of a keyed dataset
    const std::vector<std::uint64_t>& keysOf
    (
        const std::string& path,
        const std::string& keyNames,
        const size_t start,
        const size_t count
    ) const;

    //- Verify the checksum of rows [start, start + count) (reduced
    //- over the processors of a collective file)
    void verifyRows
    (
        const std::string& path,
        const void* data,
        const size_t start,
        const size_t count,
        const size_t nCols,
        const bool reduce
    ) const;

    //- An attribute of a value every processor holds (no broadcast)
    void ownAttribute(const std::string& obj, const std::string& name, const std::int64_t v);
    void ownAttribute(const std::string& obj, const std::string& name, const std::string& v);

    template<class T>
    void writeRowsT
    (
        const std::string& path,
        hid_t memType,
        hid_t fileType,
        const T* data,
        const size_t n,
        const size_t nCols,
        const std::vector<std::uint64_t>& keys,
        const std::string& keyNames,
        const std::string& units
    );

    //- A replicated dataset: the master's rows (broadcast when collective)
    template<class T>
    void writeSharedT
    (
        const std::string& path,
        hid_t memType,
        hid_t fileType,
        const T* data,
        const size_t n,
        const size_t nCols,
        const std::string& units
    );

    template<class T>
    std::vector<T> readRowsT
    (
        const std::string& path,
        hid_t memType,
        const size_t nCols,
        const size_t start,
        const size_t count,
        const bool reduce
    ) const;

public:

    //- Create (truncate) for writing; collective: every processor
    static file create(const fileName& name, const bool collective = false);

    //- Open for reading; FatalError if it is not a readable HDF5 file
    static file open(const fileName& name, const bool collective = false);

    file(const fileName& name, handle&& id, const bool collective);
    file(file&&) = default;

    const fileName& name() const { return name_; }
    hid_t id() const { return id_.id(); }
    bool collective() const { return collective_; }

    //- Whether a dataset without a checksum is an error (default true)
    void requireChecksums(const bool on) { requireChecksums_ = on; }

    //- This processor's rows [first, first + second) of n: contiguous
    //- blocks in processor order for a collective file, else all
    std::pair<size_t, size_t> share(const size_t n) const;

    //- Close (flushes; collective); the destructor also closes
    void close();

    // Write (replicated: the master's data)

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

    // Write rows (this processor's n rows at its offset; keyed checksum:
    // keys[r] of each row, keyNames the key datasets, space separated)

        void writeRows
        (
            const std::string& path,
            const double* data,
            const size_t n,
            const size_t nCols,
            const std::vector<std::uint64_t>& keys,
            const std::string& keyNames,
            const std::string& units = ""
        );
        void writeRows
        (
            const std::string& path,
            const std::int64_t* data,
            const size_t n,
            const size_t nCols,
            const std::vector<std::uint64_t>& keys,
            const std::string& keyNames,
            const std::string& units = ""
        );

    // Read (verify the checksum; FatalError naming the object)

        bool exists(const std::string& path) const;

        //- Rows of a dataset (its first dimension)
        size_t rows(const std::string& path) const;

        //- Float64 dataset; nCols: expected columns (1 for [N])
        std::vector<double> readDoubles(const std::string& path, const size_t nCols) const;
        std::vector<std::int64_t> readInts(const std::string& path, const size_t nCols) const;
        std::vector<vector> readVectors(const std::string& path) const;
        std::string readString(const std::string& path) const;
        std::vector<std::string> readStrings(const std::string& path) const;

        //- Rows [start, start + count); on a collective file every
        //- processor reads its part (share()) and the checksum is reduced
        std::vector<double> readDoubleRows
        (
            const std::string& path,
            const size_t nCols,
            const size_t start,
            const size_t count
        ) const;
        std::vector<std::int64_t> readIntRows
        (
            const std::string& path,
            const size_t nCols,
            const size_t start,
            const size_t count
        ) const;

        //- Read every dataset and verify its checksum (serial file; one
        //- dataset in memory at a time); FatalError on the first failure
        void verify() const;

        double attrDouble(const std::string& obj, const std::string& name) const;
        std::int64_t attrInt(const std::string& obj, const std::string& name) const;
        std::string attrString(const std::string& obj, const std::string& name) const;
        std::vector<double> attrDoubles(const std::string& obj, const std::string& name) const;
        bool hasAttr(const std::string& obj, const std::string& name) const;
};

} // End namespace h5Io
} // End namespace Foam

#endif
