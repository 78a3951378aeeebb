// The public API (include/grit/) as a host program uses it: only <grit/grit.h>, linked against
// libgrit.so. Bodies the host moves, checked against Hertz's closed forms and the weight; handles;
// threads; a scene's soil against the same scene run by grit::RunScene.
#include <grit/grit.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <omp.h>
#include <string>

namespace
{

constexpr double kPi = 3.14159265358979323846;
// Aluminium oxide (Chung & Ooi 2011, test 3) against a rigid plate.
constexpr double kE = 3.8e11, kNu = 0.23, kRho = 4000, kR = 0.0025;

grit::Mesh Plate(double half)
{
    grit::Mesh m;
    m.vertices = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

struct Rig
{
    grit::Soil soil;
    grit::BodyHandle plate;
    std::size_t ball = 0;
};

/// A sphere at (0.003, 0, R) above a plate whose origin is at height `plateZ`; gravity `g`.
Rig MakeRig(double fraction, double restitution, double g, double plateZ)
{
    grit::SoilSettings s;
    s.gravity = {0, 0, g};
    s.rayleighFraction = fraction;
    s.contactSettings = {{"normal_tension", "allow"}};
    Rig r{grit::Soil(s), {}, 0};
    const auto al = r.soil.AddMaterial({"al_oxide", kRho, kE, kNu});
    grit::MaterialProperties rigid;
    rigid.name = "plate";
    rigid.rigid = true;
    const auto pm = r.soil.AddMaterial(rigid);
    r.soil.SetPair(al, pm, {restitution, 0.0, 0.0, 0.0});
    r.soil.SetPair(al, al, {restitution, 0.0, 0.0, 0.0});
    r.ball = r.soil.AddParticle(r.soil.AddSphereTemplate(kR), al, {0.003, 0, kR});
    r.plate = r.soil.AddBody(Plate(0.02), pm);
    grit::BodyState st;
    st.position = {0, 0, plateZ};
    r.soil.SetBodyState(r.plate, st);
    return r;
}

} // namespace

TEST_CASE("A plate the host drives up into a resting sphere: rebound (1 + e) V, impulse (1 + e) m V, "
          "Hertz contact time",
          "[api]")
{
    const double V = 1.0, m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR, Estar = kE / (1 - kNu * kNu);
    // Hertz (sphere on a rigid half-space, relative speed V): t_c = 2.868 (m^2 / (R E*^2 V))^(1/5).
    const double tc = 2.868 * std::pow(m * m / (kR * Estar * Estar * V), 0.2);
    // e = 0.5 tests that the plate's velocity reaches the dampers: they see the relative velocity.
    for (double e : {1.0, 0.5})
        for (double fraction : {0.05, 0.02})
            for (int chunk : {1, 7})
            {
                CAPTURE(e, fraction, chunk);
                Rig r = MakeRig(fraction, e, 0.0, -1e-5);
                const double dt = r.soil.TimeStep();
                double impulse = 0, touching = 0, torqueArm = 0;
                grit::BodyState st = r.soil.GetBodyState(r.plate);
                st.velocity = {0, 0, V};
                for (int k = 0; k < 4000 && r.soil.Particles().velocity[r.ball].z < 0.999 * (1 + e) * V;
                     k += chunk)
                {
                    // The host owns the plate's motion: it sets the state, then advances `chunk` steps.
                    r.soil.SetBodyState(r.plate, st);
                    r.soil.Advance(chunk * dt);
                    st = r.soil.GetBodyState(r.plate);
                    const grit::Wrench w = r.soil.BodyWrench(r.plate);
                    impulse += w.force.z * chunk * dt;
                    if (w.force.z < 0) touching += chunk * dt, torqueArm = w.torque.y / w.force.z;
                }
                // Let the sphere clear the plate (it moves at (1 + e) V, the plate at V): the force's tail.
                for (int k = 0; k < 200; ++k)
                {
                    r.soil.SetBodyState(r.plate, st);
                    r.soil.Advance(chunk * dt);
                    st = r.soil.GetBodyState(r.plate);
                    const grit::Wrench w = r.soil.BodyWrench(r.plate);
                    impulse += w.force.z * chunk * dt;
                    if (w.force.z < 0) touching += chunk * dt;
                }
                const grit::ParticleState p = r.soil.Particles();
                CHECK(p.velocity[r.ball].z == Approx((1 + e) * V).epsilon(3e-3));
                CHECK(-impulse == Approx((1 + e) * m * V).epsilon(3e-3));
                // Whole chunks are counted: the first and the last may be touching for a part only.
                if (e == 1.0) CHECK(touching == Approx(tc).epsilon(0.005 + 2 * chunk * dt / tc));
                // The torque is about the plate's origin: the sphere touches 3 mm along x from it.
                CHECK(torqueArm == Approx(-0.003).epsilon(1e-6));
                CHECK(st.position.z == Approx(-1e-5 + V * r.soil.Time()).margin(1e-15));
            }
}

TEST_CASE("A sphere at rest on a host's plate loads it with its weight", "[api]")
{
    const double g = 9.81, m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
    for (double fraction : {0.2, 0.1})
    {
        Rig r = MakeRig(fraction, 0.3, -g, 0.0);
        r.soil.Advance(0.02);
        CHECK(r.soil.StepCount() == std::uint64_t(std::round(0.02 / r.soil.TimeStep())));
        const grit::Wrench w = r.soil.BodyWrench(r.plate);
        CHECK(-w.force.z == Approx(m * g).epsilon(1e-4));
        CHECK(std::abs(w.force.x) < 1e-9 * m * g);
    }
}

TEST_CASE("Handles of another Soil, null handles and removed bodies are refused by name", "[api]")
{
    Rig a = MakeRig(0.2, 0.5, -9.81, 0.0), b = MakeRig(0.2, 0.5, -9.81, 0.0);
    const auto msg = [](auto&& f)
    {
        try
        {
            f();
        }
        catch (const grit::Error& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(msg([&] { a.soil.BodyWrench(b.plate); }), Catch::Contains("handle of another Soil"));
    CHECK_THAT(msg([&] { a.soil.BodyWrench(grit::BodyHandle{}); }), Catch::Contains("null body handle"));
    grit::MaterialHandle bogus = a.soil.FindMaterial("plate");
    bogus.index = 7;
    CHECK_THAT(msg([&] { a.soil.AddPlane({}, {0, 0, 1}, bogus); }), Catch::Contains("out of range"));
    CHECK_THAT(msg([&] { a.soil.FindMaterial("sand"); }), Catch::Contains("sand"));
    const grit::BodyHandle copy = a.plate;
    a.soil.RemoveBody(a.plate);
    CHECK_THAT(msg([&] { a.soil.SetBodyState(copy, {}); }), Catch::Contains("removed body"));
    grit::BodyState tilted;
    tilted.orientation = {1, 1, 0, 0};
    CHECK_THAT(msg([&] { b.soil.SetBodyState(b.plate, tilted); }), Catch::Contains("unit quaternion"));
    // The removed plate no longer carries the sphere: it falls freely.
    a.soil.Advance(0.01);
    CHECK(a.soil.Particles().velocity[a.ball].z == Approx(-9.81 * a.soil.Time()).epsilon(1e-9));
}

TEST_CASE("A Soil's thread count is its own: same state at 1 and 2 threads, the host's count untouched",
          "[api]")
{
    const auto run = [](int threads)
    {
        grit::SoilSettings s;
        s.threads = threads;
        grit::Soil soil(s);
        const auto sand = soil.AddMaterial({"sand", 2500, 1e7, 0.3});
        const auto t = soil.AddSphereTemplate(0.005);
        soil.SetPair(sand, sand, {0.5, 0.5, 0.1, 0});
        soil.AddBody(Plate(0.3), sand); // a mesh floor at z = 0
        for (int i = 0; i < 3000; ++i)
            soil.AddParticle(t, sand,
                             {0.0105 * (i % 15), 0.0105 * ((i / 15) % 15), 0.006 + 0.0105 * (i / 225)});
        soil.Step(150);
        return soil.StateHash();
    };
    omp_set_num_threads(1);
    const auto one = run(1);
    CHECK(omp_get_max_threads() == 1);
    CHECK(run(2) == one);
    CHECK(omp_get_max_threads() == 1);
}

TEST_CASE("A scene's soil stepped through the API ends where grit::RunScene's run of it ends", "[api]")
{
    const std::string scene = std::string(GRIT_SOURCE_DIR) + "/tests/scenes/chung_ooi_3_restitution.yaml";
    grit::RunRequest req;
    req.scene = scene;
    req.outDir = "/tmp/grit-test-api-run";
    req.replace = true;
    const grit::RunReport run = grit::RunScene(req);
    REQUIRE(run.exitCode == 0);
    REQUIRE(run.steps > 100);
    grit::Soil soil = grit::Soil::FromScene(scene);
    CHECK(soil.TimeStep() == 2.0e-8);
    soil.Step(run.steps);
    CHECK(soil.StateHash() == run.stateHash);
    CHECK(soil.Particles().velocity[0].z == Approx(1.95).epsilon(0.01));
    CHECK_THROWS_WITH(grit::Soil::FromScene(scene, {"solver.time_step=fast"}),
                      Catch::Contains("--set solver.time_step") && Catch::Contains("'fast'"));
    CHECK(std::string(grit::LibraryVersion()) == GRIT_VERSION_STRING);
}
