#include "h5Io.H"
#include "error.H"
#include <mpi.h>
#include <cstring>
#include <sstream>
#include <algorithm>
#include <stdexcept>

namespace
{

const std::uint64_t phi = 0x9E3779B97F4A7C15ULL;

//- Silence the HDF5 error stack (messages are ours)
struct quietHdf5
{
    quietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const quietHdf5 quiet_;

hid_t stringType(const size_t len)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, len > 0 ? len : 1);
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    return t;
}

int mpiRank()
{
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

//- The master's bytes on every processor
void bcast(std::vector<char>& b)
{
    unsigned long long n = b.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    b.resize(n);
    if (n) MPI_Bcast(b.data(), int(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

std::uint64_t sumAll(std::uint64_t v)
{
    std::uint64_t s = 0;
    MPI_Allreduce(&v, &s, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    return s;
}

//- Transfer property: collective MPI-IO for a collective file
Foam::h5Io::handle transfer(const bool collective)
{
    Foam::h5Io::handle p(H5Pcreate(H5P_DATASET_XFER));
    if (collective) H5Pset_dxpl_mpio(p.id(), H5FD_MPIO_COLLECTIVE);
    return p;
}

} // End anonymous namespace


std::uint64_t Foam::h5Io::mix(std::uint64_t z)
{
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27))*0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}


std::uint64_t Foam::h5Io::checksum
(
    const void* data,
    const size_t nBytes,
    const std::uint64_t wordOffset
)
{
    const unsigned char* b = static_cast<const unsigned char*>(data);
    std::uint64_t sum = 0;
    const size_t nWords = (nBytes + 7)/8;
    for (size_t k = 0; k < nWords; ++k)
    {
        std::uint64_t w = 0;
        const size_t n = std::min<size_t>(8, nBytes - 8*k);
        for (size_t j = 0; j < n; ++j)
        {
            w |= std::uint64_t(b[8*k + j]) << (8*j);
        }
        sum += mix(w + phi*(wordOffset + k + 1));
    }
    return sum;
}


std::uint64_t Foam::h5Io::checksumRows
(
    const void* data,
    const size_t nRows,
    const size_t rowWords,
    const std::uint64_t* keys
)
{
    static_assert(sizeof(double) == 8, "8-byte words");
    const std::uint64_t* w = static_cast<const std::uint64_t*>(data);
    std::uint64_t sum = 0;
    for (size_t r = 0; r < nRows; ++r)
    {
        const std::uint64_t base = rowWords*keys[r];
        for (size_t j = 0; j < rowWords; ++j)
        {
            // Little endian (the file's byte order) assumed for the words
            sum += mix(w[r*rowWords + j] + phi*(base + j + 1));
        }
    }
    return sum;
}


std::vector<std::uint64_t> Foam::h5Io::rowKeys
(
    const size_t nRows,
    const std::vector<std::pair<const std::int64_t*, size_t>>& cols
)
{
    std::vector<std::uint64_t> k(nRows, 0);
    for (size_t r = 0; r < nRows; ++r)
    {
        bool first = true;
        for (const auto& c : cols)
        {
            for (size_t j = 0; j < c.second; ++j)
            {
                const std::uint64_t v = std::uint64_t(c.first[r*c.second + j]);
                k[r] = first ? v : (mix(k[r]) ^ v);
                first = false;
            }
        }
    }
    return k;
}


// * * * * * * * * * * * * * * * * handle  * * * * * * * * * * * * * * * * //

Foam::h5Io::handle& Foam::h5Io::handle::operator=(handle&& h)
{
    if (this != &h)
    {
        close();
        id_ = h.id_;
        h.id_ = -1;
    }
    return *this;
}


Foam::h5Io::handle::~handle()
{
    close();
}


void Foam::h5Io::handle::close()
{
    if (id_ >= 0)
    {
        H5Idec_ref(id_);
        id_ = -1;
    }
}


// * * * * * * * * * * * * * * * * * file  * * * * * * * * * * * * * * * * //

Foam::h5Io::file::file(const fileName& name, handle&& id, const bool collective)
:
    name_(name),
    id_(std::move(id)),
    collective_(collective),
    requireChecksums_(true)
{}


void Foam::h5Io::file::fail(const std::string& what) const
{
    FatalErrorInFunction
        << "HDF5 file " << name_ << ": " << what.c_str()
        << exit(FatalError);
    std::abort();
}


namespace
{

Foam::h5Io::handle accessList(const bool collective)
{
    Foam::h5Io::handle fapl(H5Pcreate(H5P_FILE_ACCESS));
    if (collective)
    {
        H5Pset_fapl_mpio(fapl.id(), MPI_COMM_WORLD, MPI_INFO_NULL);
        H5Pset_all_coll_metadata_ops(fapl.id(), true);
        H5Pset_coll_metadata_write(fapl.id(), true);
    }
    return fapl;
}

} // End anonymous namespace


Foam::h5Io::file Foam::h5Io::file::create
(
    const fileName& name,
    const bool collective
)
{
    const handle fapl(accessList(collective));
    handle id(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()));
    if (!id.valid())
    {
        FatalErrorInFunction
            << "Cannot create HDF5 file " << name << exit(FatalError);
    }
    return file(name, std::move(id), collective);
}


Foam::h5Io::file Foam::h5Io::file::open
(
    const fileName& name,
    const bool collective
)
{
    if (H5Fis_hdf5(name.c_str()) <= 0)
    {
        FatalErrorInFunction
            << "Checkpoint " << name << " is missing, truncated or not an "
            << "HDF5 file" << exit(FatalError);
    }
    const handle fapl(accessList(collective));
    handle id(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.id()));
    if (!id.valid())
    {
        FatalErrorInFunction
            << "Checkpoint " << name << " cannot be opened: truncated or "
            << "corrupt HDF5 file" << exit(FatalError);
    }
    return file(name, std::move(id), collective);
}


