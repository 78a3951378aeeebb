// A registry of plugin factories by name: what contact models and wheel drivers have in common.
#pragma once

#include "core/Error.h"
#include "granular/PluginSettings.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace grit
{

/// Factories of `Product` by name. `kind` names the product in errors ("contact model", "driver").
template <typename Product> class NamedRegistry
{
public:
    using Factory = std::function<std::unique_ptr<Product>(const PluginSettings&)>;

    explicit NamedRegistry(std::string kind) : mKind(std::move(kind)) {}

    /// Adds a factory; a second one of the same name is an error.
    void Register(const std::string& name, const std::string& description, Factory factory)
    {
        Require(!Has(name), mKind, " '", name, "' registered twice");
        mEntries.push_back({name, description, std::move(factory)});
    }
    /// Builds `name` from `settings`; an unknown name lists the known ones.
    std::unique_ptr<Product> Create(const std::string& name, const PluginSettings& settings) const
    {
        for (const auto& e : mEntries)
            if (e.name == name) return e.factory(settings);
        std::string known;
        for (const auto& e : mEntries)
            known += (known.empty() ? "" : ", ") + e.name;
        Fail("unknown ", mKind, " '", name, "'; known: ", known);
    }
    bool Has(const std::string& name) const
    {
        for (const auto& e : mEntries)
            if (e.name == name) return true;
        return false;
    }
    std::vector<std::string> Names() const
    {
        std::vector<std::string> names;
        for (const auto& e : mEntries)
            names.push_back(e.name);
        return names;
    }

private:
    struct Entry
    {
        std::string name, description;
        Factory factory;
    };
    std::string mKind;
    std::vector<Entry> mEntries;
};

/// One row of a checked-in table of built-in plugins (plugins/Builtin*.cpp).
template <typename Product> struct BuiltinEntry
{
    const char* name;
    const char* description;
    std::unique_ptr<Product> (*make)(const PluginSettings&);
};

/// Registers every row of a built-in table, in order.
template <typename Product, std::size_t N>
void RegisterTable(NamedRegistry<Product>& registry, const BuiltinEntry<Product> (&table)[N])
{
    for (const auto& e : table)
        registry.Register(e.name, e.description, e.make);
}

} // namespace grit
