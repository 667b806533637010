#include "h5Io.H"
#include "error.H"
#include <cstring>

namespace
{

inline std::uint64_t mix(std::uint64_t z)
{
    z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27))*0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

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

} // End anonymous namespace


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

Foam::h5Io::file::file(const fileName& name, handle&& id)
:
    name_(name),
    id_(std::move(id))
{}


void Foam::h5Io::file::fail(const std::string& what) const
{
    FatalErrorInFunction
        << "HDF5 file " << name_ << ": " << what.c_str()
        << exit(FatalError);
    std::abort();
}


Foam::h5Io::file Foam::h5Io::file::create(const fileName& name)
{
    handle id(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!id.valid())
    {
        FatalErrorInFunction
            << "Cannot create HDF5 file " << name << exit(FatalError);
    }
    return file(name, std::move(id));
}


Foam::h5Io::file Foam::h5Io::file::open(const fileName& name)
{
    if (H5Fis_hdf5(name.c_str()) <= 0)
    {
        FatalErrorInFunction
            << "Checkpoint " << name << " is missing, truncated or not an "
            << "HDF5 file" << exit(FatalError);
    }
    handle id(H5Fopen(name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!id.valid())
    {
        FatalErrorInFunction
            << "Checkpoint " << name << " cannot be opened: truncated or "
            << "corrupt HDF5 file" << exit(FatalError);
    }
    return file(name, std::move(id));
}


void Foam::h5Io::file::close()
{
    if (id_.valid())
    {
        H5Fflush(id_.id(), H5F_SCOPE_LOCAL);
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

template<class T>
void writeNumeric
(
    hid_t fid,
    const std::string& path,
    hid_t memType,
    hid_t fileType,
    const T* data,
    const size_t n,
    const size_t nCols,
    const std::string& units,
    Foam::h5Io::file& f
)
{
    using namespace Foam::h5Io;
    hsize_t dims[2] = {hsize_t(n), hsize_t(nCols)};
    handle space(H5Screate_simple(nCols > 1 ? 2 : 1, dims, nullptr));
    handle ds
    (
        H5Dcreate2
        (
            fid, path.c_str(), fileType, space.id(),
            H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT
        )
    );
    T dummy[1] = {T(0)};
    if
    (
        !ds.valid()
     || H5Dwrite
        (
            ds.id(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT,
            n*nCols ? data : dummy
        ) < 0
    )
    {
        FatalErrorInFunction
            << "HDF5 file " << f.name() << ": cannot write " << path.c_str()
            << Foam::exit(Foam::FatalError);
    }
    ds.close();
    f.attribute(path, "checksum", std::int64_t(checksum(data, sizeof(T)*n*nCols)));
    if (!units.empty()) f.attribute(path, "units", units);
}

} // End anonymous namespace


void Foam::h5Io::file::write
(
    const std::string& path,
    const double* data,
    const size_t n,
    const size_t nCols,
    const std::string& units
)
{
    writeNumeric(id(), path, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, n, nCols, units, *this);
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
    writeNumeric(id(), path, H5T_NATIVE_INT64, H5T_STD_I64LE, data, n, nCols, units, *this);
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


void Foam::h5Io::file::writeString(const std::string& path, const std::string& s)
{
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
    if
    (
        !ds.valid()
     || H5Dwrite
        (
            ds.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
            s.empty() ? empty : s.data()
        ) < 0
    )
    {
        fail("cannot write " + path);
    }
    ds.close();
    attribute(path, "checksum", std::int64_t(checksum(s.data(), s.size())));
}


void Foam::h5Io::file::writeStrings
(
    const std::string& path,
    const std::vector<std::string>& s
)
{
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
    if
    (
        !ds.valid()
     || H5Dwrite(ds.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0
    )
    {
        fail("cannot write " + path);
    }
    ds.close();
    attribute(path, "checksum", std::int64_t(checksum(buf.data(), len*s.size())));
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

} // End anonymous namespace


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const double v
)
{
    handle space(H5Screate(H5S_SCALAR));
    writeAttr(id(), obj, name, H5T_NATIVE_DOUBLE, space.id(), &v, name_);
}


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const std::int64_t v
)
{
    handle space(H5Screate(H5S_SCALAR));
    writeAttr(id(), obj, name, H5T_NATIVE_INT64, space.id(), &v, name_);
}


void Foam::h5Io::file::attribute
(
    const std::string& obj,
    const std::string& name,
    const std::string& v
)
{
    handle space(H5Screate(H5S_SCALAR));
    handle type(stringType(v.size()));
    std::string buf(v);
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
    hsize_t dims[1] = {hsize_t(v.size())};
    handle space(H5Screate_simple(1, dims, nullptr));
    writeAttr(id(), obj, name, H5T_NATIVE_DOUBLE, space.id(), v.data(), name_);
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

template<class T>
std::vector<T> readNumeric
(
    const Foam::h5Io::file& f,
    Foam::h5Io::handle&& ds,
    const std::string& path,
    hid_t memType,
    const size_t nCols
)
{
    using namespace Foam::h5Io;
    auto bad = [&](const std::string& what)
    {
        FatalErrorInFunction
            << "Checkpoint " << f.name() << " is corrupt or truncated: dataset "
            << path.c_str() << ' ' << what.c_str() << Foam::exit(Foam::FatalError);
    };
    handle space(H5Dget_space(ds.id()));
    const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.id()) : -1;
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id(), dims, nullptr) < 0)
    {
        bad("has a bad shape");
    }
    if (rank == 1) dims[1] = 1;
    if (size_t(dims[1]) != nCols)
    {
        bad("has " + std::to_string(dims[1]) + " columns, expected " + std::to_string(nCols));
    }
    std::vector<T> v(size_t(dims[0])*nCols);
    if (!v.empty() && H5Dread(ds.id(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    {
        bad("cannot be read");
    }
    ds.close();
    const std::uint64_t c = checksum(v.data(), sizeof(T)*v.size());
    if (!f.hasAttr(path, "checksum") || std::uint64_t(f.attrInt(path, "checksum")) != c)
    {
        bad("fails its checksum");
    }
    return v;
}

} // End anonymous namespace


std::vector<double> Foam::h5Io::file::readDoubles
(
    const std::string& path,
    const size_t nCols
) const
{
    return readNumeric<double>(*this, openDataset(path), path, H5T_NATIVE_DOUBLE, nCols);
}


std::vector<std::int64_t> Foam::h5Io::file::readInts
(
    const std::string& path,
    const size_t nCols
) const
{
    return readNumeric<std::int64_t>(*this, openDataset(path), path, H5T_NATIVE_INT64, nCols);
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
    if (std::uint64_t(attrInt(path, "checksum")) != checksum(buf.data(), len*dims[0]))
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
