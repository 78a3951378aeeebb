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

/// Hertz-Mindlin with JKR cohesion as EDEM documents it (Altair EDEM, "Hertz-Mindlin with JKR"):
/// the normal force follows one curve, Eq. 12 on the stable branch of Eq. 13, on loading and
/// unloading alike, from EDEM's delta_c < 0 (a gap, where attraction starts on approach and ends on
/// retreat) on; no force below delta_c. Damping (Eqs. 4-7) and the tangential spring (Eqs. 8-10) are
/// Hertz-Mindlin's, at the Hertz radius sqrt(R* delta), so they act only in overlap. The Coulomb and
/// rolling limits use the repulsive part 4 E* a^3 / (3 R*) of Eq. 12. At gamma = 0 the forces are
/// hertz_mindlin's, bit for bit. History: tangential displacement (3, m) and sqrt(a) of the last step
/// (1, m^(1/2), 0 when out of range), where the next step's Newton solve starts.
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
