// A frictionless, e = 1 gas of spheres in a fully periodic box conserves energy and momentum.
#include "Helpers.h"
#include "granular/BedFill.h"
#include "granular/ContactParts.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
// Elastic energy stored in Hertz contacts, U = (8/15) E* sqrt(R*) delta^(5/2) (J).
Real ContactEnergy(const GranularWorld& w, Real Estar)
{
    const auto& P = w.Particles();
    const auto& C = w.PairContacts();
    Real u = 0;
    for (std::size_t k = 0; k < C.Size(); ++k)
    {
        const std::uint32_t i = KeyFirst(C.key[k]), j = KeySecond(C.key[k]);
        const Vec3 d = w.Settings().domain.MinImage(P.spherePosition[i] - P.spherePosition[j]);
        const Real delta = P.sphereRadius[i] + P.sphereRadius[j] - d.norm();
        const Real Rstar = P.sphereRadius[i] * P.sphereRadius[j] / (P.sphereRadius[i] + P.sphereRadius[j]);
        if (delta > 0) u += 8.0 / 15.0 * Estar * std::sqrt(Rstar) * std::pow(delta, 2.5);
    }
    return u;
}
} // namespace

TEST_CASE("Periodic elastic gas: energy within 0.1 % over 1e4 steps, momentum to round-off", "[conservation]")
{
    const Real fraction = GENERATE(0.05, 0.1);
    Domain dom;
    dom.periodic[0] = dom.periodic[1] = dom.periodic[2] = true;
    dom.lo = Vec3::Zero();
    dom.hi = Vec3(0.1, 0.1, 0.1);
    Scene s = MakeScene(0.004, Vec3::Zero(), dom);
    auto& w = *s.world;
    const Real E = 1e7, nu = 0.25;
    const MaterialId m = w.Materials().Add(Elastic("m", E, nu, 2500));
    w.Materials().SetPair(m, m, Pair(1.0, 0.0));
    LatticeFill f;
    f.lo = dom.lo;
    f.hi = dom.hi;
    f.count = 600;
    f.templateId = s.sphere;
    f.material = m;
    f.scale = ScaleDistribution::Normal(0.1, 0.8, 1.2);
    f.velocity = 1.0;
    f.seed = 7;
    FillLattice(w, f);
    w.SetContactModel(HertzMindlin());
    // The Rayleigh step is for quasi-static beds; 1 m/s impacts are shorter, so take a fraction of it.
    w.SetTimeStepFraction(fraction);
    const Real Estar = E / (2 * (1 - nu * nu));
    w.Step(1);
    const Real E0 = w.KineticEnergy() + ContactEnergy(w, Estar);
    const Vec3 p0 = w.Momentum();
    Real worst = 0;
    std::size_t collisions = 0;
    for (int k = 0; k < 10000; ++k)
    {
        w.Step();
        collisions += w.TouchingPairCount();
        if (k % 50 == 0)
            worst = std::max(worst, std::abs(w.KineticEnergy() + ContactEnergy(w, Estar) - E0) / E0);
    }
    INFO("dt fraction " << fraction << ", contact-steps " << collisions);
    CHECK(collisions > 1000);
    CHECK(worst < 1e-3);
    const Real pScale = E0 > 0 ? std::sqrt(2 * E0 * w.Particles().mass[0] * 600) : 1;
    CHECK((w.Momentum() - p0).norm() < 1e-12 * pScale);
}
