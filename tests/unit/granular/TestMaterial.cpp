// Materials: equivalent moduli (Eq. 3), damping ratio (Eq. 6), Rayleigh step, and clear errors.
#include "Helpers.h"
#include "granular/Gemm.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("Pair coefficients follow Eqs. 3 and 6", "[material]")
{
    MaterialTable t;
    const MaterialId a = t.Add(Elastic("a", 7e10, 0.3, 2700));
    const MaterialId b = t.Add(Elastic("b", 2e11, 0.25, 7800));
    const MaterialId w = t.Add(Rigid("w"));
    t.SetPair(a, b, Pair(0.5, 0.3));
    t.SetPair(a, w, Pair(0.5, 0.3));
    CHECK(t.Pair(a, b).Estar == Approx(1.0 / ((1 - 0.09) / 7e10 + (1 - 0.0625) / 2e11)));
    CHECK(t.Pair(b, a).Estar == t.Pair(a, b).Estar);
    CHECK(t.Pair(a, w).Estar == Approx(7e10 / (1 - 0.09)));
    CHECK(t.Pair(a, w).Gstar == Approx(7e10 / (2 * 1.3) / 1.7));
    const Real l = std::log(0.5);
    CHECK(t.Pair(a, b).beta == Approx(-l / std::sqrt(l * l + kPi * kPi)));
    CHECK(DampingRatioFromRestitution(1.0) == 0.0);
}

TEST_CASE("Bad material input names the material, the key and the expected form", "[material]")
{
    MaterialTable t;
    CHECK_THROWS_WITH(t.Add(Elastic("sand", -1, 0.25, 3300)),
                      Catch::Contains("'sand'") && Catch::Contains("youngs_modulus"));
    CHECK_THROWS_WITH(t.Add(Elastic("sand", 1e7, 0.6, 3300)),
                      Catch::Contains("poisson_ratio") && Catch::Contains("[0, 0.5)"));
    const MaterialId m = t.Add(Elastic("sand", 1e7, 0.25, 3300));
    CHECK_THROWS_WITH(t.SetPair(m, m, Pair(0.0)),
                      Catch::Contains("restitution") && Catch::Contains("(0, 1]"));
    CHECK_THROWS_WITH(t.SetPair(m, m, Pair(0.5, -1)), Catch::Contains("static_friction"));
    CHECK_THROWS_WITH(t.Pair(m, m), Catch::Contains("no interaction defined") && Catch::Contains("sand"));
    CHECK_THROWS_WITH(FindGemm("9999"), Catch::Contains("1311"));
}

TEST_CASE("Rayleigh time step of the paper's material and sphere size", "[material]")
{
    Scene s = MakeScene(0.0095);
    const GemmIds ids = AddGemm(s.world->Materials(), "1311");
    s.world->AddClump(s.sphere, Vec3::Zero(), Quat::Identity(), 1, ids.particle);
    s.world->AddClump(s.sphere, Vec3(1, 0, 0), Quat::Identity(), 0.7, ids.particle);
    // pi r sqrt(rho / G) / (0.1631 nu + 0.8766), smallest sphere (r = 0.7 x 9.5 mm).
    const Real want = kPi * 0.7 * 0.0095 * std::sqrt(3300 / 1e7) / (0.1631 * 0.25 + 0.8766);
    CHECK(s.world->RayleighTimeStep() == Approx(want).epsilon(1e-12));
    // The paper's 2.07e-5 s is 5 % of the Rayleigh step for a smallest radius near 6.7 mm.
    CHECK(0.05 * want == Approx(2.07e-5).epsilon(0.02));
    s.world->SetTimeStepFraction(0.05);
    CHECK(s.world->TimeStep() == Approx(0.05 * want));
    CHECK_THROWS_WITH(s.world->SetTimeStepFraction(1.5), Catch::Contains("(0, 1]"));
}

TEST_CASE("Contact models come from the registry; unknown names and keys are errors", "[plugins]")
{
    const ContactModelRegistry r = MakeBuiltinRegistry();
    CHECK(r.Has("hertz_mindlin"));
    CHECK(r.Has("hertz_mindlin_jkr"));
    CHECK(r.Create("hertz_mindlin", PluginSettings("t", {{"normal_tension", "clip"}}))->Name() ==
          "hertz_mindlin");
    CHECK_THROWS_WITH(r.Create("hertz", {}), Catch::Contains("hertz_mindlin_jkr"));
    CHECK_THROWS_WITH(r.Create("hertz_mindlin", PluginSettings("scene.yaml", {{"normal_tension", "maybe"}})),
                      Catch::Contains("scene.yaml") && Catch::Contains("allow, clip"));
    CHECK_THROWS_WITH(r.Create("hertz_mindlin", PluginSettings("scene.yaml", {{"tension", "clip"}})),
                      Catch::Contains("unknown key 'tension'"));
}