std::pair<size_t, size_t> Foam::h5Io::file::share(const size_t n) const
{
    if (!collective_) return {0, n};
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const size_t base = n/size, extra = n % size;
    const size_t r = size_t(rank);
    return {r*base + std::min(r, extra), base + (r < extra ? 1 : 0)};
}


void Foam::h5Io::file::close()
{
    if (id_.valid())
    {
        if (!collective_) H5Fflush(id_.id(), H5F_SCOPE_LOCAL);
        id_.close();
    }
}


void Foam::h5Io::file::createGroup(const std::string& path)
{
    handle g(H5Gcreate2(id(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!g.valid()) fail("cannot create group " + path);
}


namespace
{

//- Write the whole dataset from the master (collective) or this process
void writeWhole
(
    hid_t ds,
    hid_t memType,
    const void* data,
    const bool hasData,
    const bool collective
)
{
    using namespace Foam::h5Io;
    // An empty dataset: nothing to write (the same on every processor)
    {
        handle fs(H5Dget_space(ds));
        if (H5Sget_simple_extent_npoints(fs.id()) == 0) return;
    }
    const handle xfer(transfer(collective));
    if (!collective || mpiRank() == 0)
    {
        const char dummy[8] = {0};
        if (H5Dwrite(ds, memType, H5S_ALL, H5S_ALL, xfer.id(), hasData ? data : dummy) < 0)
        {
            throw std::runtime_error("write");
        }
        return;
    }
    handle fs(H5Dget_space(ds));
    H5Sselect_none(fs.id());
    handle ms(H5Scopy(fs.id()));
    H5Sselect_none(ms.id());
    const char dummy[8] = {0};
    if (H5Dwrite(ds, memType, ms.id(), fs.id(), xfer.id(), dummy) < 0)
    {
        throw std::runtime_error("write");
    }
}

} // End anonymous namespace


template<class T>
void Foam::h5Io::file::writeSharedT
(
    const std::string& path,
    hid_t memType,
    hid_t fileType,
    const T* data,
    const size_t n,
    const size_t nCols,
    const std::string& units
)
{
    const std::vector<std::uint64_t> noKeys;
    if (!collective_)
    {
        writeRowsT(path, memType, fileType, data, n, nCols, noKeys, "", units);
        return;
    }
    std::vector<char> b(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data + n*nCols));
    bcast(b);
    writeRowsT
    (
        path, memType, fileType,
        reinterpret_cast<const T*>(b.data()), b.size()/(sizeof(T)*std::max<size_t>(nCols, 1)),
        nCols, noKeys, "", units
    );
}


void Foam::h5Io::file::write
(
    const std::string& path,
    const double* data,
    const size_t n,
    const size_t nCols,
    const std::string& units
)
{
    writeSharedT(path, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, n, nCols, units);
}


void Foam::h5Io::file::write
(
    const std::string& path,
    const std::int64_t* data,
    const size_t n,
    const size_t nCols,
    const std::string& units
)
{
    writeSharedT(path, H5T_NATIVE_INT64, H5T_STD_I64LE, data, n, nCols, units);
}


template<class T>
void Foam::h5Io::file::writeRowsT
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
)
{
    // Replicated (no keys): the master's rows, checksum positional; rows:
    // each processor's at its offset, checksum keyed and reduced
    const bool rowsOfAll = collective_ && !keyNames.empty();
    unsigned long long nMine = n, offset = 0, total = n;
    if (rowsOfAll)
    {
        int size = 1;
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        std::vector<unsigned long long> counts(size);
        MPI_Allgather
        (
            &nMine, 1, MPI_UNSIGNED_LONG_LONG,
            counts.data(), 1, MPI_UNSIGNED_LONG_LONG, MPI_COMM_WORLD
        );
        const int me = mpiRank();
        total = 0;
        for (int r = 0; r < size; ++r)
        {
            if (r < me) offset += counts[r];
            total += counts[r];
        }
    }
    hsize_t dims[2] = {hsize_t(total), hsize_t(nCols)};
    const int rank = nCols > 1 ? 2 : 1;
    handle space(H5Screate_simple(rank, dims, nullptr));
    handle ds
    (
        H5Dcreate2
        (
            id(), path.c_str(), fileType, space.id(),
            H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
        )
    );
    bool ok = ds.valid();
    if (ok && !rowsOfAll)
    {
        try
        {
            writeWhole(ds.id(), memType, data, n*nCols > 0, collective_);
        }
        catch (const std::runtime_error&)
        {
            ok = false;
        }
    }
    else if (ok && total)
    {
        handle fs(H5Dget_space(ds.id()));
        hsize_t start[2] = {hsize_t(offset), 0};
        hsize_t count[2] = {hsize_t(n), hsize_t(nCols)};
        hsize_t one[2] = {1, hsize_t(nCols)};
        handle ms(H5Screate_simple(rank, n ? count : one, nullptr));
        if (n)
        {
            H5Sselect_hyperslab(fs.id(), H5S_SELECT_SET, start, nullptr, count, nullptr);
        }
        else
        {
            H5Sselect_none(fs.id());
            H5Sselect_none(ms.id());
        }
        const handle xfer(transfer(true));
        const T dummy[1] = {T(0)};
        ok = H5Dwrite(ds.id(), memType, ms.id(), fs.id(), xfer.id(), n ? data : dummy) >= 0;
    }
    if (!ok) fail("cannot write " + path);
    ds.close();
    std::uint64_t c =
        keyNames.empty()
      ? checksum(data, sizeof(T)*n*nCols)
      : checksumRows(data, n, nCols, keys.data());
    if (rowsOfAll) c = sumAll(c);
    // These attributes have the same value on every processor (the
    // checksum of broadcast or reduced data, constants): no broadcast
    ownAttribute(path, "checksum", std::int64_t(c));
    if (!keyNames.empty()) ownAttribute(path, "checksumKey", keyNames);
    if (!units.empty()) ownAttribute(path, "units", units);
}


