// Strict, typed reading of a scene map: every read names the key path, and every error names the
// file, line and column, the key path and what was expected. Unread keys are errors (Finish).
#pragma once

#include "core/Types.h"
#include "scene/SceneTree.h"

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace grit
{

/// Closed or open bounds a number must satisfy.
struct Range
{
    Real lo = -1e308, hi = 1e308;
    bool loOpen = false, hiOpen = false;
    static Range Positive() { return {0, 1e308, true, false}; }
    static Range NonNegative() { return {0, 1e308, false, false}; }
    static Range Any() { return {}; }
    static Range Closed(Real a, Real b) { return {a, b, false, false}; }
    bool Contains(Real x) const;
    std::string Describe() const;
};

class SceneReader
{
public:
    /// Reads map `node`, found at key path `path` ("" for the root). The node must outlive the reader.
    SceneReader(const SceneNode& node, std::string path);

    bool Has(const std::string& key) const;
    /// Required child map.
    SceneReader Map(const std::string& key) const;
    /// Children of a required (or, with Has, optional) sequence, each read as a map.
    std::vector<SceneReader> MapList(const std::string& key) const;
    /// Map entries of a required child map: (name, reader of the entry's value map).
    std::vector<std::pair<std::string, SceneReader>> NamedMaps(const std::string& key) const;

    Real Number(const std::string& key, const Range& r, const std::string& unit) const;
    /// Optional number with the documented default `fallback`.
    Real Number(const std::string& key, const Range& r, const std::string& unit, Real fallback) const;
    long Integer(const std::string& key, long lo, long hi) const;
    long Integer(const std::string& key, long lo, long hi, long fallback) const;
    bool Bool(const std::string& key, bool fallback) const;
    std::string String(const std::string& key) const;
    std::string String(const std::string& key, const std::string& fallback) const;
    /// One of `choices`.
    std::string Choice(const std::string& key, const std::vector<std::string>& choices) const;
    std::string Choice(const std::string& key, const std::vector<std::string>& choices,
                       const std::string& fallback) const;
    /// A list of `n` finite numbers, e.g. a 3-vector.
    std::vector<Real> Numbers(const std::string& key, std::size_t n, const std::string& unit) const;
    Vec3 Vector(const std::string& key, const std::string& unit) const;
    Vec3 Vector(const std::string& key, const std::string& unit, const Vec3& fallback) const;
    /// A list of numbers of any length >= 1.
    std::vector<Real> NumberList(const std::string& key, const Range& r, const std::string& unit) const;
    /// A path to an existing file, resolved relative to the file the value was written in.
    std::string ExistingFile(const std::string& key) const;
    /// A path (need not exist), resolved the same way.
    std::string Path(const std::string& key) const;
    /// The plain key: value entries of a child map as text (plugin settings); all read here.
    std::vector<std::pair<std::string, std::string>> ScalarMap(const std::string& key) const;

    /// Throws naming the first key that was never read.
    void Finish() const;
    [[noreturn]] void Error(const std::string& key, const std::string& expected) const;
    const SceneNode& Node() const { return *mNode; }
    const std::string& KeyPath() const { return mPath; }
    std::string Child(const std::string& key) const { return mPath.empty() ? key : mPath + "." + key; }

private:
    const SceneNode& Get(const std::string& key) const;
    std::string Scalar(const std::string& key, const std::string& expected) const;

    const SceneNode* mNode;
    std::string mPath;
    std::shared_ptr<std::set<std::string>> mRead;
};

/// Error text for a value: "file:line:col: key.path: expected ..., got 'text'".
std::string DescribeAt(const SceneNode& n, const std::string& path, const std::string& expected);

} // namespace grit
