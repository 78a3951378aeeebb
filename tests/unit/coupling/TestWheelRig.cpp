// The coupled wheel rig on a small bed: static load balance and the traction sign conventions.
#include "BuiltinDrivers.h"
#include "BuiltinPlugins.h"
#include "core/Log.h"
#include "coupling/WheelRig.h"
#include "granular/BedFill.h"
#include "granular/Gemm.h"
#include "rigid/MeshImport.h"

#include <catch2/catch.hpp>

#include <map>

using namespace grit;

namespace
{
struct Bed
{
    std::unique_ptr<GranularWorld> soil;
    GemmIds ids;
    Real surface = 0; // m
};

// A settled bed of GEMM 1311 spheres (r = 9.5 mm) in a box of planes, length L along x.
Bed MakeBed(Real L)
{
    Bed b;
    WorldSettings ws;
    b.soil = std::make_unique<GranularWorld>(ws);
    b.ids = AddGemm(b.soil->Materials(), "1311");
    const TemplateId t = b.soil->AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), 0.0095}}));
    const Vec3 lo(-L / 2, -0.13, 0), hi(L / 2, 0.13, 0.12);
    for (auto& w : MakeBoxWalls(lo, Vec3(hi.x(), hi.y(), 1.0), b.ids.geometry, false))
        b.soil->AddWall(std::move(w));
    LatticeFill f;
    f.lo = lo;
    f.hi = hi;
    f.count = 100000;
    f.templateId = t;
    f.material = b.ids.particle;
    f.scale = ScaleDistribution::Normal(0.05, 0.9, 1.1);
    FillLattice(*b.soil, f);
    b.soil->SetContactModel(MakeBuiltinRegistry().Create("hertz_mindlin", {}));
    b.soil->SetTimeStepFraction(0.2);
    // Settled: at most 1 uJ of kinetic energy per sphere left (a wheel on a bed still settling
    // sinks on, and its mean force is not its weight), within 1 s.
    const std::size_t chunk = std::size_t(0.05 / b.soil->TimeStep());
    b.soil->Step(6 * chunk);
    while (b.soil->Time() < 1.0 && b.soil->KineticEnergy() > 1e-6 * Real(b.soil->Particles().ClumpCount()))
        b.soil->Step(chunk);
    INFO("bed kinetic energy " << b.soil->KineticEnergy() << " J after " << b.soil->Time() << " s");
    const auto& P = b.soil->Particles();
    Real top = 0;
    for (std::size_t s = 0; s < P.SphereCount(); ++s)
        top = std::max(top, P.spherePosition[s].z() + P.sphereRadius[s]);
    b.surface = top;
    b.soil->SetTimeStep(2.07e-5); // the paper's step
    return b;
}

TriangleMesh WheelMesh()
{
    return LoadMesh(GRIT_SOURCE_DIR "/meshes/wheel_smooth.obj");
}

std::unique_ptr<WheelDriver> Driver(const std::map<std::string, std::string>& keys)
{
    return MakeBuiltinDriverRegistry().Create("constant_slip", PluginSettings("test", keys));
}
} // namespace

TEST_CASE("The wheel resting on a small bed with the slider free carries its weight, 980.33 N", "[wheel]")
{
    Bed bed = MakeBed(0.5);
    RigidWorld rigid(Vec3(0, 0, -9.81));
    WheelRigSettings s;
    s.start = Vec3(0, 0, bed.surface + s.radius + 0.002);
    WheelRig rig(*bed.soil, rigid, WheelMesh(), bed.ids.geometry, s, Driver({{"omega", "0"}, {"slip", "0"}}));
    REQUIRE(rigid.Mass(rig.Wheel()) * 9.81 == Approx(980.33).epsilon(1e-4));
    Real sum = 0;
    int n = 0;
    // The wheel bounces on the soil while it decays (about 10 Hz at first, then a slower sway of the
    // bed of about 1.5 Hz that its friction damps over seconds); a window mean is off by m dv / T
    // (dv the change of vertical speed across it), so the window spans 0.6 ... 1.2 s.
    const int steps = int(1.2 / bed.soil->TimeStep());
    for (int k = 0; k < steps; ++k)
    {
        rig.Step();
        if (k > steps / 2)
        {
            sum += rig.Last().verticalForce;
            ++n;
        }
    }
    const Real mean = sum / n;
    INFO("sinkage below the first surface: " << bed.surface - rig.Last().lowestPoint << " m, mean " << mean
                                             << " N, bed kinetic energy " << bed.soil->KineticEnergy()
                                             << " J");
    CHECK(mean == Approx(980.33).epsilon(0.01));
    CHECK(std::abs(rig.Last().netTraction) < 0.05 * 980.33);
}

