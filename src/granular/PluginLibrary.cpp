#include "granular/PluginLibrary.h"

#include "core/Error.h"

#include <dlfcn.h>

namespace grit
{
namespace
{

/// What a plugin's create() sees as its grit_settings: the settings and the first error it met.
struct SettingsCall
{
    const PluginSettings* settings;
    std::string error;
};

SettingsCall& Call(const grit_settings* s)
{
    return *reinterpret_cast<SettingsCall*>(const_cast<grit_settings*>(s));
}

int GetReal(const grit_settings* s, const char* key, double* value)
{
    SettingsCall& call = Call(s);
    if (!call.settings->Has(key)) return 0;
    try
    {
        *value = call.settings->GetReal(key, 0);
        return 1;
    }
    catch (const std::exception& e)
    {
        if (call.error.empty()) call.error = e.what();
        return -1;
    }
}

void RecordFailure(const grit_settings* s, const char* message)
{
    SettingsCall& call = Call(s);
    if (call.error.empty()) call.error = message ? message : "failed";
}

// A kind the host does not load the library for: accepted and ignored.
int IgnoreContactModel(void*, const grit_contact_model_type*)
{
    return 0;
}
int IgnoreWheelDriver(void*, const grit_wheel_driver_type*)
{
    return 0;
}
int IgnoreJointDriver(void*, const grit_joint_driver_type*)
{
    return 0;
}

/// The host table a plugin's create() gets (it reads settings through it; registering then is
/// not expected and is ignored).
const grit_plugin_host kCreateHost = {GRIT_PLUGIN_ABI,   nullptr,       IgnoreContactModel,
                                      GetReal,           RecordFailure, nullptr,
                                      IgnoreWheelDriver, nullptr,       IgnoreJointDriver};

// Counts what a library registers, and forwards it to the real target.
struct Counting
{
    PluginTargets targets;
    int registered = 0;
};

template <typename Type>
int Forward(void* counting, const Type* type, int (*PluginTargets::*fn)(void*, const Type*),
            void* PluginTargets::*registry)
{
    auto& c = *static_cast<Counting*>(counting);
    if (!(c.targets.*fn)) return 0;
    const int rc = (c.targets.*fn)(c.targets.*registry, type);
    if (rc == 0) ++c.registered;
    return rc;
}

} // namespace

void* CreatePluginObject(void* (*create)(const grit_plugin_host*, const grit_settings*),
                         void (*destroy)(void*), const PluginSettings& settings, const char* name)
{
    SettingsCall call{&settings, {}};
    void* object = create(&kCreateHost, reinterpret_cast<const grit_settings*>(&call));
    if (!object || !call.error.empty())
    {
        if (object) destroy(object);
        Fail(name, ": ", call.error.empty() ? "the plugin could not create it" : call.error);
    }
    try
    {
        settings.Finish(name);
    }
    catch (...)
    {
        destroy(object);
        throw;
    }
    return object;
}

void LoadPluginLibrary(const std::string& path, const PluginTargets& targets)
{
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    Require(handle != nullptr, "plugin library '", path, "': cannot load (", dlerror(), ")");
    using Entry = int (*)(const grit_plugin_host*);
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "grit_plugin_entry"));
    if (!entry)
    {
        Require(dlsym(handle, "grit_register_plugins") == nullptr, "plugin library '", path,
                "': exports the C++ entry grit_register_plugins, which grit no longer loads; export "
                "int grit_plugin_entry(const grit_plugin_host*) from include/grit/Plugin.h and rebuild");
        Fail("plugin library '", path, "': no extern \"C\" symbol grit_plugin_entry (include/grit/Plugin.h)");
    }
    Counting counting{targets, 0};
    grit_plugin_host host = kCreateHost;
    host.registry = host.wheel_drivers = host.joint_drivers = &counting;
    host.register_contact_model = [](void* c, const grit_contact_model_type* t)
    {
        return Forward<grit_contact_model_type>(c, t, &PluginTargets::registerContactModel,
                                                &PluginTargets::contactModels);
    };
    host.register_wheel_driver = [](void* c, const grit_wheel_driver_type* t)
    {
        return Forward<grit_wheel_driver_type>(c, t, &PluginTargets::registerWheelDriver,
                                               &PluginTargets::wheelDrivers);
    };
    host.register_joint_driver = [](void* c, const grit_joint_driver_type* t)
    {
        return Forward<grit_joint_driver_type>(c, t, &PluginTargets::registerJointDriver,
                                               &PluginTargets::jointDrivers);
    };
    const int rc = entry(&host);
    Require(rc == 0, "plugin library '", path, "': its grit_plugin_entry failed (returned ", rc,
            "; this grit has plugin ABI ", GRIT_PLUGIN_ABI, ", a name may be taken)");
    Require(counting.registered > 0, "plugin library '", path,
            "': registered nothing this scene loads it for");
    // The handle stays open: the registered factories live in the library.
}

} // namespace grit
