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

void HertzMindlinJkrModel::Compute(const ContactBatch& b) const
{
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
            // A bond forms at touch and lasts until the a(delta) branch ends (Eq. 13).
            const parts::Jkr jkr(c.gamma, c.Estar, R);
            bonded = delta > 0 || (hist[3] != 0 && delta >= jkr.deltaCrit);
            if (bonded)
            {
                a = jkr.ContactRadius(delta, R);
                Fel = parts::Jkr::Force(a, c.gamma, c.Estar, R);
                load = parts::Jkr::RepulsivePart(a, c.Estar, R);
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
        hist[3] = 1;
        const Vec3& n = b.normal[k];
        const Vec3& v = b.relativeVelocity[k];
        const Real vn = n.dot(v);
        const Real cn = parts::DampingCoefficient(c.beta, parts::NormalStiffness(c.Estar, a), m);
        const Real Fn = Fel - cn * vn;
        const Vec3 vt = v - vn * n;
        const Real St = parts::TangentialStiffness(c.Gstar, a);
        const Real ct = parts::DampingCoefficient(c.beta, St, m);
        const Vec3 Ft = parts::MindlinTangential(hist, n, vt, b.dt, St, ct, c.mus, load);
        b.force[k] = Fn * n + Ft;
        b.rollingLoad[k] = parts::RollingLoad(c.mur, load);
        b.touching[k] = 1;
    }
}

} // namespace grit
