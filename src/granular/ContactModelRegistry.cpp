#include "granular/ContactModelRegistry.h"

#include "core/Error.h"
#include "grit/Plugin.h"

#include <cstddef>
#include <dlfcn.h>
#include <type_traits>

namespace grit
{
namespace
{

// The C batch and pair structs are views of the engine's own arrays, not copies: the layouts must
// agree field for field (a change here is a change of GRIT_PLUGIN_ABI).
static_assert(sizeof(Vec3) == 3 * sizeof(double) && alignof(Vec3) <= alignof(double));
static_assert(std::is_standard_layout_v<PairCoeffs> && sizeof(PairCoeffs) == sizeof(grit_pair_coeffs));
static_assert(offsetof(PairCoeffs, Estar) == offsetof(grit_pair_coeffs, e_star) &&
              offsetof(PairCoeffs, Gstar) == offsetof(grit_pair_coeffs, g_star) &&
              offsetof(PairCoeffs, beta) == offsetof(grit_pair_coeffs, beta) &&
              offsetof(PairCoeffs, dampN) == offsetof(grit_pair_coeffs, damp_n) &&
              offsetof(PairCoeffs, dampT) == offsetof(grit_pair_coeffs, damp_t) &&
              offsetof(PairCoeffs, mus) == offsetof(grit_pair_coeffs, mu_s) &&
              offsetof(PairCoeffs, mur) == offsetof(grit_pair_coeffs, mu_r) &&
              offsetof(PairCoeffs, gamma) == offsetof(grit_pair_coeffs, gamma) &&
              offsetof(PairCoeffs, jkrC) == offsetof(grit_pair_coeffs, jkr_c) &&
              offsetof(PairCoeffs, jkrPull) == offsetof(grit_pair_coeffs, jkr_pull) &&
              offsetof(PairCoeffs, props) + offsetof(PairProps, restitution) ==
                  offsetof(grit_pair_coeffs, restitution) &&
              offsetof(PairCoeffs, props) + offsetof(PairProps, surfaceEnergy) ==
                  offsetof(grit_pair_coeffs, surface_energy));

/// What a plugin's create() sees as its grit_settings: the settings and the first error it met.
struct SettingsCall
{
    const PluginSettings* settings;
    std::string error;
};

int GetReal(const grit_settings* s, const char* key, double* value)
{
    auto* call = reinterpret_cast<SettingsCall*>(const_cast<grit_settings*>(s));
    if (!call->settings->Has(key)) return 0;
    try
    {
        *value = call->settings->GetReal(key, 0);
        return 1;
    }
    catch (const std::exception& e)
    {
        if (call->error.empty()) call->error = e.what();
        return -1;
    }
}

void RecordFailure(const grit_settings* s, const char* message)
{
    auto* call = reinterpret_cast<SettingsCall*>(const_cast<grit_settings*>(s));
    if (call->error.empty()) call->error = message ? message : "failed";
}

int RegisterModel(void* registry, const grit_contact_model_type* type);

const grit_plugin_host kHost = {GRIT_PLUGIN_ABI, nullptr, RegisterModel, GetReal, RecordFailure};

/// A contact model from a plugin library, behind the engine's ContactModel interface.
class LibraryModel : public ContactModel
{
public:
    LibraryModel(const grit_contact_model_type& type, void* model)
        : mType(type), mModel(model), mHistory(type.history_size(model))
    {
    }
    ~LibraryModel() override { mType.destroy(mModel); }
    std::string Name() const override { return mType.name; }
    std::vector<std::string> MaterialKeys() const override { return {}; }
    int HistorySize() const override { return mHistory; }
    Real InteractionRange(const PairCoeffs& c, Real Rstar) const override
    {
        return mType.interaction_range(mModel, reinterpret_cast<const grit_pair_coeffs*>(&c), Rstar);
    }
    void Compute(const ContactBatch& b) const override
    {
        const auto v = [](const Vec3* p) { return reinterpret_cast<const double*>(p); };
        const grit_contact_batch c = {b.count,
                                      b.dt,
                                      b.overlap,
                                      v(b.normal),
                                      v(b.relativeVelocity),
                                      v(b.springVelocity ? b.springVelocity : b.relativeVelocity),
                                      b.Rstar,
                                      b.mstar,
                                      b.pair,
                                      reinterpret_cast<const grit_pair_coeffs*>(b.pairs),
                                      b.history,
                                      reinterpret_cast<double*>(b.force),
                                      b.rollingLoad,
                                      b.touching};
        mType.compute(mModel, &c);
    }

private:
    grit_contact_model_type mType;
    void* mModel;
    int mHistory;
};

int RegisterModel(void* registry, const grit_contact_model_type* type)
{
    auto& r = *static_cast<ContactModelRegistry*>(registry);
    if (!type || !type->name || !type->create || !type->destroy || !type->history_size ||
        !type->interaction_range || !type->compute)
        return 1;
    const grit_contact_model_type t = *type;
    try
    {
        r.Register(t.name, t.description ? t.description : "",
                   [t](const PluginSettings& settings) -> std::unique_ptr<ContactModel>
                   {
                       SettingsCall call{&settings, {}};
                       void* model = t.create(&kHost, reinterpret_cast<const grit_settings*>(&call));
                       if (!model || !call.error.empty())
                       {
                           if (model) t.destroy(model);
                           Fail(t.name, ": ",
                                call.error.empty() ? "the plugin could not create it" : call.error);
                       }
                       auto m = std::make_unique<LibraryModel>(t, model);
                       settings.Finish(t.name);
                       Require(m->HistorySize() >= 0, t.name, ": history size ", m->HistorySize(), " < 0");
                       return m;
                   });
    }
    catch (const std::exception&)
    {
        return 2; // a name registered twice
    }
    return 0;
}

} // namespace

void ContactModelRegistry::LoadLibrary(const std::string& path)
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
    grit_plugin_host host = kHost;
    host.registry = this;
    const std::size_t before = Names().size();
    const int rc = entry(&host);
    Require(rc == 0, "plugin library '", path, "': its grit_plugin_entry failed (returned ", rc,
            "; this grit has plugin ABI ", GRIT_PLUGIN_ABI, ", a model name may be taken)");
    Require(Names().size() > before, "plugin library '", path, "': registered no contact model");
    // The handle stays open: the registered factories live in the library.
}

} // namespace grit