void Foam::h5Io::file::writeRows
(
    const std::string& path,
    const double* data,
    const size_t n,
    const size_t nCols,
    const std::vector<std::uint64_t>& keys,
    const std::string& keyNames,
    const std::string& units
)
{
    writeRowsT(path, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, n, nCols, keys, keyNames, units);
}


void Foam::h5Io::file::writeRows
(
    const std::string& path,
    const std::int64_t* data,
    const size_t n,
    const size_t nCols,
    const std::vector<std::uint64_t>& keys,
    const std::string& keyNames,
    const std::string& units
)
{
    writeRowsT(path, H5T_NATIVE_INT64, H5T_STD_I64LE, data, n, nCols, keys, keyNames, units);
}


void Foam::h5Io::file::write
(
    const std::string& path,
    const std::vector<vector>& v,
    const std::string& units
)
{
    static_assert(sizeof(vector) == 3*sizeof(double), "vector layout");
    write(path, reinterpret_cast<const double*>(v.data()), v.size(), 3, units);
}


void Foam::h5Io::file::write
(
    const std::string& path,
    const std::vector<double>& v,
    const std::string& units
)
{
    write(path, v.data(), v.size(), 1, units);
}


void Foam::h5Io::file::write
(
    const std::string& path,
    const std::vector<std::int64_t>& v,
    const std::string& units
)
{
    write(path, v.data(), v.size(), 1, units);
}


