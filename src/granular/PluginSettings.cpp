#include "granular/PluginSettings.h"

#include "core/Error.h"
#include "core/NumberText.h"

#include <cmath>
#include <cstdlib>

namespace grit
{

PluginSettings::PluginSettings(std::string context, std::map<std::string, std::string> values)
    : mContext(std::move(context)), mValues(std::move(values))
{
}

std::string PluginSettings::GetChoice(const std::string& key, const std::vector<std::string>& choices,
                                      const std::string& fallback) const
{
    mRead.insert(key);
    auto it = mValues.find(key);
    if (it == mValues.end()) return fallback;
    for (const auto& c : choices)
        if (c == it->second) return c;
    std::string list;
    for (const auto& c : choices)
        list += (list.empty() ? "" : ", ") + c;
    Fail(mContext, ": key '", key, "' must be one of {", list, "}, got '", it->second, "'");
}

Real PluginSettings::GetReal(const std::string& key, Real fallback) const
{
    mRead.insert(key);
    auto it = mValues.find(key);
    if (it == mValues.end()) return fallback;
    Real v = 0;
    std::string why;
    Require(ParseNumberText(it->second, v, &why) && std::isfinite(v), mContext, ": key '", key,
            "' must be a finite number, got '", it->second, "'",
            why.empty() || why == "not a number" ? "" : "; " + why);
    return v;
}

std::string PluginSettings::GetText(const std::string& key, const std::string& fallback) const
{
    mRead.insert(key);
    auto it = mValues.find(key);
    return it == mValues.end() ? fallback : it->second;
}

void PluginSettings::Finish(const std::string& plugin) const
{
    for (const auto& kv : mValues)
        Require(mRead.count(kv.first) != 0, mContext, ": unknown key '", kv.first, "' for plugin '", plugin,
                "'");
}

} // namespace grit
