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
        const Vec3& n = b.normal[k];
        const Vec3& v = b.relativeVelocity[k];
        const Real R = b.Rstar[k], m = b.mstar[k];
        const Real a = parts::HertzContactRadius(R, delta);
        // Eqs. 4 and 10 with S_n = 2 E* a, S_t = 8 G* a: both dampers scale with sqrt(a m*).
        const Real am = std::sqrt(a * m);
        // Normal: Hertz (Eq. 1, F = 4/3 E* a delta) plus viscoelastic damping (Eqs. 4-7).
        const Real vn = n.dot(v);
        Real Fn = 4.0 / 3.0 * c.Estar * a * delta - c.dampN * am * vn;
        if (clip && Fn < 0) Fn = 0;
        // Tangential: Mindlin spring with history (Eqs. 8-9), damping (Eq. 10), Coulomb limit.
        const Vec3 vt = v - vn * n;
        const Real St = parts::TangentialStiffness(c.Gstar, a);
        const Real ct = c.dampT * am;
        const Vec3 Ft = parts::MindlinTangential(hist, n, vt, b.dt, St, ct, c.mus, Fn);
        b.force[k] = Fn * n + Ft;
        b.rollingLoad[k] = parts::RollingLoad(c.mur, Fn);
        b.touching[k] = 1;
    }
}

} // namespace grit
