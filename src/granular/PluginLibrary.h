// Loading a plugin library (include/grit/Plugin.h): dlopen, the versioned C entry, and the host
// table through which it registers contact models, wheel drivers and joint drivers.
#pragma once

#include "granular/NamedRegistry.h"
#include "granular/PluginSettings.h"
#include "grit/Plugin.h"

#include <memory>
#include <string>

namespace grit
{

/// Where a library's registrations go. A kind left null is ignored: a library loaded for its
/// contact model may also carry drivers, and the other way round.
struct PluginTargets
{
    void* contactModels = nullptr;
    int (*registerContactModel)(void*, const grit_contact_model_type*) = nullptr;
    void* wheelDrivers = nullptr;
    int (*registerWheelDriver)(void*, const grit_wheel_driver_type*) = nullptr;
    void* jointDrivers = nullptr;
    int (*registerJointDriver)(void*, const grit_joint_driver_type*) = nullptr;
};

/// Loads `path` and runs its grit_plugin_entry with a host table pointing at `targets`. Throws a
/// GritError naming the file: not loadable, no entry (or the former C++ entry), a refused ABI, a
/// failed registration, nothing registered at all. The library stays loaded.
void LoadPluginLibrary(const std::string& path, const PluginTargets& targets);

/// Runs a plugin's create(host, settings) as the plugin ABI promises: its settings read through
/// the host table, a failure it reports (or a null result) thrown as a GritError naming `name`, and
/// every given setting it never asked for refused (PluginSettings::Finish).
void* CreatePluginObject(void* (*create)(const grit_plugin_host*, const grit_settings*),
                         void (*destroy)(void*), const PluginSettings& settings, const char* name);

/// Registers a library's model or driver type `t` in `registry`, built as `Adapter(t, object)` over
/// what its create() returns (CreatePluginObject). Returns the plugin ABI's codes: 0 done, 2 the
/// name is taken.
template <typename Product, typename Adapter, typename Type>
int RegisterLibraryType(NamedRegistry<Product>& registry, const Type& t)
{
    if (registry.Has(t.name)) return 2;
    registry.Register(
        t.name, t.description ? t.description : "",
        [t](const PluginSettings& s) -> std::unique_ptr<Product>
        { return std::make_unique<Adapter>(t, CreatePluginObject(t.create, t.destroy, s, t.name)); });
    return 0;
}

} // namespace grit
