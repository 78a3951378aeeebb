#include "granular/ContactModelRegistry.h"

#include "core/Error.h"
#include "granular/PluginLibrary.h"
#include "grit/Plugin.h"

#include <cstddef>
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

/// A contact model from a plugin library, behind the engine's ContactModel interface.
class LibraryModel : public ContactModel
{
public:
    LibraryModel(const grit_contact_model_type& type, void* model)
        : mType(type), mModel(model), mHistory(type.history_size(model))
    {
        if (mHistory < 0)
        {
            mType.destroy(mModel);
            Fail(mType.name, ": history size ", mHistory, " < 0");
        }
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
    return RegisterLibraryType<ContactModel, LibraryModel>(r, *type);
}

} // namespace

void ContactModelRegistry::LoadLibrary(const std::string& path)
{
    PluginTargets t;
    t.contactModels = this;
    t.registerContactModel = RegisterModel;
    LoadPluginLibrary(path, t);
}

} // namespace grit