TEST_CASE("Driven at positive slip, gross traction is positive and net traction is below it", "[wheel]")
{
    Bed bed = MakeBed(0.9);
    RigidWorld rigid(Vec3(0, 0, -9.81));
    WheelRigSettings s;
    s.start = Vec3(-0.15, 0, bed.surface + s.radius + 0.002);
    // Faster than the paper's 0.36493 rad/s, to travel in a short test.
    WheelRig rig(*bed.soil, rigid, WheelMesh(), bed.ids.geometry, s,
                 Driver({{"omega", "2.0"}, {"slip", "0.3"}, {"ramp_time", "0.05"}}));
    Real gross = 0, net = 0, slip = 0;
    int n = 0;
    const int steps = int(0.35 / bed.soil->TimeStep());
    for (int k = 0; k < steps; ++k)
    {
        rig.Step();
        if (k > steps / 2)
        {
            gross += rig.Last().grossTraction;
            net += rig.Last().netTraction;
            slip += rig.Last().slip;
            ++n;
        }
    }
    gross /= n;
    net /= n;
    slip /= n;
    INFO("gross " << gross << " N, net " << net << " N, slip " << slip);
    CHECK(gross > 0);
    CHECK(net < gross);
    CHECK(slip == Approx(0.3).margin(0.02));
    CHECK(rig.Last().forwardPosition > -0.15 + 0.05);
}

TEST_CASE("Prescribed sinkage: the slider lowers the wheel at the set speed, then holds the height",
          "[wheel]")
{
    GranularWorld soil;
    const GemmIds ids = AddGemm(soil.Materials(), "1311");
    soil.SetContactModel(MakeBuiltinRegistry().Create("hertz_mindlin", {}));
    soil.SetTimeStep(1e-3);
    RigidWorld rigid(Vec3(0, 0, -9.81));
    WheelRigSettings s;
    s.start = Vec3(0, 0, 1.0);
    const Real omega = 0.36493;
    WheelRig rig(
        soil, rigid, WheelMesh(), ids.geometry, s,
        Driver({{"omega", "0.36493"}, {"slip", "0"}, {"lower_speed", "0.1"}, {"hold_height", "0.9"}}));
    for (int k = 0; k < 500; ++k)
        rig.Step();
    // Lowering: 0.5 s at 0.1 m/s.
    CHECK(rig.Last().axleHeight == Approx(0.95).margin(0.002));
    for (int k = 0; k < 1500; ++k)
        rig.Step();
    CHECK(rig.Last().axleHeight == Approx(0.9).margin(0.002));
    CHECK(std::abs(rigid.Velocity(rig.Wheel()).z()) < 1e-3);
    // The wheel follows the carriage (v = omega r) through the joint, a few steps behind.
    CHECK(rig.Last().forwardPosition == Approx(omega * s.radius * 2.0).epsilon(3e-3));
}

TEST_CASE("Driver settings are checked: required keys, ranges and unknown keys", "[wheel][plugins]")
{
    const DriverRegistry r = MakeBuiltinDriverRegistry();
    CHECK_THROWS_WITH(r.Create("constant_slip", PluginSettings("s.yaml", {{"slip", "0.1"}})),
                      Catch::Contains("'omega'"));
    CHECK_THROWS_WITH(r.Create("constant_slip", PluginSettings("s.yaml", {{"omega", "1"}, {"slip", "1.5"}})),
                      Catch::Contains("below 1"));
    CHECK_THROWS_WITH(
        r.Create("constant_slip",
                 PluginSettings("s.yaml", {{"omega", "1"}, {"slip", "0"}, {"lower_speed", "0.1"}})),
        Catch::Contains("'hold_height'"));
    CHECK_THROWS_WITH(
        r.Create("constant_slip", PluginSettings("s.yaml", {{"omega", "1"}, {"slip", "0"}, {"spin", "2"}})),
        Catch::Contains("unknown key 'spin'"));
    CHECK_THROWS_WITH(r.Create("fast", {}), Catch::Contains("constant_slip"));
    // v = omega r (1 - i), ramped.
    auto d =
        r.Create("constant_slip",
                 PluginSettings("s.yaml", {{"omega", "0.36493"}, {"slip", "0.548"}, {"ramp_time", "1"}}));
    const WheelCommand c = d->Command({2.0, 0.3, 0.5349 / 2});
    CHECK(c.carriageSpeed == Approx(0.04412).epsilon(1e-3)); // 44.12 mm/s at 54.8 % slip
    CHECK(d->Command({0.5, 0.3, 0.5349 / 2}).omega == Approx(0.5 * 0.36493));
    CHECK_FALSE(c.sliderDriven);
}
