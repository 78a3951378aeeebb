// Registry of contact models by name: built-ins come from one checked-in table (plugins/), external
// ones from shared libraries with a versioned extern "C" entry point.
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

/// ABI version an external plugin library must report; bump on any change to ContactModel or
/// ContactBatch layout. 2: ContactBatch::springVelocity.
constexpr int kPluginAbiVersion = 2;

using ContactModelFactory = NamedRegistry<ContactModel>::Factory;

class ContactModelRegistry : public NamedRegistry<ContactModel>
{
public:
    ContactModelRegistry() : NamedRegistry<ContactModel>("contact model") {}
    /// Loads a shared library exporting `extern "C" int grit_register_plugins(int abi,
    /// grit::ContactModelRegistry*)` which must return 0 after checking `abi == kPluginAbiVersion`.
    void LoadLibrary(const std::string& path);
};

} // namespace grit
