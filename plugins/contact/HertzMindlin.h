// Hertz-Mindlin (no slip) contact law with viscoelastic damping and EDEM "standard" rolling
// friction: paper Eqs. 1-11, composed from granular/ContactParts.h.
#pragma once

#include "granular/ContactModel.h"
#include "granular/PluginSettings.h"

namespace grit
{

/// What happens when the damped normal force turns negative before the overlap ends.
enum class TensionPolicy
{
    Allow, ///< keep the (slightly attractive) total force: rebound equals the nominal e exactly
    Clip   ///< clip the total normal force at zero: rebound is higher than the nominal e
};

/// Settings of hertz_mindlin. Keys: `normal_tension` = allow (default) | clip.
struct HertzMindlinSettings
{
    TensionPolicy tension = TensionPolicy::Allow;

    static HertzMindlinSettings Parse(const PluginSettings& s);
};

class HertzMindlinModel : public ContactModel
{
public:
    explicit HertzMindlinModel(HertzMindlinSettings s = {}) : mSettings(s) {}
    std::string Name() const override { return "hertz_mindlin"; }
    std::vector<std::string> MaterialKeys() const override;
    int HistorySize() const override { return 3; } // tangential displacement, m
    Real InteractionRange(const PairCoeffs&, Real) const override { return 0.0; }
    void Compute(const ContactBatch& batch) const override;
    const HertzMindlinSettings& Settings() const { return mSettings; }

private:
    HertzMindlinSettings mSettings;
};

} // namespace grit
