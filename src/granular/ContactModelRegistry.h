// Registry of contact models by name: built-ins come from one checked-in table (plugins/), external
// ones from shared libraries with the versioned C entry of include/grit/Plugin.h.
#pragma once

#include "granular/ContactModel.h"
#include "granular/NamedRegistry.h"
#include "granular/PluginSettings.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace grit
{

using ContactModelFactory = NamedRegistry<ContactModel>::Factory;

class ContactModelRegistry : public NamedRegistry<ContactModel>
{
public:
    ContactModelRegistry() : NamedRegistry<ContactModel>("contact model") {}
    /// Loads a shared library exporting `int grit_plugin_entry(const grit_plugin_host*)`
    /// (include/grit/Plugin.h) and registers the contact models it registers. The library needs
    /// none of grit's symbols: everything it gets is in the host table.
    void LoadLibrary(const std::string& path);
};

} // namespace grit
