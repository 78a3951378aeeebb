// The one coupled step (coupling/CoupledStepper.h) with Bullet bodies: N soil steps per rigid step
// with the wrench averaged over them. A plate in Bullet comes to rest on a layer of spheres: the
// soil then carries its weight, at N = 1 and N = 4 alike, and both rest at the same height.
#include "BuiltinPlugins.h"
#include "coupling/BulletBodies.h"
#include "coupling/CoupledStepper.h"
#include "granular/Material.h"
#include "granular/World.h"
#include "rigid/RigidWorld.h"

#include <catch2/catch.hpp>

using namespace grit;

namespace
{

struct PlateOnSpheres
{
    std::unique_ptr<GranularWorld> soil;
    std::unique_ptr<RigidWorld> rigid;
    std::unique_ptr<BulletBodies> bodies;
    std::unique_ptr<BodyCoupling> coupling;
    std::unique_ptr<CoupledStepper> stepper;
    RigidBodyId plate = 0;
};

constexpr Real kR = 0.005, kMass = 0.5, kG = 9.81;

PlateOnSpheres Make(std::size_t substeps)
{
    PlateOnSpheres p;
    p.soil = std::make_unique<GranularWorld>();
    MaterialTable& m = p.soil->Materials();
    const MaterialId sand = m.Add({"sand", 1e7, 0.3, 2500, false});
    const MaterialId steel = m.Add({"steel", 0, 0.3, 0, true});
    m.SetPair(sand, sand, {0.3, 0.5, 0.1, 0});
    m.SetPair(sand, steel, {0.3, 0.5, 0.1, 0});
    p.soil->SetContactModel(MakeBuiltinRegistry().Create("hertz_mindlin", PluginSettings()));
    p.soil->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), steel));
    const TemplateId t = p.soil->AddTemplate(ClumpTemplate("s", {{Vec3::Zero(), kR}}));
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            p.soil->AddClump(t, Vec3(-0.045 + 2.02 * kR * i, -0.045 + 2.02 * kR * j, kR), Quat::Identity(), 1,
                             sand);
    p.soil->SetTimeStepFraction(0.2);
    p.rigid = std::make_unique<RigidWorld>(Vec3(0, 0, -kG));
    RigidBodyDesc d;
    d.mass = kMass;
    d.inertia = Vec3(1, 1, 1); // kg m^2: far above a plate's, so it stays level
    d.position = Vec3(0, 0, 2 * kR + 1e-4);
    p.plate = p.rigid->AddBody(d);
    TriangleMesh plate; // 0.12 m square, its normal down towards the spheres
    plate.vertices = {Vec3(-0.06, -0.06, 0), Vec3(0.06, -0.06, 0), Vec3(0.06, 0.06, 0), Vec3(-0.06, 0.06, 0)};
    plate.triangles = {{0, 2, 1}, {0, 3, 2}};
    p.bodies = std::make_unique<BulletBodies>(*p.rigid);
    p.coupling = std::make_unique<BodyCoupling>(*p.soil, *p.bodies);
    p.coupling->Couple(p.plate, plate, steel);
    p.stepper = std::make_unique<CoupledStepper>(*p.soil, p.bodies.get(), p.coupling.get());
    p.stepper->SetSubsteps(substeps);
    return p;
}

} // namespace

TEST_CASE("A Bullet plate resting on spheres is carried by its weight at 1 and 4 soil steps per rigid step",
          "[coupling]")
{
    Real height[2] = {0, 0};
    int n = 0;
    for (std::size_t substeps : {1u, 4u})
    {
        CAPTURE(substeps);
        PlateOnSpheres p = Make(substeps);
        const Real dt = p.soil->TimeStep();
        const std::size_t steps = std::size_t(0.3 / (dt * substeps));
        Real fz = 0;
        std::size_t samples = 0;
        for (std::size_t k = 0; k < steps; ++k)
        {
            p.stepper->Step();
            if (k >= steps / 2) fz += p.coupling->Force(0).z(), ++samples;
        }
        CHECK(p.soil->StepCount() == steps * substeps);
        CHECK(fz / samples == Approx(kMass * kG).epsilon(5e-3));
        height[n++] = p.rigid->Position(p.plate).z();
    }
    // The plate sinks into the layer by the contacts' deflection (28 um); both rest alike.
    CHECK(height[0] < 2 * kR);
    CHECK(height[1] == Approx(height[0]).margin(1e-7));
}

TEST_CASE("Listeners run on the one clock: step begin, rigid step, step end, in order", "[coupling]")
{
    PlateOnSpheres p = Make(3);
    struct Log : StepListener
    {
        std::vector<std::string> calls;
        std::vector<Real> times;
        void OnStepBegin(Real t, Real) override { calls.push_back("begin"), times.push_back(t); }
        void OnRigidStep(Real t, Real) override { calls.push_back("rigid"), times.push_back(t); }
        void OnStepEnd(Real t, Real dt) override { calls.push_back("end"), times.push_back(t + dt); }
    } log;
    p.stepper->AddListener(&log);
    const Real dt = p.soil->TimeStep();
    p.stepper->Step();
    p.stepper->Step();
    CHECK(log.calls == std::vector<std::string>{"begin", "rigid", "end", "begin", "rigid", "end"});
    CHECK(log.times[0] == 0);
    CHECK(log.times[2] == Approx(3 * dt).epsilon(1e-12));
    CHECK(log.times[3] == p.soil->Time() - 3 * dt);
    CHECK(p.stepper->Time() == p.soil->Time());
}
