#include "granular/ContactModelRegistry.h"

#include "core/Error.h"

#include <dlfcn.h>

namespace grit
{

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
