#include "contact/HertzMindlin.h"

#include "granular/ContactParts.h"

#include <cmath>

namespace grit
{

HertzMindlinSettings HertzMindlinSettings::Parse(const PluginSettings& s)
{
    HertzMindlinSettings out;
    out.tension = s.GetChoice("normal_tension", {"allow", "clip"}, "allow") == "clip" ? TensionPolicy::Clip
                                                                                      : TensionPolicy::Allow;
    s.Finish("hertz_mindlin");
    return out;
}

std::vector<std::string> HertzMindlinModel::MaterialKeys() const
{
    return {"restitution", "static_friction", "rolling_friction"};
}

void HertzMindlinModel::Compute(const ContactBatch& batch) const
{
    // A local copy: the stores through its output pointers cannot alias it, so its pointers stay in
    // registers instead of being reloaded for every contact.
    const ContactBatch b = batch;
    const bool clip = mSettings.tension == TensionPolicy::Clip;
    const Vec3* vs = b.springVelocity ? b.springVelocity : b.relativeVelocity;
    for (std::size_t k = 0; k < b.count; ++k)
    {
        Real* hist = b.history + 3 * k;
        const Real delta = b.overlap[k];
        if (delta <= 0)
        {
            // Out of touch: the tangential spring is released.
            hist[0] = hist[1] = hist[2] = 0;
            b.force[k].setZero();
            b.rollingLoad[k] = 0;
            b.touching[k] = 0;
            continue;
        }
        const PairCoeffs& c = b.pairs[b.pair[k]];
        const Real a = parts::HertzContactRadius(b.Rstar[k], delta);
        // Eq. 1's elastic force is the paper's F_n: it also limits friction and rolling.
        const Real Fel = parts::HertzForce(c.Estar, a, delta);
        const parts::ContactForce f = parts::MindlinContact(
            c, a, Fel, Fel, clip, b.normal[k], b.relativeVelocity[k], vs[k], b.mstar[k], b.dt, hist);
        b.force[k] = f.force;
        b.rollingLoad[k] = f.rollingLoad;
        b.touching[k] = 1;
    }
}

} // namespace grit
