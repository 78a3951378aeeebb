// The scene as a tree of YAML values that remembers where each value came from (file, line,
// column), with includes, `--set` overrides and `${name}` variables resolved before anything is read.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace grit
{

/// One value of a scene: null, a scalar (kept as text), a map (ordered) or a sequence.
struct SceneNode
{
    enum class Kind
    {
        Null,
        Scalar,
        Map,
        Sequence
    };
    Kind kind = Kind::Null;
    std::string scalar;
    std::vector<std::pair<std::string, SceneNode>> map;
    std::vector<SceneNode> seq;
    std::string file;    ///< where the value was written ("--set" for command-line overrides)
    int line = 0;        ///< 1-based; 0 when unknown
    int column = 0;      ///< 1-based
    std::string keyFile; ///< map values: where their key was written
    int keyLine = 0, keyColumn = 0;

    const SceneNode* Find(const std::string& key) const;
    SceneNode* Find(const std::string& key);
    /// "file:line:column" of this value.
    std::string Where() const;
};

/// Parses YAML text; `file` names it in errors and in every node. Throws a GritError with the
/// file, line and column of a syntax error.
SceneNode ParseSceneText(const std::string& text, const std::string& file);

/// Loads a scene file with its includes: a top-level `include: [files]` (paths relative to the
/// including file) loads those first, in order, and this file's values are deep-merged over them
/// (maps merge key by key, anything else replaces). Cycles and unreadable files are errors naming
/// the including file, line and key.
SceneNode LoadSceneFile(const std::string& path);

/// Applies one `path.to.key=value` override (`value` is YAML: a number, a string, [1, 2, 3] ...);
/// sequence items are addressed by index (walls.0.material). Missing map keys are created, so a
/// misspelt one is caught by the strict reader like any unknown key.
void ApplyOverride(SceneNode& root, const std::string& assignment);

/// Replaces `${name}` in every scalar by the top-level `variables: {name: value}` entry; an unknown
/// name is an error naming where it was used.
void SubstituteVariables(SceneNode& root);

/// YAML text of a tree (block style); ParseSceneText(EmitScene(t)) has the same content as t.
std::string EmitScene(const SceneNode& root);

/// Same kinds, scalars, keys and items (where values came from is ignored).
bool SameContent(const SceneNode& a, const SceneNode& b);

} // namespace grit
