#include "granular/ContactModelRegistry.h"

#include "core/Error.h"

#include <dlfcn.h>

namespace grit
{

void ContactModelRegistry::Register(const std::string& name, const std::string& description,
                                    ContactModelFactory factory)
{
    Require(!Has(name), "contact model '", name, "' registered twice");
    mEntries.push_back({name, description, std::move(factory)});
}

bool ContactModelRegistry::Has(const std::string& name) const
{
    for (const auto& e : mEntries)
        if (e.name == name) return true;
    return false;
}

std::vector<std::string> ContactModelRegistry::Names() const
{
    std::vector<std::string> names;
    for (const auto& e : mEntries)
        names.push_back(e.name);
    return names;
}

std::unique_ptr<ContactModel> ContactModelRegistry::Create(const std::string& name,
                                                           const PluginSettings& settings) const
{
    for (const auto& e : mEntries)
        if (e.name == name) return e.factory(settings);
    std::string known;
    for (const auto& e : mEntries)
        known += (known.empty() ? "" : ", ") + e.name;
    Fail("unknown contact model '", name, "'; known models: ", known);
}

void ContactModelRegistry::LoadLibrary(const std::string& path)
{
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    Require(handle != nullptr, "plugin library '", path, "': cannot load (", dlerror(), ")");
    using Entry = int (*)(int, ContactModelRegistry*);
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "grit_register_plugins"));
    Require(entry != nullptr, "plugin library '", path, "': no extern \"C\" symbol grit_register_plugins");
    const int rc = entry(kPluginAbiVersion, this);
    Require(rc == 0, "plugin library '", path, "': refused ABI version ", kPluginAbiVersion, " (returned ",
            rc, ")");
    // The handle stays open: the registered factories live in the library.
}

} // namespace grit
