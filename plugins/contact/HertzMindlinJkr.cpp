#include "contact/HertzMindlinJkr.h"

#include "granular/ContactParts.h"

namespace grit
{

HertzMindlinJkrSettings HertzMindlinJkrSettings::Parse(const PluginSettings& s)
{
    s.Finish("hertz_mindlin_jkr");
    return {};
}

std::vector<std::string> HertzMindlinJkrModel::MaterialKeys() const
{
    return {"restitution", "static_friction", "rolling_friction", "surface_energy"};
}

Real HertzMindlinJkrModel::InteractionRange(const PairCoeffs& c, Real Rstar) const
{
    if (c.gamma <= 0) return 0.0;
    return -parts::Jkr(c.gamma, c.Estar, Rstar).deltaCrit;
}

void HertzMindlinJkrModel::Compute(const ContactBatch& batch) const
{
    // A local copy, as in hertz_mindlin: its pointers stay in registers across the output stores.
    const ContactBatch b = batch;
    for (std::size_t k = 0; k < b.count; ++k)
    {
        Real* hist = b.history + 4 * k;
        const Real delta = b.overlap[k];
        const PairCoeffs& c = b.pairs[b.pair[k]];
        const Real R = b.Rstar[k], m = b.mstar[k];
        Real a = 0, Fel = 0, load = 0;
        bool bonded = false;
        if (c.gamma > 0)
        {
            // A bond forms at touch and lasts until the a(delta) branch ends (Eq. 13). hist[3] holds
            // sqrt(a) of the step before (0: no bond), Newton's start for this step's root.
            Real s = 0;
            if (delta > 0)
            {
                // In compression s^3 > 2 c R*, well right of the fold (s^3 = c R* / 2): no clamp,
                // and the fold and break point are not needed.
                bonded = true;
                s = parts::Jkr::RootOfA(delta, c.jkrC, R, hist[3]);
            }
            else if (hist[3] != 0)
            {
                const parts::Jkr jkr(c.gamma, c.Estar, R);
                bonded = delta >= jkr.deltaCrit;
                if (bonded)
                    s = std::max(parts::Jkr::RootOfA(delta, c.jkrC, R, hist[3]), std::sqrt(jkr.aCrit));
            }
            if (bonded)
            {
                a = s * s;
                Fel = parts::Jkr::ForceFromRoot(s, c.jkrPull, c.Estar, R);
                load = parts::Jkr::RepulsivePart(a, c.Estar, R);
                hist[3] = s;
            }
        }
        else if (delta > 0)
        {
            bonded = true;
            a = parts::HertzContactRadius(R, delta);
            Fel = parts::HertzForce(c.Estar, R, delta);
            load = Fel;
        }
        if (!bonded)
        {
            hist[0] = hist[1] = hist[2] = hist[3] = 0;
            b.force[k].setZero();
            b.rollingLoad[k] = 0;
            b.touching[k] = 0;
            continue;
        }
        if (c.gamma <= 0) hist[3] = 1;
        const Vec3& n = b.normal[k];
        const Vec3& v = b.relativeVelocity[k];
        const Real vn = n.dot(v);
        // Eqs. 4 and 10 with S_n = 2 E* a, S_t = 8 G* a: both dampers scale with sqrt(a m*).
        const Real am = std::sqrt(a * m);
        const Real Fn = Fel - c.dampN * am * vn;
        const Vec3 vt = v - vn * n;
        const Real St = parts::TangentialStiffness(c.Gstar, a);
        const Real ct = c.dampT * am;
        const Vec3 Ft = parts::MindlinTangential(hist, n, vt, b.dt, St, ct, c.mus, load);
        b.force[k] = Fn * n + Ft;
        b.rollingLoad[k] = parts::RollingLoad(c.mur, load);
        b.touching[k] = 1;
    }
}

} // namespace grit