void Foam::h5Io::file::writeString(const std::string& path, const std::string& str)
{
    std::vector<char> b(str.begin(), str.end());
    if (collective_) bcast(b);
    const std::string s(b.begin(), b.end());
    handle type(stringType(s.size()));
    handle space(H5Screate(H5S_SCALAR));
    handle ds
    (
        H5Dcreate2
        (
            id(), path.c_str(), type.id(), space.id(),
            H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
        )
    );
    const char empty[1] = {0};
    bool ok = ds.valid();
    try
    {
        if (ok) writeWhole(ds.id(), type.id(), s.empty() ? empty : s.data(), true, collective_);
    }
    catch (const std::runtime_error&)
    {
        ok = false;
    }
    if (!ok) fail("cannot write " + path);
    ds.close();
    ownAttribute(path, "checksum", std::int64_t(checksum(s.data(), s.size())));
}


void Foam::h5Io::file::writeStrings
(
    const std::string& path,
    const std::vector<std::string>& strs
)
{
    std::vector<std::string> s(strs);
    if (collective_)
    {
        std::vector<char> b;
        for (const std::string& x : strs)
        {
            b.insert(b.end(), x.begin(), x.end());
            b.push_back('\0');
        }
        bcast(b);
        s.clear();
        for (size_t i = 0; i < b.size(); ++i)
        {
            const size_t j = std::find(b.begin() + i, b.end(), '\0') - b.begin();
            s.emplace_back(b.data() + i, j - i);
            i = j;
        }
    }
    size_t len = 1;
    for (const std::string& x : s) len = std::max(len, x.size());
    std::vector<char> buf(len*s.size() + 1, 0);
    for (size_t i = 0; i < s.size(); ++i)
    {
        std::memcpy(buf.data() + i*len, s[i].data(), s[i].size());
    }
    handle type(stringType(len));
    hsize_t dims[1] = {hsize_t(s.size())};
    handle space(H5Screate_simple(1, dims, nullptr));
    handle ds
    (
        H5Dcreate2
        (
            id(), path.c_str(), type.id(), space.id(),
            H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
        )
    );
    bool ok = ds.valid();
    try
    {
        if (ok) writeWhole(ds.id(), type.id(), buf.data(), true, collective_);
    }
    catch (const std::runtime_error&)
    {
        ok = false;
    }
    if (!ok) fail("cannot write " + path);
    ds.close();
    ownAttribute(path, "checksum", std::int64_t(checksum(buf.data(), len*s.size())));
}


