// A thin RAII layer over the HDF5 C API: files, groups, fixed and appendable datasets, attributes.
// Every failure throws an error naming the file and the object: a GritError for what cannot be
// read, a WriteFailure for what cannot be written.
//
// Files are written so that damage is found, not read: object headers carry HDF5's metadata
// checksums (file format 1.8 or later) and every dataset with data is chunked with the Fletcher32
// filter, so a flipped bit makes its read fail. Before each write, its owner reserves room on the
// disk (File::Reserve), so a full disk or a file-size limit stops a run before HDF5 writes half of
// an update, which would leave the file unreadable.
#pragma once

#include "core/Types.h"

#include <hdf5.h>

#include <functional>
#include <string>
#include <vector>

namespace grit::h5
{

/// An owned hid_t closed by the matching H5?close.
class Handle
{
public:
    Handle() = default;
    Handle(hid_t id, herr_t (*close)(hid_t)) : mId(id), mClose(close) {}
    ~Handle() { Reset(); }
    Handle(Handle&& o) noexcept : mId(o.mId), mClose(o.mClose) { o.mId = -1; }
    Handle& operator=(Handle&& o) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    hid_t Id() const { return mId; }
    bool Valid() const { return mId >= 0; }
    void Reset();
    /// Forgets the id without closing it.
    void Release() { mId = -1; }

private:
    hid_t mId = -1;
    herr_t (*mClose)(hid_t) = nullptr;
};

enum class Mode
{
    Create,   ///< truncate or create
    ReadOnly, ///< open existing
    ReadWrite ///< open existing for appending
};

class File
{
public:
    File(const std::string& path, Mode mode);
    hid_t Id() const { return mFile.Id(); }
    const std::string& Path() const { return mPath; }
    /// Writes everything buffered to disk (what a killed run keeps). A WriteFailure on failure,
    /// after which the file is abandoned (see Abandon).
    void Flush();
    void Close() { mFile.Reset(); }
    /// Makes sure the next writes, about `bytes` in all, plus kTailBytes for a last status
    /// attribute, fit: under the process's file-size limit (ulimit -f) and on the disk (blocks
    /// preallocated past the file's end, or the free space where the file system cannot). Throws
    /// a WriteFailure saying what is short, before anything is written.
    void Reserve(std::uint64_t bytes);
    /// After a failed write: drops the handle without closing it, so HDF5 writes nothing more into
    /// the file (closing would write metadata that the failure has made inconsistent).
    void Abandon();
    bool Abandoned() const { return mAbandoned; }
    static constexpr std::uint64_t kTailBytes = 256 * 1024;

private:
    std::string mPath;
    Handle mFile;
    bool mAbandoned = false;
};

/// Writes a file whole or not at all: `body` writes into `tmp` (a new file beside `path`), which
/// is then renamed to `path`. On any failure (a full disk) `tmp` is removed, `path` is left as it
/// was, and a WriteFailure "cannot write <what> '<path>': <why>; ..." is thrown.
void WriteWhole(const std::string& path, const std::string& tmp, const std::string& what,
                const std::function<void(File&)>& body);

/// Names of the datasets under `file` that hold data without the Fletcher32 checksum (empty when
/// every one has it): a file that should carry checksums is refused when this is not empty.
std::vector<std::string> Unchecksummed(hid_t file);

bool Exists(hid_t loc, const std::string& path);
/// Opens a group, creating it (and its parents) when absent.
Handle Group(hid_t loc, const std::string& path);
Handle OpenGroup(hid_t loc, const std::string& path);
void Delete(hid_t loc, const std::string& path);

/// Fixed-size datasets: `dims` gives the shape (e.g. {n, 3}); data is row-major.
void Write(hid_t loc, const std::string& name, const Real* data, const std::vector<hsize_t>& dims);
void Write(hid_t loc, const std::string& name, const std::uint64_t* data, const std::vector<hsize_t>& dims);
void Write(hid_t loc, const std::string& name, const std::uint32_t* data, const std::vector<hsize_t>& dims);
void Write(hid_t loc, const std::string& name, const std::uint8_t* data, const std::vector<hsize_t>& dims);
/// Reads a whole dataset; `dims` receives its shape.
std::vector<Real> ReadReal(hid_t loc, const std::string& name, std::vector<hsize_t>* dims = nullptr);
std::vector<std::uint64_t> ReadU64(hid_t loc, const std::string& name);
std::vector<std::uint32_t> ReadU32(hid_t loc, const std::string& name);
std::vector<std::uint8_t> ReadU8(hid_t loc, const std::string& name);

/// n x 3 datasets of vectors and n x 4 of quaternions (w, x, y, z).
void WriteVectors(hid_t loc, const std::string& name, const std::vector<Vec3>& v);
std::vector<Vec3> ReadVectors(hid_t loc, const std::string& name);
void WriteQuaternions(hid_t loc, const std::string& name, const std::vector<Quat>& q);
std::vector<Quat> ReadQuaternions(hid_t loc, const std::string& name);

/// Refuses a dataset read back with a non-finite number: a GritError "<subject>: <dataset> row k is
/// not finite<remedy>", where subject names the file (e.g. "checkpoint 'dir/checkpoint.h5'").
void RequireFinite(const std::string& subject, const std::string& dataset, const std::vector<Real>& v,
                   const std::string& remedy);
void RequireFinite(const std::string& subject, const std::string& dataset, const std::vector<Vec3>& v,
                   const std::string& remedy);
void RequireFinite(const std::string& subject, const std::string& dataset, const std::vector<Quat>& v,
                   const std::string& remedy);

/// A one-dimensional double dataset that grows by appending (chunked, unlimited).
void CreateAppendable(hid_t loc, const std::string& name, hsize_t chunk);
void Append(hid_t loc, const std::string& name, const std::vector<Real>& values);
/// Cuts an appendable dataset to its first `n` values.
void Truncate(hid_t loc, const std::string& name, hsize_t n);
hsize_t Length(hid_t loc, const std::string& name);

void SetAttr(hid_t loc, const std::string& name, const std::string& value);
/// Sets a string attribute on the object `object` (a path relative to loc).
void SetAttrOn(hid_t loc, const std::string& object, const std::string& name, const std::string& value);
void SetAttr(hid_t loc, const std::string& name, Real value);
void SetAttr(hid_t loc, const std::string& name, long long value);
bool HasAttr(hid_t loc, const std::string& name);
std::string GetAttrString(hid_t loc, const std::string& name);
Real GetAttrReal(hid_t loc, const std::string& name);
long long GetAttrInt(hid_t loc, const std::string& name);

} // namespace grit::h5
