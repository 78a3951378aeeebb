#include "io/H5.h"

#include "core/Error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <memory>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <system_error>

namespace grit::h5
{

namespace
{
std::string NameOf(hid_t loc)
{
    char buf[512] = {0};
    H5Iget_name(loc, buf, sizeof buf);
    char file[512] = {0};
    H5Fget_name(loc, file, sizeof file);
    return std::string(file) + ":" + buf;
}

// HDF5 prints its own error stack unless told not to; grit reports errors itself. HDF5's exit
// handler closes the files still open, and after a failed write (a full disk) that close crashes
// (HDF5 1.10 frees a file it failed to close twice): grit closes its files itself, so the handler
// is turned off (H5dont_atexit must come before the library's first use).
struct Quiet
{
    Quiet()
    {
        H5dont_atexit();
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
};
const Quiet kQuiet;

template <typename T> hid_t TypeOf();
template <> hid_t TypeOf<Real>()
{
    return H5T_NATIVE_DOUBLE;
}
template <> hid_t TypeOf<std::uint64_t>()
{
    return H5T_NATIVE_UINT64;
}
template <> hid_t TypeOf<std::uint32_t>()
{
    return H5T_NATIVE_UINT32;
}
template <> hid_t TypeOf<std::uint8_t>()
{
    return H5T_NATIVE_UINT8;
}

// A dataset's creation properties: chunked (rows of about 1 MiB) with the Fletcher32 checksum
// when it holds data (HDF5 cannot chunk an empty fixed-size dataset; it has nothing to check).
Handle ChecksummedLayout(const std::vector<hsize_t>& dims, std::size_t valueBytes)
{
    Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    hsize_t n = 1;
    for (hsize_t d : dims)
        n *= d;
    if (n == 0 || dims.empty()) return props;
    std::vector<hsize_t> chunk = dims;
    const hsize_t rowBytes = n / dims[0] * valueBytes;
    chunk[0] = std::clamp<hsize_t>((hsize_t(1) << 20) / std::max<hsize_t>(1, rowBytes), 1, dims[0]);
    H5Pset_chunk(props.Id(), int(chunk.size()), chunk.data());
    H5Pset_fletcher32(props.Id());
    return props;
}

template <typename T>
void WriteT(hid_t loc, const std::string& name, const T* data, const std::vector<hsize_t>& dims)
{
    if (Exists(loc, name)) Delete(loc, name);
    Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
    Handle props = ChecksummedLayout(dims, sizeof(T));
    Handle set(H5Dcreate2(loc, name.c_str(), TypeOf<T>(), space.Id(), H5P_DEFAULT, props.Id(), H5P_DEFAULT),
               H5Dclose);
    if (!set.Valid()) FailWrite("HDF5: cannot create dataset '", name, "' in ", NameOf(loc));
    hsize_t n = 1;
    for (hsize_t d : dims)
        n *= d;
    if (n > 0 && H5Dwrite(set.Id(), TypeOf<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        FailWrite("HDF5: cannot write '", name, "' in ", NameOf(loc));
}

template <typename T> std::vector<T> ReadT(hid_t loc, const std::string& name, std::vector<hsize_t>* dims)
{
    Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    Require(set.Valid(), "HDF5: no dataset '", name, "' in ", NameOf(loc));
    Handle space(H5Dget_space(set.Id()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.Id());
    std::vector<hsize_t> d(std::size_t(std::max(rank, 0)));
    H5Sget_simple_extent_dims(space.Id(), d.data(), nullptr);
    hsize_t n = 1;
    for (hsize_t x : d)
        n *= x;
    std::vector<T> out(n);
    if (n > 0)
        Require(H5Dread(set.Id(), TypeOf<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0,
                "HDF5: cannot read '", name, "' in ", NameOf(loc),
                " (the file is damaged: a checksum does not match, or it is cut short)");
    if (dims) *dims = d;
    return out;
}
} // namespace

Handle& Handle::operator=(Handle&& o) noexcept
{
    if (this != &o)
    {
        Reset();
        mId = o.mId;
        mClose = o.mClose;
        o.mId = -1;
    }
    return *this;
}

void Handle::Reset()
{
    if (mId >= 0 && mClose) mClose(mId);
    mId = -1;
}

namespace
{
bool Finite(Real x)
{
    return std::isfinite(x);
}
bool Finite(const Vec3& x)
{
    return x.allFinite();
}
bool Finite(const Quat& x)
{
    return x.coeffs().allFinite();
}

template <typename T>
void RequireFiniteRows(const std::string& subject, const std::string& dataset, const std::vector<T>& v,
                       const std::string& remedy)
{
    for (std::size_t k = 0; k < v.size(); ++k)
        Require(Finite(v[k]), subject, ": ", dataset, " row ", k, " is not finite", remedy);
}
} // namespace

void RequireFinite(const std::string& subject, const std::string& dataset, const std::vector<Real>& v,
                   const std::string& remedy)
{
    RequireFiniteRows(subject, dataset, v, remedy);
}

void RequireFinite(const std::string& subject, const std::string& dataset, const std::vector<Vec3>& v,
                   const std::string& remedy)
{
    RequireFiniteRows(subject, dataset, v, remedy);
}

void RequireFinite(const std::string& subject, const std::string& dataset, const std::vector<Quat>& v,
                   const std::string& remedy)
{
    RequireFiniteRows(subject, dataset, v, remedy);
}

File::File(const std::string& path, Mode mode) : mPath(path)
{
    hid_t id = -1;
    if (mode == Mode::Create)
    {
        // The folder is made here, once for every file grit writes (results, beds, checkpoints), so
        // a file in its way is an input error naming the path, not a raw filesystem exception.
        const std::filesystem::path folder = std::filesystem::path(path).parent_path();
        std::error_code ec;
        if (!folder.empty()) std::filesystem::create_directories(folder, ec);
        Require(!ec, "cannot create the folder '", folder.string(), "' for '", path, "': ", ec.message());
        // Format 1.8 or later: object headers (and so attributes) carry metadata checksums.
        Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        H5Pset_libver_bounds(fapl.Id(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
        id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.Id());
        if (id < 0) FailWrite("HDF5: cannot create file '", path, "'");
    }
    else
        id = H5Fopen(path.c_str(), mode == Mode::ReadOnly ? H5F_ACC_RDONLY : H5F_ACC_RDWR, H5P_DEFAULT);
    Require(id >= 0, "HDF5: cannot ", mode == Mode::Create ? "create" : "open", " file '", path, "'");
    mFile = Handle(id, H5Fclose);
}

void File::Flush()
{
    if (mAbandoned) FailWrite("HDF5: '", mPath, "' is not written any more after a failed write");
    if (H5Fflush(mFile.Id(), H5F_SCOPE_GLOBAL) < 0)
    {
        Abandon();
        FailWrite("HDF5: cannot flush '", mPath, "' (", std::strerror(errno), ")");
    }
}

void File::Abandon()
{
    mFile.Release();
    mAbandoned = true;
}

namespace
{
std::string MiB(std::uint64_t bytes)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.2f MiB", double(bytes) / (1024.0 * 1024.0));
    return b;
}
} // namespace

void File::Reserve(std::uint64_t bytes)
{
    if (mAbandoned) FailWrite("HDF5: '", mPath, "' is not written any more after a failed write");
    const std::uint64_t need = bytes + kTailBytes;
    void* handle = nullptr;
    if (H5Fget_vfd_handle(mFile.Id(), H5P_DEFAULT, &handle) < 0 || !handle) return; // not a POSIX file
    const int fd = *static_cast<int*>(handle);
    struct stat st
    {
    };
    haddr_t eoa = 0;
    H5Fget_eoa(mFile.Id(), &eoa);
    const std::uint64_t end =
        std::max<std::uint64_t>(eoa, fstat(fd, &st) == 0 ? std::uint64_t(st.st_size) : 0);
    rlimit limit{};
    if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        end + need > limit.rlim_cur)
        FailWrite("cannot write '", mPath, "': it is ", MiB(end), " and its next write needs about ",
                  MiB(need), ", beyond this process's file-size limit (ulimit -f) of ", MiB(limit.rlim_cur));
    // Blocks preallocated past the end (the file's size unchanged) are the file's own: no other
    // writer can take them before HDF5 writes there.
    if (fallocate(fd, FALLOC_FL_KEEP_SIZE, off_t(end), off_t(need)) == 0) return;
    const int err = errno;
    if (err == ENOSPC || err == EDQUOT)
    {
        struct statvfs fs
        {
        };
        const std::uint64_t avail = fstatvfs(fd, &fs) == 0 ? std::uint64_t(fs.f_bavail) * fs.f_frsize : 0;
        FailWrite("cannot write '", mPath, "': the disk is full (its next write needs about ", MiB(need),
                  ", ", MiB(avail), " are free)");
    }
    // A file system without preallocation: compare with its free space instead.
    struct statvfs fs
    {
    };
    if (fstatvfs(fd, &fs) == 0 && std::uint64_t(fs.f_bavail) * fs.f_frsize < need)
        FailWrite("cannot write '", mPath, "': the disk is full (its next write needs about ", MiB(need),
                  ", ", MiB(std::uint64_t(fs.f_bavail) * fs.f_frsize), " are free)");
}

void WriteWhole(const std::string& path, const std::string& tmp, const std::string& what,
                const std::function<void(File&)>& body)
{
    std::unique_ptr<File> file;
    try
    {
        file = std::make_unique<File>(tmp, Mode::Create);
        body(*file);
        file->Flush();
        file.reset(); // closes it: nothing is left to write once it is flushed
    }
    catch (const std::exception& e)
    {
        if (file) file->Abandon();
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        FailWrite("cannot write ", what, " '", path, "': ", e.what(), "; '", path, "' is left as it was");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
    {
        std::filesystem::remove(tmp, ec);
        FailWrite("cannot write ", what, " '", path, "': renaming its temporary failed");
    }
}

std::vector<std::string> Unchecksummed(hid_t file)
{
    std::vector<std::string> out;
    auto visit = [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t
    {
        if (info->type != H5O_TYPE_DATASET) return 0;
        Handle set(H5Dopen2(obj, name, H5P_DEFAULT), H5Dclose);
        if (!set.Valid()) return -1;
        Handle space(H5Dget_space(set.Id()), H5Sclose);
        if (H5Sget_simple_extent_npoints(space.Id()) == 0) return 0;
        Handle props(H5Dget_create_plist(set.Id()), H5Pclose);
        unsigned flags = 0;
        std::size_t n = 0;
        unsigned values = 0;
        char filterName[16];
        if (H5Pget_filter_by_id2(props.Id(), H5Z_FILTER_FLETCHER32, &flags, &n, &values, sizeof filterName,
                                 filterName, nullptr) < 0)
            static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
    };
    Require(H5Ovisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, visit, &out) >= 0,
            "HDF5: cannot list the datasets of ", NameOf(file), " (the file is damaged)");
    return out;
}

bool Exists(hid_t loc, const std::string& path)
{
    // Check each prefix: H5Lexists fails on a missing intermediate group.
    std::size_t pos = 0;
    while (true)
    {
        const std::size_t slash = path.find('/', pos + 1);
        const std::string part = path.substr(0, slash);
        if (!part.empty() && part != "/" && H5Lexists(loc, part.c_str(), H5P_DEFAULT) <= 0) return false;
        if (slash == std::string::npos) return true;
        pos = slash;
    }
}

Handle Group(hid_t loc, const std::string& path)
{
    if (Exists(loc, path)) return OpenGroup(loc, path);
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl.Id(), 1);
    Handle g(H5Gcreate2(loc, path.c_str(), lcpl.Id(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.Valid()) FailWrite("HDF5: cannot create group '", path, "' in ", NameOf(loc));
    return g;
}

Handle OpenGroup(hid_t loc, const std::string& path)
{
    Handle g(H5Gopen2(loc, path.c_str(), H5P_DEFAULT), H5Gclose);
    Require(g.Valid(), "HDF5: no group '", path, "' in ", NameOf(loc));
    return g;
}

void Delete(hid_t loc, const std::string& path)
{
    Require(H5Ldelete(loc, path.c_str(), H5P_DEFAULT) >= 0, "HDF5: cannot delete '", path, "'");
}

void Write(hid_t l, const std::string& n, const Real* d, const std::vector<hsize_t>& s)
{
    WriteT(l, n, d, s);
}
void Write(hid_t l, const std::string& n, const std::uint64_t* d, const std::vector<hsize_t>& s)
{
    WriteT(l, n, d, s);
}
void Write(hid_t l, const std::string& n, const std::uint32_t* d, const std::vector<hsize_t>& s)
{
    WriteT(l, n, d, s);
}
void Write(hid_t l, const std::string& n, const std::uint8_t* d, const std::vector<hsize_t>& s)
{
    WriteT(l, n, d, s);
}
std::vector<Real> ReadReal(hid_t l, const std::string& n, std::vector<hsize_t>* d)
{
    return ReadT<Real>(l, n, d);
}
std::vector<std::uint64_t> ReadU64(hid_t l, const std::string& n)
{
    return ReadT<std::uint64_t>(l, n, nullptr);
}
std::vector<std::uint32_t> ReadU32(hid_t l, const std::string& n)
{
    return ReadT<std::uint32_t>(l, n, nullptr);
}
std::vector<std::uint8_t> ReadU8(hid_t l, const std::string& n)
{
    return ReadT<std::uint8_t>(l, n, nullptr);
}

void WriteVectors(hid_t loc, const std::string& name, const std::vector<Vec3>& v)
{
    std::vector<Real> flat;
    flat.reserve(3 * v.size());
    for (const auto& x : v)
        flat.insert(flat.end(), {x.x(), x.y(), x.z()});
    Write(loc, name, flat.data(), {hsize_t(v.size()), 3});
}

std::vector<Vec3> ReadVectors(hid_t loc, const std::string& name)
{
    const std::vector<Real> f = ReadReal(loc, name);
    std::vector<Vec3> out(f.size() / 3);
    for (std::size_t k = 0; k < out.size(); ++k)
        out[k] = Vec3(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
    return out;
}

void WriteQuaternions(hid_t loc, const std::string& name, const std::vector<Quat>& q)
{
    std::vector<Real> flat;
    flat.reserve(4 * q.size());
    for (const auto& x : q)
        flat.insert(flat.end(), {x.w(), x.x(), x.y(), x.z()});
    Write(loc, name, flat.data(), {hsize_t(q.size()), 4});
}

std::vector<Quat> ReadQuaternions(hid_t loc, const std::string& name)
{
    const std::vector<Real> f = ReadReal(loc, name);
    std::vector<Quat> out;
    out.reserve(f.size() / 4);
    for (std::size_t k = 0; k + 3 < f.size(); k += 4)
        out.emplace_back(f[k], f[k + 1], f[k + 2], f[k + 3]);
    return out;
}

void CreateAppendable(hid_t loc, const std::string& name, hsize_t chunk)
{
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
    Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(props.Id(), 1, &chunk);
    H5Pset_fletcher32(props.Id());
    Handle set(
        H5Dcreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.Id(), H5P_DEFAULT, props.Id(), H5P_DEFAULT),
        H5Dclose);
    if (!set.Valid()) FailWrite("HDF5: cannot create dataset '", name, "' in ", NameOf(loc));
}

hsize_t Length(hid_t loc, const std::string& name)
{
    Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    Require(set.Valid(), "HDF5: no dataset '", name, "' in ", NameOf(loc));
    Handle space(H5Dget_space(set.Id()), H5Sclose);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.Id(), &n, nullptr);
    return n;
}

void Append(hid_t loc, const std::string& name, const std::vector<Real>& values)
{
    if (values.empty()) return;
    Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    Require(set.Valid(), "HDF5: no dataset '", name, "' in ", NameOf(loc));
    hsize_t n = 0;
    {
        Handle space(H5Dget_space(set.Id()), H5Sclose);
        H5Sget_simple_extent_dims(space.Id(), &n, nullptr);
    }
    const hsize_t grown = n + values.size(), count = values.size();
    if (H5Dset_extent(set.Id(), &grown) < 0) FailWrite("HDF5: cannot extend '", name, "' in ", NameOf(loc));
    Handle file(H5Dget_space(set.Id()), H5Sclose);
    H5Sselect_hyperslab(file.Id(), H5S_SELECT_SET, &n, nullptr, &count, nullptr);
    Handle mem(H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Dwrite(set.Id(), H5T_NATIVE_DOUBLE, mem.Id(), file.Id(), H5P_DEFAULT, values.data()) < 0)
        FailWrite("HDF5: cannot append to '", name, "' in ", NameOf(loc));
}

void Truncate(hid_t loc, const std::string& name, hsize_t n)
{
    Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    Require(set.Valid() && H5Dset_extent(set.Id(), &n) >= 0, "HDF5: cannot truncate '", name, "'");
}

void SetAttr(hid_t loc, const std::string& name, const std::string& value)
{
    // Variable-length UTF-8, which readers (h5py, ParaView) take as text rather than bytes.
    if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.Id(), H5T_VARIABLE);
    H5Tset_cset(type.Id(), H5T_CSET_UTF8);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name.c_str(), type.Id(), space.Id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.Valid()) FailWrite("HDF5: cannot create attribute '", name, "' on ", NameOf(loc));
    const char* text = value.c_str();
    if (H5Awrite(a.Id(), type.Id(), &text) < 0)
        FailWrite("HDF5: cannot write attribute '", name, "' on ", NameOf(loc));
}

void SetAttrOn(hid_t loc, const std::string& object, const std::string& name, const std::string& value)
{
    Handle o(H5Oopen(loc, object.c_str(), H5P_DEFAULT), H5Oclose);
    if (!o.Valid()) FailWrite("HDF5: cannot open '", object, "' in ", NameOf(loc));
    SetAttr(o.Id(), name, value);
}

namespace
{
template <typename T> void SetNumberAttr(hid_t loc, const std::string& name, T value, hid_t type)
{
    if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(loc, name.c_str(), type, space.Id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.Valid()) FailWrite("HDF5: cannot create attribute '", name, "' on ", NameOf(loc));
    if (H5Awrite(a.Id(), type, &value) < 0)
        FailWrite("HDF5: cannot write attribute '", name, "' on ", NameOf(loc));
}
template <typename T> T GetNumberAttr(hid_t loc, const std::string& name, hid_t type)
{
    Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
    Require(a.Valid(), "HDF5: no attribute '", name, "' on ", NameOf(loc));
    T v{};
    Require(H5Aread(a.Id(), type, &v) >= 0, "HDF5: cannot read attribute '", name, "' on ", NameOf(loc));
    return v;
}
} // namespace

void SetAttr(hid_t loc, const std::string& name, Real value)
{
    SetNumberAttr(loc, name, value, H5T_NATIVE_DOUBLE);
}
void SetAttr(hid_t loc, const std::string& name, long long value)
{
    SetNumberAttr(loc, name, value, H5T_NATIVE_LLONG);
}
Real GetAttrReal(hid_t loc, const std::string& name)
{
    return GetNumberAttr<Real>(loc, name, H5T_NATIVE_DOUBLE);
}
long long GetAttrInt(hid_t loc, const std::string& name)
{
    return GetNumberAttr<long long>(loc, name, H5T_NATIVE_LLONG);
}

bool HasAttr(hid_t loc, const std::string& name)
{
    return H5Aexists(loc, name.c_str()) > 0;
}

std::string GetAttrString(hid_t loc, const std::string& name)
{
    Handle a(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
    Require(a.Valid(), "HDF5: no attribute '", name, "' on ", NameOf(loc));
    Handle type(H5Aget_type(a.Id()), H5Tclose);
    Require(H5Tget_class(type.Id()) == H5T_STRING, "HDF5: attribute '", name, "' is not a string");
    Handle space(H5Aget_space(a.Id()), H5Sclose);
    Require(H5Sget_simple_extent_npoints(space.Id()) == 1, "HDF5: attribute '", name, "' is not one string");
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_cset(mem.Id(), H5Tget_cset(type.Id())); // HDF5 does not convert between character sets
    if (H5Tis_variable_str(type.Id()) > 0)
    {
        // Variable length (what grit writes); older files hold fixed-length strings (below).
        H5Tset_size(mem.Id(), H5T_VARIABLE);
        char* text = nullptr;
        Require(H5Aread(a.Id(), mem.Id(), &text) >= 0 && text != nullptr, "HDF5: cannot read attribute '",
                name, "'");
        std::string s(text);
        H5free_memory(text);
        return s;
    }
    std::string s(H5Tget_size(type.Id()), '\0');
    H5Tset_size(mem.Id(), s.size());
    H5Tset_strpad(mem.Id(), H5T_STR_NULLPAD);
    Require(H5Aread(a.Id(), mem.Id(), s.data()) >= 0, "HDF5: cannot read attribute '", name, "'");
    while (!s.empty() && s.back() == '\0')
        s.pop_back();
    return s;
}

} // namespace grit::h5