namespace
{

void writeAttr
(
    hid_t fid,
    const std::string& obj,
    const std::string& name,
    hid_t type,
    hid_t space,
    const void* data,
    const Foam::fileName& file
)
{
    using namespace Foam::h5Io;
    handle o(H5Oopen(fid, obj.c_str(), H5P_DEFAULT));
    if (o.valid() && H5Aexists(o.id(), name.c_str()) > 0)
    {
        H5Adelete(o.id(), name.c_str());
    }
    handle a
    (
        o.valid()
      ? H5Acreate2(o.id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT)
      : -1
    );
    if (!a.valid() || H5Awrite(a.id(), type, data) < 0)
    {
        FatalErrorInFunction
            << "HDF5 file " << file << ": cannot write attribute "
            << name.c_str() << " of " << obj.c_str()
            << Foam::exit(Foam::FatalError);
    }
}

//- The master's value of v (collective file), else v
template<class T>
std::vector<T> masters(const std::vector<T>& v, const bool collective)
{
    if (!collective) return v;
    std::vector<char> b(reinterpret_cast<const char*>(v.data()), reinterpret_cast<const char*>(v.data() + v.size()));
    bcast(b);
    std::vector<T> m(b.size()/sizeof(T));
    std::memcpy(m.data(), b.data(), b.size());
    return m;
}

} // End anonymous namespace


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const double v
)
{
    const double m = masters(std::vector<double>{v}, collective_)[0];
    handle space(H5Screate(H5S_SCALAR));
    writeAttr(id(), obj, name, H5T_NATIVE_DOUBLE, space.id(), &m, name_);
}


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const std::int64_t v
)
{
    const std::int64_t m = masters(std::vector<std::int64_t>{v}, collective_)[0];
    handle space(H5Screate(H5S_SCALAR));
    writeAttr(id(), obj, name, H5T_NATIVE_INT64, space.id(), &m, name_);
}


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const std::string& v
)
{
    const std::vector<char> m(masters(std::vector<char>(v.begin(), v.end()), collective_));
    std::string buf(m.begin(), m.end());
    handle space(H5Screate(H5S_SCALAR));
    handle type(stringType(buf.size()));
    if (buf.empty()) buf.push_back('\0');
    writeAttr(id(), obj, name, type.id(), space.id(), buf.data(), name_);
}


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const std::vector<double>& v
)
{
    const std::vector<double> m(masters(v, collective_));
    hsize_t dims[1] = {hsize_t(m.size())};
    handle space(H5Screate_simple(1, dims, nullptr));
    writeAttr(id(), obj, name, H5T_NATIVE_DOUBLE, space.id(), m.data(), name_);
}


void Foam::h5Io::file::ownAttribute
(
    const std::string& obj,
    const std::string& name,
    const std::int64_t v
)
{
    handle space(H5Screate(H5S_SCALAR));
    writeAttr(id(), obj, name, H5T_NATIVE_INT64, space.id(), &v, name_);
}


void Foam::h5Io::file::ownAttribute
(
    const std::string& obj,
    const std::string& name,
    const std::string& v
)
{
    std::string buf(v);
    handle space(H5Screate(H5S_SCALAR));
    handle type(stringType(buf.size()));
    if (buf.empty()) buf.push_back('\0');
    writeAttr(id(), obj, name, type.id(), space.id(), buf.data(), name_);
}


// * * * * * * * * * * * * * * * * * Read  * * * * * * * * * * * * * * * * //

