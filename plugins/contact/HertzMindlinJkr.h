// Hertz-Mindlin with JKR cohesion: paper Eqs. 12-13 for the normal force, with the damping,
// Mindlin tangential and rolling parts of hertz_mindlin, composed from granular/ContactParts.h.
#pragma once

#include "granular/ContactModel.h"
#include "granular/PluginSettings.h"

namespace grit
{

/// Settings of hertz_mindlin_jkr. It has no keys today; unknown keys are rejected.
struct HertzMindlinJkrSettings
{
    static HertzMindlinJkrSettings Parse(const PluginSettings& s);
};

/// JKR contacts form at geometric touch (delta = 0) and persist while separating until
/// delta = deltaCrit < 0, where the stable a(delta) branch of Eq. 13 ends. The Coulomb and rolling
/// limits use the repulsive part 4 E* a^3 / (3 R*) of Eq. 12, and the stiffnesses of Eqs. 7 and 9 are
/// evaluated with the JKR contact radius a. History: tangential displacement (3, m) and the bond
/// (1): sqrt(a) of the last step (m^(1/2)) for a cohesive pair, where it starts the next step's
/// Newton solve, 1 for a touching pair without cohesion, 0 for no bond.
class HertzMindlinJkrModel : public ContactModel
{
public:
    explicit HertzMindlinJkrModel(HertzMindlinJkrSettings s = {}) : mSettings(s) {}
    std::string Name() const override { return "hertz_mindlin_jkr"; }
    std::vector<std::string> MaterialKeys() const override;
    int HistorySize() const override { return 4; }
    Real InteractionRange(const PairCoeffs& c, Real Rstar) const override;
    void Compute(const ContactBatch& batch) const override;

private:
    HertzMindlinJkrSettings mSettings;
};

} // namespace grit
