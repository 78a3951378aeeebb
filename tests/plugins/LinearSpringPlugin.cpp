// An external contact-model plugin used by the tests: a linear spring F = k delta (no damping,
// no friction), k from the plugin settings. Built as a shared library and loaded with dlopen.
#include "granular/ContactModelRegistry.h"

#include <memory>

namespace
{
class LinearSpring : public grit::ContactModel
{
public:
    explicit LinearSpring(grit::Real k) : mK(k) {}
    std::string Name() const override { return "test_linear_spring"; }
    std::vector<std::string> MaterialKeys() const override { return {}; }
    int HistorySize() const override { return 0; }
    grit::Real InteractionRange(const grit::PairCoeffs&, grit::Real) const override { return 0; }
    void Compute(const grit::ContactBatch& b) const override
    {
        for (std::size_t k = 0; k < b.count; ++k)
        {
            const bool on = b.overlap[k] > 0;
            b.force[k] = on ? grit::Vec3(mK * b.overlap[k] * b.normal[k]) : grit::Vec3::Zero();
            b.rollingLoad[k] = 0;
            b.touching[k] = on;
        }
    }

private:
    grit::Real mK;
};
} // namespace

extern "C" int grit_register_plugins(int abi, grit::ContactModelRegistry* registry)
{
    if (abi != grit::kPluginAbiVersion) return 1;
    registry->Register("test_linear_spring", "linear spring, key stiffness (N/m)",
                       [](const grit::PluginSettings& s) -> std::unique_ptr<grit::ContactModel>
                       {
                           const grit::Real k = s.GetReal("stiffness", 1e5);
                           s.Finish("test_linear_spring");
                           return std::make_unique<LinearSpring>(k);
                       });
    return 0;
}