bool Foam::h5Io::file::exists(const std::string& path) const
{
    std::string sub;
    std::string::size_type pos = 0;
    while (pos != std::string::npos)
    {
        const std::string::size_type next = path.find('/', pos + 1);
        sub = path.substr(0, next);
        pos = next;
        if (sub.empty() || sub == "/") continue;
        if (H5Lexists(id(), sub.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    return true;
}


Foam::h5Io::handle Foam::h5Io::file::openDataset(const std::string& path) const
{
    if (!exists(path)) fail("no dataset " + path + " (truncated or not a checkpoint)");
    handle ds(H5Dopen2(id(), path.c_str(), H5P_DEFAULT));
    if (!ds.valid()) fail("cannot open dataset " + path + " (corrupt)");
    return ds;
}


namespace
{

[[noreturn]] void corrupt
(
    const Foam::fileName& f,
    const std::string& path,
    const std::string& what
)
{
    FatalErrorInFunction
        << "Checkpoint " << f << " is corrupt or truncated: dataset "
        << path.c_str() << ' ' << what.c_str() << Foam::exit(Foam::FatalError);
    std::abort();
}

//- Rank (0 or 1 for [N], 2 for [N, c]) and dims of a dataset
int shapeOf(hid_t ds, hsize_t dims[2])
{
    Foam::h5Io::handle space(H5Dget_space(ds));
    const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.id()) : -1;
    dims[0] = 0;
    dims[1] = 1;
    if (rank < 0 || rank > 2 || (rank > 0 && H5Sget_simple_extent_dims(space.id(), dims, nullptr) < 0))
    {
        return -1;
    }
    if (rank < 2) dims[1] = 1;
    return rank;
}

} // End anonymous namespace


size_t Foam::h5Io::file::rows(const std::string& path) const
{
    handle ds(openDataset(path));
    hsize_t dims[2];
    if (shapeOf(ds.id(), dims) < 1) corrupt(name_, path, "has a bad shape");
    return size_t(dims[0]);
}


void Foam::h5Io::file::readRaw
(
    const std::string& path,
    hid_t memType,
    const size_t start,
    const size_t count,
    const size_t nCols,
    void* buf
) const
{
    handle ds(openDataset(path));
    hsize_t dims[2];
    const int rank = shapeOf(ds.id(), dims);
    if (rank < 1) corrupt(name_, path, "has a bad shape");
    if (nCols && size_t(dims[1]) != nCols)
    {
        corrupt
        (
            name_, path,
            "has " + std::to_string(dims[1]) + " columns, expected "
          + std::to_string(nCols)
        );
    }
    if (start + count > size_t(dims[0]))
    {
        corrupt(name_, path, "has " + std::to_string(dims[0]) + " rows, fewer than expected");
    }
    // An empty dataset has no storage (every processor sees it empty)
    if (dims[0] == 0) return;
    handle fs(H5Dget_space(ds.id()));
    hsize_t s[2] = {hsize_t(start), 0};
    hsize_t c[2] = {hsize_t(count), dims[1]};
    // No rows here: a one-row memory space with nothing selected (a
    // collective transfer needs every processor's call)
    hsize_t one[2] = {1, dims[1]};
    handle ms(H5Screate_simple(rank, count ? c : one, nullptr));
    if (count)
    {
        H5Sselect_hyperslab(fs.id(), H5S_SELECT_SET, s, nullptr, c, nullptr);
    }
    else
    {
        H5Sselect_none(fs.id());
        H5Sselect_none(ms.id());
    }
    const handle xfer(transfer(collective_));
    double dummy[1];
    if (H5Dread(ds.id(), memType, ms.id(), fs.id(), xfer.id(), count ? buf : dummy) < 0)
    {
        corrupt(name_, path, "cannot be read");
    }
}


const std::vector<std::uint64_t>& Foam::h5Io::file::keysOf
(
    const std::string& path,
    const std::string& keyNames,
    const size_t start,
    const size_t count
) const
{
    const std::string group = path.substr(0, path.rfind('/'));
    const std::string tag =
        group + '|' + keyNames + '|' + std::to_string(start) + '|' + std::to_string(count);
    auto it = keys_.find(tag);
    if (it != keys_.end()) return it->second;
    std::istringstream is(keyNames);
    std::vector<std::vector<std::int64_t>> cols;
    std::vector<std::pair<const std::int64_t*, size_t>> ptrs;
    std::string nm;
    while (is >> nm)
    {
        const std::string kp = group + '/' + nm;
        handle ds(openDataset(kp));
        hsize_t dims[2];
        if (shapeOf(ds.id(), dims) < 1) corrupt(name_, kp, "has a bad shape");
        ds.close();
        cols.emplace_back(count*dims[1]);
        readRaw(kp, H5T_NATIVE_INT64, start, count, dims[1], cols.back().data());
        ptrs.push_back({nullptr, size_t(dims[1])});
    }
    for (size_t i = 0; i < cols.size(); ++i) ptrs[i].first = cols[i].data();
    if (keys_.size() > 8) keys_.clear();
    return keys_[tag] = rowKeys(count, ptrs);
}


void Foam::h5Io::file::verifyRows
(
    const std::string& path,
    const void* data,
    const size_t start,
    const size_t count,
    const size_t nCols,
    const bool reduce
) const
{
    if (!hasAttr(path, "checksum"))
    {
        if (!requireChecksums_) return;
        corrupt(name_, path, "has no checksum");
    }
    std::uint64_t c = 0;
    if (hasAttr(path, "checksumKey"))
    {
        const std::vector<std::uint64_t>& k =
            keysOf(path, attrString(path, "checksumKey"), start, count);
        c = checksumRows(data, count, nCols, k.data());
    }
    else
    {
        c = checksum(data, 8*count*nCols, start*nCols);
    }
    if (reduce) c = sumAll(c);
    if (std::uint64_t(attrInt(path, "checksum")) != c)
    {
        corrupt(name_, path, "fails its checksum");
    }
}


template<class T>
std::vector<T> Foam::h5Io::file::readRowsT
(
    const std::string& path,
    hid_t memType,
    const size_t nCols,
    const size_t start,
    const size_t count,
    const bool reduce
) const
{
    std::vector<T> v(count*nCols);
    readRaw(path, memType, start, count, nCols, v.data());
    verifyRows(path, v.data(), start, count, nCols, reduce);
    return v;
}


std::vector<double> Foam::h5Io::file::readDoubles
(
    const std::string& path,
    const size_t nCols
) const
{
    return readRowsT<double>(path, H5T_NATIVE_DOUBLE, nCols, 0, rows(path), false);
}


std::vector<std::int64_t> Foam::h5Io::file::readInts
(
    const std::string& path,
    const size_t nCols
) const
{
    return readRowsT<std::int64_t>(path, H5T_NATIVE_INT64, nCols, 0, rows(path), false);
}


std::vector<double> Foam::h5Io::file::readDoubleRows
(
    const std::string& path,
    const size_t nCols,
    const size_t start,
    const size_t count
) const
{
    if (!collective_ && (start != 0 || count != rows(path)))
    {
        fail("a part of " + path + " read by one process cannot be verified");
    }
    return readRowsT<double>(path, H5T_NATIVE_DOUBLE, nCols, start, count, collective_);
}


std::vector<std::int64_t> Foam::h5Io::file::readIntRows
(
    const std::string& path,
    const size_t nCols,
    const size_t start,
    const size_t count
) const
{
    if (!collective_ && (start != 0 || count != rows(path)))
    {
        fail("a part of " + path + " read by one process cannot be verified");
    }
    return readRowsT<std::int64_t>(path, H5T_NATIVE_INT64, nCols, start, count, collective_);
}


std::vector<Foam::vector> Foam::h5Io::file::readVectors(const std::string& path) const
{
    const std::vector<double> d(readDoubles(path, 3));
    std::vector<vector> v(d.size()/3);
    for (size_t i = 0; i < v.size(); ++i)
    {
        v[i] = vector(d[3*i], d[3*i + 1], d[3*i + 2]);
    }
    return v;
}


std::string Foam::h5Io::file::readString(const std::string& path) const
{
    handle ds(openDataset(path));
    handle type(H5Dget_type(ds.id()));
    const size_t len = type.valid() ? H5Tget_size(type.id()) : 0;
    std::vector<char> buf(len + 1, 0);
    handle mem(stringType(len));
    if (len == 0 || H5Dread(ds.id(), mem.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    {
        fail("string " + path + " cannot be read (corrupt)");
    }
    ds.close();
    std::string s(buf.data(), strnlen(buf.data(), len));
    if (std::uint64_t(attrInt(path, "checksum")) != checksum(s.data(), s.size()))
    {
        fail("string " + path + " fails its checksum (corrupt)");
    }
    return s;
}


std::vector<std::string> Foam::h5Io::file::readStrings(const std::string& path) const
{
    handle ds(openDataset(path));
    handle type(H5Dget_type(ds.id()));
    handle space(H5Dget_space(ds.id()));
    const size_t len = type.valid() ? H5Tget_size(type.id()) : 0;
    hsize_t dims[1] = {0};
    if (len == 0 || H5Sget_simple_extent_ndims(space.id()) != 1)
    {
        fail("strings " + path + " have a bad type or shape (corrupt)");
    }
    H5Sget_simple_extent_dims(space.id(), dims, nullptr);
    std::vector<char> buf(len*dims[0] + 1, 0);
    handle mem(stringType(len));
    if (dims[0] && H5Dread(ds.id(), mem.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    {
        fail("strings " + path + " cannot be read (corrupt)");
    }
    ds.close();
    if
    (
        (requireChecksums_ || hasAttr(path, "checksum"))
     && std::uint64_t(attrInt(path, "checksum")) != checksum(buf.data(), len*dims[0])
    )
    {
        fail("strings " + path + " fail their checksum (corrupt)");
    }
    std::vector<std::string> s(dims[0]);
    for (size_t i = 0; i < s.size(); ++i)
    {
        const char* p = buf.data() + i*len;
        s[i].assign(p, strnlen(p, len));
    }
    return s;
}


namespace
{

herr_t collectDataset
(
    hid_t, const char* name, const H5O_info_t* info, void* out
)
{
    if (info->type == H5O_TYPE_DATASET)
    {
        static_cast<std::vector<std::string>*>(out)->push_back
        (
            std::string("/") + name
        );
    }
    return 0;
}

} // End anonymous namespace


void Foam::h5Io::file::verify() const
{
    std::vector<std::string> paths;
    if (H5Ovisit2(id(), H5_INDEX_NAME, H5_ITER_NATIVE, collectDataset, &paths, H5O_INFO_BASIC) < 0)
    {
        fail("cannot list its datasets (corrupt)");
    }
    for (const std::string& p : paths)
    {
        handle ds(openDataset(p));
        handle type(H5Dget_type(ds.id()));
        const H5T_class_t cls = H5Tget_class(type.id());
        hsize_t dims[2];
        const int rank = shapeOf(ds.id(), dims);
        ds.close();
        if (cls == H5T_STRING)
        {
            if (rank == 0) readString(p);
            else readStrings(p);
        }
        else if (cls == H5T_FLOAT)
        {
            readDoubles(p, dims[1]);
        }
        else if (cls == H5T_INTEGER)
        {
            readInts(p, dims[1]);
        }
        else
        {
            corrupt(name_, p, "has a type that is not float64, int64 or string");
        }
    }
}


bool Foam::h5Io::file::hasAttr(const std::string& obj, const std::string& name) const
{
    if (!exists(obj)) return false;
    return H5Aexists_by_name(id(), obj.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}


namespace
{

Foam::h5Io::handle openAttr
(
    const Foam::h5Io::file& f,
    const std::string& obj,
    const std::string& name
)
{
    Foam::h5Io::handle a;
    if (f.hasAttr(obj, name))
    {
        a = Foam::h5Io::handle
        (
            H5Aopen_by_name(f.id(), obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT)
        );
    }
    if (!a.valid())
    {
        FatalErrorInFunction
            << "Checkpoint " << f.name() << " is corrupt or truncated: no "
            << "attribute " << name.c_str() << " of " << obj.c_str()
            << Foam::exit(Foam::FatalError);
    }
    return a;
}

} // End anonymous namespace


double Foam::h5Io::file::attrDouble(const std::string& obj, const std::string& name) const
{
    handle a(openAttr(*this, obj, name));
    double v = 0;
    if (H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v) < 0) fail("attribute " + name + " unreadable");
    return v;
}


std::int64_t Foam::h5Io::file::attrInt(const std::string& obj, const std::string& name) const
{
    handle a(openAttr(*this, obj, name));
    std::int64_t v = 0;
    if (H5Aread(a.id(), H5T_NATIVE_INT64, &v) < 0) fail("attribute " + name + " unreadable");
    return v;
}


std::string Foam::h5Io::file::attrString(const std::string& obj, const std::string& name) const
{
    handle a(openAttr(*this, obj, name));
    handle type(H5Aget_type(a.id()));
    const size_t len = H5Tget_size(type.id());
    std::vector<char> buf(len + 1, 0);
    handle mem(stringType(len));
    if (H5Aread(a.id(), mem.id(), buf.data()) < 0) fail("attribute " + name + " unreadable");
    return std::string(buf.data(), strnlen(buf.data(), len));
}


std::vector<double> Foam::h5Io::file::attrDoubles(const std::string& obj, const std::string& name) const
{
    handle a(openAttr(*this, obj, name));
    handle space(H5Aget_space(a.id()));
    const hssize_t n = H5Sget_simple_extent_npoints(space.id());
    std::vector<double> v(n > 0 ? size_t(n) : 0);
    if (!v.empty() && H5Aread(a.id(), H5T_NATIVE_DOUBLE, v.data()) < 0)
    {
        fail("attribute " + name + " unreadable");
    }
    return v;
}
