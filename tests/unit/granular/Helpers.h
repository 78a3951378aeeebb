// Small builders shared by the granular tests.
#pragma once

#include "BuiltinPlugins.h"
#include "contact/HertzMindlin.h"
#include "granular/World.h"

#include <cmath>
#include <memory>

namespace grit::test
{

/// Material with Young's modulus E (Pa), Poisson nu, density rho (kg/m^3).
inline MaterialProps Elastic(const std::string& name, Real E, Real nu, Real rho)
{
    MaterialProps m;
    m.name = name;
    m.youngsModulus = E;
    m.poissonRatio = nu;
    m.density = rho;
    return m;
}

inline MaterialProps Rigid(const std::string& name)
{
    MaterialProps m;
    m.name = name;
    m.rigid = true;
    return m;
}

inline PairProps Pair(Real e, Real mus = 0, Real mur = 0, Real gamma = 0)
{
    return {e, mus, mur, gamma};
}

/// World with no gravity (unless given), one sphere template of radius r (m).
struct Scene
{
    std::unique_ptr<GranularWorld> world;
    TemplateId sphere = 0;
};

inline Scene MakeScene(Real r, const Vec3& gravity = Vec3::Zero(), const Domain& domain = {})
{
    WorldSettings ws;
    ws.gravity = gravity;
    ws.domain = domain;
    Scene s;
    s.world = std::make_unique<GranularWorld>(ws);
    s.sphere = s.world->AddTemplate(ClumpTemplate("sphere", {{Vec3::Zero(), r}}));
    return s;
}

inline std::unique_ptr<ContactModel> HertzMindlin(TensionPolicy p = TensionPolicy::Allow)
{
    HertzMindlinSettings s;
    s.tension = p;
    return std::make_unique<HertzMindlinModel>(s);
}

/// What one model call gave one contact.
struct OneContact
{
    Vec3 force = Vec3::Zero(); ///< on side i, N
    Real rollingLoad = 0;      ///< mu_r F_load, N
    bool touching = false;
};

/// Runs `model` on a single contact with pair coefficients `c`: overlap delta (m), unit normal n,
/// relative velocity v (m/s), R* (m), m* (kg), time step dt (s); `hist` holds the model's
/// HistorySize() values and is updated in place. `vs` is the mid-step relative velocity the spring
/// advances with (m/s; null: v).
inline OneContact ComputeOne(const ContactModel& model, const PairCoeffs& c, Real delta, const Vec3& n,
                             const Vec3& v, Real Rstar, Real mstar, Real dt, Real* hist,
                             const Vec3* vs = nullptr)
{
    const std::uint32_t pair = 0;
    std::uint8_t touching = 0;
    OneContact out;
    ContactBatch b;
    b.count = 1;
    b.dt = dt;
    b.overlap = &delta;
    b.normal = &n;
    b.relativeVelocity = &v;
    b.springVelocity = vs;
    b.Rstar = &Rstar;
    b.mstar = &mstar;
    b.pair = &pair;
    b.pairs = &c;
    b.history = hist;
    b.force = &out.force;
    b.rollingLoad = &out.rollingLoad;
    b.touching = &touching;
    model.Compute(b);
    out.touching = touching != 0;
    return out;
}

/// Hertz answers for an undamped head-on impact (verification-benchmarks.md).
struct HertzAnswer
{
    Real deltaMax, forceMax, duration;
};
inline HertzAnswer Hertz(Real Estar, Real Rstar, Real mstar, Real v)
{
    HertzAnswer h;
    h.deltaMax = std::pow(15.0 * mstar * v * v / (16.0 * Estar * std::sqrt(Rstar)), 0.4);
    h.forceMax = 4.0 / 3.0 * Estar * std::sqrt(Rstar) * std::pow(h.deltaMax, 1.5);
    h.duration = 2.9432 * h.deltaMax / v;
    return h;
}

} // namespace grit::test
