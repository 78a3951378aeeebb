#include "scene/SceneTree.h"

#include "core/Error.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace grit
{

namespace fs = std::filesystem;

const SceneNode* SceneNode::Find(const std::string& key) const
{
    for (const auto& [k, v] : map)
        if (k == key) return &v;
    return nullptr;
}

SceneNode* SceneNode::Find(const std::string& key)
{
    for (auto& [k, v] : map)
        if (k == key) return &v;
    return nullptr;
}

std::string SceneNode::Where() const
{
    std::ostringstream s;
    s << file;
    if (line > 0) s << ":" << line << ":" << column;
    return s.str();
}

namespace
{
// Bounds on what a scene may make the reader do: a YAML alias ('*name') is a reference, so a few
// lines of aliases of aliases ("billion laughs") expand to billions of nodes; scene files are a few
// kilobytes with hundreds of nodes.
constexpr std::size_t kMaxSceneNodes = 1000000;
constexpr std::uintmax_t kMaxSceneBytes = 4u << 20;

SceneNode Convert(const YAML::Node& y, const std::string& file, std::size_t& budget)
{
    Require(budget-- > 0, file, ": the scene expands to more than ", kMaxSceneNodes,
            " YAML nodes (aliases, '*name', that repeat each other?); a scene is far smaller");
    SceneNode n;
    n.file = file;
    const YAML::Mark m = y.Mark();
    if (!m.is_null())
    {
        n.line = m.line + 1;
        n.column = m.column + 1;
    }
    switch (y.Type())
    {
    case YAML::NodeType::Scalar:
        n.kind = SceneNode::Kind::Scalar;
        n.scalar = y.Scalar();
        // yaml-cpp tags a plain scalar "?" and a quoted one "!"; anything else was written as a tag
        // (!!str, !!float, !custom), which grit does not read: refused rather than ignored.
        Require(y.Tag() == "?" || y.Tag() == "!" || y.Tag().empty(), file, ":", y.Mark().line + 1, ":",
                y.Mark().column + 1, ": YAML tag '", y.Tag(), "' on '", y.Scalar(),
                "': grit reads no tags (values are read by their key); write the value without it");
        break;
    case YAML::NodeType::Sequence:
        n.kind = SceneNode::Kind::Sequence;
        for (const auto& item : y)
            n.seq.push_back(Convert(item, file, budget));
        break;
    case YAML::NodeType::Map:
        n.kind = SceneNode::Kind::Map;
        for (const auto& kv : y)
        {
            const YAML::Mark km = kv.first.Mark();
            const std::string where =
                file + ":" + std::to_string(km.line + 1) + ":" + std::to_string(km.column + 1);
            Require(kv.first.IsScalar(), where, ": map keys must be plain names");
            const std::string key = kv.first.Scalar();
            Require(n.Find(key) == nullptr, where, ": key '", key, "' appears twice in the same map");
            SceneNode v = Convert(kv.second, file, budget);
            v.keyFile = file;
            v.keyLine = km.line + 1;
            v.keyColumn = km.column + 1;
            if (v.line == 0) // a null value has no mark of its own: point at its key
            {
                v.line = v.keyLine;
                v.column = v.keyColumn;
            }
            n.map.emplace_back(key, std::move(v));
        }
        break;
    default:
        n.kind = SceneNode::Kind::Null;
    }
    return n;
}

// Deep merge: maps key by key, anything else replaced by `over`.
void Merge(SceneNode& base, const SceneNode& over)
{
    if (base.kind != SceneNode::Kind::Map || over.kind != SceneNode::Kind::Map)
    {
        base = over;
        return;
    }
    for (const auto& [k, v] : over.map)
    {
        if (SceneNode* b = base.Find(k))
            Merge(*b, v);
        else
            base.map.emplace_back(k, v);
    }
}

SceneNode LoadWithIncludes(const fs::path& path, std::vector<fs::path>& stack, const std::string& from)
{
    // Only regular files: a directory reads as nothing, and /dev/zero, /dev/urandom or a pipe never end.
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    Require(fs::exists(st), from, "cannot read scene file '", path.string(), "': no such file");
    Require(fs::is_regular_file(st), from, "scene file '", path.string(), "' is not a regular file (",
            fs::is_directory(st) ? "a directory" : "a device, pipe or socket", ")");
    const std::uintmax_t bytes = fs::file_size(path, ec);
    Require(!ec && bytes <= kMaxSceneBytes, from, "scene file '", path.string(), "' has ", bytes,
            " bytes; scene files are at most ", kMaxSceneBytes, " bytes");
    std::ifstream in(path);
    Require(bool(in), from, "cannot read scene file '", path.string(), "'");
    std::stringstream text;
    text << in.rdbuf();
    SceneNode root = ParseSceneText(text.str(), path.string());
    if (root.kind == SceneNode::Kind::Null) root.kind = SceneNode::Kind::Map;
    Require(root.kind == SceneNode::Kind::Map, root.Where(), ": a scene file must be a map of keys");
    const fs::path canonical = fs::weakly_canonical(path);
    for (const auto& p : stack)
        Require(p != canonical, from, "include cycle: '", path.string(), "' includes itself");
    stack.push_back(canonical);

    SceneNode merged;
    merged.kind = SceneNode::Kind::Map;
    merged.file = root.file;
    merged.line = root.line;
    merged.column = root.column;
    if (const SceneNode* inc = root.Find("include"))
    {
        std::vector<const SceneNode*> files;
        if (inc->kind == SceneNode::Kind::Scalar)
            files.push_back(inc);
        else if (inc->kind == SceneNode::Kind::Sequence)
            for (const auto& f : inc->seq)
                files.push_back(&f);
        else
            Fail(inc->Where(), ": include: expected a file name or a list of file names");
        for (const SceneNode* f : files)
        {
            Require(f->kind == SceneNode::Kind::Scalar, f->Where(), ": include: expected a file name");
            Require(!f->scalar.empty(), f->Where(), ": include: an empty file name");
            const fs::path target = path.parent_path() / f->scalar;
            Merge(merged, LoadWithIncludes(target, stack, f->Where() + ": include: "));
        }
        std::erase_if(root.map, [](const auto& kv) { return kv.first == "include"; });
    }
    Merge(merged, root);
    stack.pop_back();
    return merged;
}

void Emit(YAML::Emitter& e, const SceneNode& n)
{
    switch (n.kind)
    {
    case SceneNode::Kind::Null:
        e << YAML::Null;
        break;
    case SceneNode::Kind::Scalar:
        e << n.scalar;
        break;
    case SceneNode::Kind::Sequence:
        e << YAML::BeginSeq;
        for (const auto& s : n.seq)
            Emit(e, s);
        e << YAML::EndSeq;
        break;
    case SceneNode::Kind::Map:
        e << YAML::BeginMap;
        for (const auto& [k, v] : n.map)
        {
            e << YAML::Key << k << YAML::Value;
            Emit(e, v);
        }
        e << YAML::EndMap;
        break;
    }
}

void Substitute(SceneNode& n, const SceneNode& vars)
{
    if (n.kind == SceneNode::Kind::Scalar)
    {
        std::string out;
        std::size_t pos = 0;
        while (true)
        {
            const std::size_t a = n.scalar.find("${", pos);
            if (a == std::string::npos) break;
            const std::size_t b = n.scalar.find('}', a);
            Require(b != std::string::npos, n.Where(), ": unterminated '${' in '", n.scalar, "'");
            const std::string name = n.scalar.substr(a + 2, b - a - 2);
            const SceneNode* v = vars.kind == SceneNode::Kind::Map ? vars.Find(name) : nullptr;
            Require(v != nullptr && v->kind == SceneNode::Kind::Scalar, n.Where(), ": '${", name,
                    "}' names no scalar in the top-level 'variables' map");
            out += n.scalar.substr(pos, a - pos) + v->scalar;
            pos = b + 1;
            // A value that is one whole ${name} is the variable's value: it takes the place where
            // the variable was written, so a relative path resolves from that file and an error
            // points at the number the user typed.
            if (a == 0 && pos == n.scalar.size())
            {
                n.file = v->file;
                n.line = v->line;
                n.column = v->column;
            }
        }
        if (pos > 0) n.scalar = out + n.scalar.substr(pos);
    }
    for (auto& [k, v] : n.map)
        Substitute(v, vars);
    for (auto& s : n.seq)
        Substitute(s, vars);
}
} // namespace

SceneNode ParseSceneText(const std::string& text, const std::string& file)
{
    try
    {
        std::size_t budget = kMaxSceneNodes;
        const std::vector<YAML::Node> docs = YAML::LoadAll(text);
        Require(docs.size() <= 1, file, ": holds ", docs.size(),
                " YAML documents (separated by '---'); grit reads one");
        return Convert(docs.empty() ? YAML::Node() : docs[0], file, budget);
    }
    catch (const YAML::Exception& e)
    {
        Fail(file, ":", e.mark.line + 1, ":", e.mark.column + 1, ": YAML syntax error: ", e.msg);
    }
}

SceneNode LoadSceneFile(const std::string& path)
{
    std::vector<fs::path> stack;
    return LoadWithIncludes(fs::path(path), stack, "");
}

void ApplyOverride(SceneNode& root, const std::string& assignment)
{
    const std::size_t eq = assignment.find('=');
    Require(eq != std::string::npos && eq > 0, "--set '", assignment, "': expected path.to.key=value");
    const std::string path = assignment.substr(0, eq);
    SceneNode value = ParseSceneText(assignment.substr(eq + 1), "--set " + path);
    SceneNode* n = &root;
    std::size_t start = 0;
    while (true)
    {
        const std::size_t dot = path.find('.', start);
        const std::string part =
            path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        Require(!part.empty(), "--set '", assignment, "': empty key in the path");
        if (n->kind == SceneNode::Kind::Sequence)
        {
            std::size_t used = 0;
            long index = -1;
            try
            {
                index = std::stol(part, &used);
            }
            catch (const std::exception&)
            {
            }
            Require(used == part.size() && index >= 0 && std::size_t(index) < n->seq.size(), "--set '",
                    assignment, "': '", part, "' must index the list at ", n->Where(), " (0 to ",
                    n->seq.size() - 1, ")");
            n = &n->seq[std::size_t(index)];
        }
        else
        {
            if (n->kind != SceneNode::Kind::Map)
            {
                // The node becomes a map; where its key was written stays, so that an error about
                // the key (an unknown one, say) still points at the file or at this --set.
                SceneNode map;
                map.kind = SceneNode::Kind::Map;
                map.file = "--set " + path;
                map.keyFile = n->keyFile;
                map.keyLine = n->keyLine;
                map.keyColumn = n->keyColumn;
                *n = std::move(map);
            }
            SceneNode* next = n->Find(part);
            if (next == nullptr)
            {
                SceneNode fresh;
                fresh.file = fresh.keyFile = "--set " + path;
                n->map.emplace_back(part, fresh);
                next = &n->map.back().second;
            }
            n = next;
        }
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    const std::string keyFile = n->keyFile;
    const int keyLine = n->keyLine, keyColumn = n->keyColumn;
    *n = std::move(value);
    n->keyFile = keyFile;
    n->keyLine = keyLine;
    n->keyColumn = keyColumn;
}

void SubstituteVariables(SceneNode& root)
{
    SceneNode vars;
    if (const SceneNode* v = root.Find("variables"))
    {
        Require(v->kind == SceneNode::Kind::Map, v->Where(), ": variables: expected a map of name: value");
        vars = *v;
    }
    Substitute(root, vars);
}

std::string EmitScene(const SceneNode& root)
{
    YAML::Emitter e;
    Emit(e, root);
    return std::string(e.c_str()) + "\n";
}

bool SameContent(const SceneNode& a, const SceneNode& b)
{
    if (a.kind != b.kind || a.scalar != b.scalar || a.map.size() != b.map.size() ||
        a.seq.size() != b.seq.size())
        return false;
    for (std::size_t k = 0; k < a.map.size(); ++k)
        if (a.map[k].first != b.map[k].first || !SameContent(a.map[k].second, b.map[k].second)) return false;
    for (std::size_t k = 0; k < a.seq.size(); ++k)
        if (!SameContent(a.seq[k], b.seq[k])) return false;
    return true;
}

} // namespace grit
