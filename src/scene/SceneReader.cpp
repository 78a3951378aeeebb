#include "scene/SceneReader.h"

#include "core/Error.h"
#include "core/NumberText.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace grit
{

namespace fs = std::filesystem;

bool Range::Contains(Real x) const
{
    return (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
}

std::string Range::Describe() const
{
    std::ostringstream s;
    if (lo > -1e307 && hi < 1e307)
        s << "in " << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
    else if (lo > -1e307)
        s << (loOpen ? "> " : ">= ") << lo;
    else if (hi < 1e307)
        s << (hiOpen ? "< " : "<= ") << hi;
    else
        s << "finite";
    return s.str();
}

std::string DescribeAt(const SceneNode& n, const std::string& path, const std::string& expected)
{
    std::ostringstream s;
    s << n.Where() << ": " << path << ": expected " << expected;
    if (n.kind == SceneNode::Kind::Scalar)
        s << ", got '" << n.scalar << "'";
    else if (n.kind == SceneNode::Kind::Map)
        s << ", got a map";
    else if (n.kind == SceneNode::Kind::Sequence)
        s << ", got a list";
    else
        s << ", got nothing";
    return s.str();
}

SceneReader::SceneReader(const SceneNode& node, std::string path)
    : mNode(&node), mPath(std::move(path)), mRead(std::make_shared<std::set<std::string>>())
{
    Require(node.kind == SceneNode::Kind::Map,
            DescribeAt(node, mPath.empty() ? "scene" : mPath, "a map of keys"));
}

bool SceneReader::Has(const std::string& key) const
{
    mRead->insert(key);
    const SceneNode* n = mNode->Find(key);
    return n != nullptr && n->kind != SceneNode::Kind::Null;
}

const SceneNode& SceneReader::Get(const std::string& key) const
{
    mRead->insert(key);
    const SceneNode* n = mNode->Find(key);
    Require(n != nullptr, mNode->Where(), ": ", mPath.empty() ? "scene" : mPath, ": required key '", key,
            "' is missing");
    return *n;
}

void SceneReader::Error(const std::string& key, const std::string& expected) const
{
    const SceneNode* n = mNode->Find(key);
    Fail(DescribeAt(n ? *n : *mNode, Child(key), expected));
}

SceneReader SceneReader::Map(const std::string& key) const
{
    const SceneNode& n = Get(key);
    if (n.kind != SceneNode::Kind::Map) Error(key, "a map of keys");
    return SceneReader(n, Child(key));
}

std::vector<SceneReader> SceneReader::MapList(const std::string& key) const
{
    const SceneNode& n = Get(key);
    if (n.kind != SceneNode::Kind::Sequence) Error(key, "a list of maps");
    std::vector<SceneReader> out;
    for (std::size_t k = 0; k < n.seq.size(); ++k)
    {
        const std::string p = Child(key) + "." + std::to_string(k);
        Require(n.seq[k].kind == SceneNode::Kind::Map, DescribeAt(n.seq[k], p, "a map of keys"));
        out.emplace_back(n.seq[k], p);
    }
    return out;
}

std::vector<std::pair<std::string, SceneReader>> SceneReader::NamedMaps(const std::string& key) const
{
    const SceneNode& n = Get(key);
    if (n.kind != SceneNode::Kind::Map) Error(key, "a map of name: {...} entries");
    std::vector<std::pair<std::string, SceneReader>> out;
    for (const auto& [name, v] : n.map)
    {
        const std::string p = Child(key) + "." + name;
        Require(v.kind == SceneNode::Kind::Map, DescribeAt(v, p, "a map of keys"));
        out.emplace_back(name, SceneReader(v, p));
    }
    return out;
}

std::string SceneReader::Scalar(const std::string& key, const std::string& expected) const
{
    const SceneNode& n = Get(key);
    if (n.kind != SceneNode::Kind::Scalar) Error(key, expected);
    return n.scalar;
}

namespace
{
bool ParseReal(const std::string& s, Real& out)
{
    return ParseNumberText(s, out);
}

// " (why)" after the value, when the grammar gave a reason.
std::string Because(const std::string& why)
{
    return why.empty() || why == "not a number" || why == "not an integer" ? "" : "; " + why;
}
} // namespace

Real SceneReader::Number(const std::string& key, const Range& r, const std::string& unit) const
{
    const std::string expected = "a number " + r.Describe() + (unit.empty() ? "" : " (" + unit + ")");
    Real x = 0;
    std::string why;
    if (!ParseNumberText(Scalar(key, expected), x, &why))
        Fail(DescribeAt(Get(key), Child(key), expected) + Because(why));
    if (!std::isfinite(x) || !r.Contains(x)) Error(key, expected);
    return x;
}

Real SceneReader::Number(const std::string& key, const Range& r, const std::string& unit, Real fallback) const
{
    return Has(key) ? Number(key, r, unit) : fallback;
}

long SceneReader::Integer(const std::string& key, long lo, long hi) const
{
    const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const std::string s = Scalar(key, expected);
    long v = 0;
    std::string why;
    if (!ParseIntegerText(s, v, &why)) Fail(DescribeAt(Get(key), Child(key), expected) + Because(why));
    if (v < lo || v > hi) Error(key, expected);
    return v;
}

long SceneReader::Integer(const std::string& key, long lo, long hi, long fallback) const
{
    return Has(key) ? Integer(key, lo, hi) : fallback;
}

bool SceneReader::Bool(const std::string& key, bool fallback) const
{
    if (!Has(key)) return fallback;
    const std::string s = Scalar(key, "true or false");
    if (s == "true") return true;
    if (s == "false") return false;
    Error(key, "true or false");
}

std::string SceneReader::String(const std::string& key) const
{
    const std::string s = Scalar(key, "a text value");
    if (s.empty()) Error(key, "a non-empty text value");
    return s;
}

std::string SceneReader::String(const std::string& key, const std::string& fallback) const
{
    return Has(key) ? String(key) : fallback;
}

std::string SceneReader::Choice(const std::string& key, const std::vector<std::string>& choices) const
{
    std::string expected = "one of";
    for (const auto& c : choices)
        expected += " '" + c + "'";
    const std::string s = Scalar(key, expected);
    for (const auto& c : choices)
        if (s == c) return s;
    Error(key, expected);
}

std::string SceneReader::Choice(const std::string& key, const std::vector<std::string>& choices,
                                const std::string& fallback) const
{
    return Has(key) ? Choice(key, choices) : fallback;
}

std::vector<Real> SceneReader::NumberList(const std::string& key, const Range& r,
                                          const std::string& unit) const
{
    const std::string expected =
        "a list of numbers " + r.Describe() + (unit.empty() ? "" : " (" + unit + ")");
    const SceneNode& n = Get(key);
    if (n.kind != SceneNode::Kind::Sequence || n.seq.empty()) Error(key, expected);
    std::vector<Real> out;
    for (std::size_t k = 0; k < n.seq.size(); ++k)
    {
        Real x = 0;
        const SceneNode& item = n.seq[k];
        Require(item.kind == SceneNode::Kind::Scalar && ParseReal(item.scalar, x) && std::isfinite(x) &&
                    r.Contains(x),
                DescribeAt(item, Child(key) + "." + std::to_string(k), "a number " + r.Describe()));
        out.push_back(x);
    }
    return out;
}

std::vector<Real> SceneReader::Numbers(const std::string& key, std::size_t count,
                                       const std::string& unit) const
{
    const std::string expected =
        "a list of " + std::to_string(count) + " finite numbers" + (unit.empty() ? "" : " (" + unit + ")");
    const SceneNode& n = Get(key);
    if (n.kind != SceneNode::Kind::Sequence || n.seq.size() != count) Error(key, expected);
    return NumberList(key, Range::Any(), unit);
}

Vec3 SceneReader::Vector(const std::string& key, const std::string& unit) const
{
    const std::vector<Real> v = Numbers(key, 3, unit);
    return Vec3(v[0], v[1], v[2]);
}

Vec3 SceneReader::Vector(const std::string& key, const std::string& unit, const Vec3& fallback) const
{
    return Has(key) ? Vector(key, unit) : fallback;
}

std::string SceneReader::Path(const std::string& key) const
{
    const std::string s = String(key);
    const SceneNode& n = Get(key);
    fs::path p(s);
    // Relative paths are relative to the file the value was written in (the working directory
    // for command-line overrides).
    if (p.is_relative() && n.file.rfind("--set", 0) != 0) p = fs::path(n.file).parent_path() / p;
    return p.lexically_normal().string();
}

std::string SceneReader::ExistingFile(const std::string& key) const
{
    const std::string p = Path(key);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) Error(key, "an existing file (looked for '" + p + "')");
    return p;
}

std::vector<std::pair<std::string, std::string>> SceneReader::ScalarMap(const std::string& key) const
{
    const SceneNode& n = Get(key);
    if (n.kind == SceneNode::Kind::Null) return {};
    if (n.kind != SceneNode::Kind::Map) Error(key, "a map of key: value settings");
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [k, v] : n.map)
    {
        // Plugins take text: a list of plain values is passed as "a, b, c".
        std::string text = v.scalar;
        if (v.kind == SceneNode::Kind::Sequence)
        {
            text.clear();
            for (const auto& item : v.seq)
            {
                Require(item.kind == SceneNode::Kind::Scalar,
                        DescribeAt(item, Child(key) + "." + k, "a plain value"));
                text += (text.empty() ? "" : ", ") + item.scalar;
            }
        }
        else
            Require(v.kind == SceneNode::Kind::Scalar,
                    DescribeAt(v, Child(key) + "." + k, "a plain value or a list"));
        out.emplace_back(k, text);
    }
    return out;
}

void SceneReader::Finish() const
{
    for (const auto& [k, v] : mNode->map)
        if (mRead->count(k) == 0 && v.kind != SceneNode::Kind::Null) // `key: ~` means absent
        {
            std::string known;
            for (const auto& r : *mRead)
                known += (known.empty() ? "" : ", ") + r;
            const std::string where = v.keyLine > 0 ? v.keyFile + ":" + std::to_string(v.keyLine) + ":" +
                                                          std::to_string(v.keyColumn)
                                                    : v.keyFile;
            Fail(where, ": ", Child(k), ": unknown key '", k,
                 "' (keys read here: ", known.empty() ? "none" : known, ")");
        }
}

} // namespace grit
