// Plain key-value settings of a plugin, with checked typed access that names the plugin and key.
#pragma once

#include "core/Types.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace grit
{

/// Settings given to a plugin as text values (from a scene file or code). Every read is checked;
/// Finish() rejects keys the plugin never read, so a typo is an error and not a silent default.
class PluginSettings
{
public:
    PluginSettings() = default;
    /// `context` names where the settings came from (e.g. "scene.yaml: contact_model"), for errors.
    PluginSettings(std::string context, std::map<std::string, std::string> values);

    void Set(const std::string& key, const std::string& value) { mValues[key] = value; }
    bool Has(const std::string& key) const { return mValues.count(key) != 0; }
    /// Value of `key` as one of `choices`, or `fallback` when absent (a documented default).
    std::string GetChoice(const std::string& key, const std::vector<std::string>& choices,
                          const std::string& fallback) const;
    /// Value of `key` as a finite number, or `fallback` when absent.
    Real GetReal(const std::string& key, Real fallback) const;
    /// Value of `key` as text, or `fallback` when absent.
    std::string GetText(const std::string& key, const std::string& fallback) const;
    /// Throws if a key was given that no Get* call asked for.
    void Finish(const std::string& plugin) const;
    const std::map<std::string, std::string>& Values() const { return mValues; }

private:
    std::string mContext = "settings";
    std::map<std::string, std::string> mValues;
    mutable std::set<std::string> mRead;
};

} // namespace grit
