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
