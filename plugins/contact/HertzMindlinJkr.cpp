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
    return -parts::Jkr(c.gamma, c.Estar, Rstar).deltaCut;
}

void HertzMindlinJkrModel::Compute(const ContactBatch& batch) const
{
    // A local copy, as in hertz_mindlin: its pointers stay in registers across the output stores.
    const ContactBatch b = batch;
    const Vec3* vs = b.springVelocity ? b.springVelocity : b.relativeVelocity;
    for (std::size_t k = 0; k < b.count; ++k)
    {
        Real* hist = b.history + 4 * k;
        const Real delta = b.overlap[k];
        const PairCoeffs& c = b.pairs[b.pair[k]];
        const Real R = b.Rstar[k];
        // The elastic normal force (N) and, in touch, what limits friction and rolling (N).
        Real Fel = 0, load = 0;
        bool acts = delta > 0;
        // The Hertz radius sqrt(R* delta) (m) of the damping and tangential stiffness, in overlap.
        const Real aHertz = acts ? parts::HertzContactRadius(R, delta) : 0.0;
        if (c.gamma <= 0)
        {
            // Hertz (Eq. 1) exactly as hertz_mindlin computes it.
            if (acts) Fel = load = parts::HertzForce(c.Estar, aHertz, delta);
        }
        else
        {
            // EDEM's JKR: one force curve on approach and retreat, the stable branch of Eq. 13 from
            // delta_c (a gap) on; zero below. hist[3] keeps sqrt(a) of the step before, Newton's start.
            // In compression s^3 > 2 c R*, well right of the fold: no clamp, no fold needed.
            Real s = 0;
            if (acts)
                s = parts::Jkr::RootOfA(delta, c.jkrC, R, hist[3]);
            else
            {
                const parts::Jkr jkr(c.gamma, c.Estar, R);
                acts = delta >= jkr.deltaCut;
                if (acts) s = std::max(parts::Jkr::RootOfA(delta, c.jkrC, R, hist[3]), std::sqrt(jkr.aFold));
            }
            if (acts)
            {
                Fel = parts::Jkr::ForceFromRoot(s, c.jkrPull, c.Estar, R);
                load = parts::Jkr::RepulsivePart(s * s, c.Estar, R);
                hist[3] = s;
            }
        }
        if (!acts)
        {
            hist[0] = hist[1] = hist[2] = hist[3] = 0;
            b.force[k].setZero();
            b.rollingLoad[k] = 0;
            b.touching[k] = 0;
            continue;
        }
        b.touching[k] = 1;
        if (delta <= 0)
        {
            // Attraction across a gap: with no overlap the Hertz-Mindlin parts (S_n = 2 E* a,
            // S_t = 8 G* a at a = sqrt(R* delta) = 0) vanish: no damping, tangential spring or rolling.
            hist[0] = hist[1] = hist[2] = 0;
            b.force[k] = Fel * b.normal[k];
            b.rollingLoad[k] = 0;
            continue;
        }
        // Damping and the tangential spring as Hertz-Mindlin's, at the Hertz radius sqrt(R* delta).
        const parts::ContactForce f = parts::MindlinContact(
            c, aHertz, Fel, load, false, b.normal[k], b.relativeVelocity[k], vs[k], b.mstar[k], b.dt, hist);
        b.force[k] = f.force;
        b.rollingLoad[k] = f.rollingLoad;
    }
}

} // namespace grit
