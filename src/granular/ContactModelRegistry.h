// Registry of contact models by name: built-ins come from one checked-in table (plugins/), external
// ones from shared libraries with a versioned extern "C" entry point.
#pragma once

#include "granular/ContactModel.h"
#include "granular/PluginSettings.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace grit
{

/// ABI version an external plugin library must report; bump on any change to ContactModel or
/// ContactBatch layout.
constexpr int kPluginAbiVersion = 1;

using ContactModelFactory = std::function<std::unique_ptr<ContactModel>(const PluginSettings&)>;

class ContactModelRegistry
{
public:
    /// Adds a model; a second model of the same name is an error.
    void Register(const std::string& name, const std::string& description, ContactModelFactory factory);
    /// Builds model `name` from `settings`; an unknown name lists the known ones.
    std::unique_ptr<ContactModel> Create(const std::string& name, const PluginSettings& settings) const;
    bool Has(const std::string& name) const;
    std::vector<std::string> Names() const;
    /// Loads a shared library exporting `extern "C" int grit_register_plugins(int abi,
    /// grit::ContactModelRegistry*)` which must return 0 after checking `abi == kPluginAbiVersion`.
    void LoadLibrary(const std::string& path);

private:
    struct Entry
    {
        std::string name, description;
        ContactModelFactory factory;
    };
    std::vector<Entry> mEntries;
};

} // namespace grit
