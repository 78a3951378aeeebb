// grit::Soil (include/grit/Soil.h): the public terrain-node API over the granular engine. Every
// call checks its handles and turns the engine's errors into grit::Error.
#include "grit/Soil.h"

#include "ApiConvert.h"
#include "ApiGuard.h"
#include "BuiltinPlugins.h"
#include "core/Parallel.h"
#include "coupling/BodyCoupling.h"
#include "coupling/CoupledStepper.h"
#include "granular/MeshWall.h"
#include "granular/World.h"
#include "scene/BedFactory.h"
#include "scene/Scene.h"
#include "scene/SceneBuild.h"

#include <atomic>
#include <cmath>
#include <map>

namespace grit
{
namespace
{

std::uint32_t NextSoilId()
{
    static std::atomic<std::uint32_t> next{1};
    return next++;
}

} // namespace

/// A host program's bodies as the coupled step's rigid bodies: states the host sets, moved on at
/// their velocities over a rigid step, the soil's wrench kept for the host to read.
class HostBodies : public RigidBodies
{
public:
    struct Body
    {
        Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
        Quat q = Quat::Identity();
        Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    };
    std::vector<Body> bodies;

    Vec3 Position(RigidBodyId b) const override { return bodies[b].x; }
    Quat Orientation(RigidBodyId b) const override { return bodies[b].q; }
    Vec3 Velocity(RigidBodyId b) const override { return bodies[b].v; }
    Vec3 AngularVelocity(RigidBodyId b) const override { return bodies[b].w; }
    void SetExternalWrench(RigidBodyId b, const Vec3& force, const Vec3& torque) override
    {
        bodies[b].force = force;
        bodies[b].torque = torque;
    }
    void Advance(Real dt) override
    {
        for (Body& b : bodies)
        {
            b.x += b.v * dt;
            if (b.w.norm() * dt > 0) b.q = TurnedAt(b.q, b.w, dt).normalized();
        }
    }
};

struct Soil::Impl
{
    struct Body
    {
        std::size_t coupling = 0; // index in the BodyCoupling and in HostBodies
        std::uint32_t generation = 0;
        bool alive = true;
    };

    std::uint32_t id = NextSoilId();
    SoilSettings settings;
    std::unique_ptr<GranularWorld> world;
    // The one coupled stepper (coupling/CoupledStepper.h) over the host's bodies.
    HostBodies host;
    std::unique_ptr<BodyCoupling> coupling;
    std::unique_ptr<CoupledStepper> stepper;
    std::vector<std::size_t> planes; // wall index per WallHandle
    std::vector<Body> bodies;
    bool started = false;

    void Attach(std::unique_ptr<GranularWorld> w)
    {
        world = std::move(w);
        coupling = std::make_unique<BodyCoupling>(*world, host);
        stepper = std::make_unique<CoupledStepper>(*world, &host, coupling.get());
    }
    template <typename Tag>
    std::uint32_t Check(const Handle<Tag>& h, std::size_t count, const char* what) const
    {
        if (h.IsNull())
            Fail("grit::Soil: a null ", what, " handle (default-constructed, never returned by this Soil)");
        if (h.soil != id)
            Fail("grit::Soil: a ", what, " handle of another Soil (soil ", h.soil, ", this is soil ", id,
                 ")");
        if (h.index >= count)
            Fail("grit::Soil: ", what, " handle ", h.index, " out of range (", count, " exist)");
        return h.index;
    }
    HostBodies::Body& CheckBody(const BodyHandle& b)
    {
        const Body& body = bodies[Check(b, bodies.size(), "body")];
        if (!body.alive || body.generation != b.generation)
            Fail("grit::Soil: body handle ", b.index, " refers to a removed body");
        return host.bodies[body.coupling];
    }
    template <typename H> H Make(std::size_t index, std::uint32_t generation = 0) const
    {
        H h;
        h.soil = id;
        h.index = static_cast<std::uint32_t>(index);
        h.generation = generation;
        return h;
    }
    /// The time step, fixed at the first step (the Rayleigh step needs the particles).
    void Start()
    {
        if (started) return;
        if (settings.timeStep > 0)
            world->SetTimeStep(settings.timeStep);
        else
        {
            Require(world->Particles().SphereCount() > 0,
                    "grit::Soil: no particles, so no Rayleigh step: give SoilSettings::timeStep");
            world->SetTimeStepFraction(settings.rayleighFraction);
        }
        started = true;
    }
    /// One coupled step of `steps` soil steps, or with `duration` > 0 (s) of as many as fill it in
    /// whole steps (at least one; the time step is fixed first): the bodies move on at their
    /// velocities, and their wrenches are the averages over the soil steps.
    void Run(std::size_t steps, Real duration = 0)
    {
        Require(steps >= 1 || duration > 0, "grit::Soil: at least one step");
        ScopedThreadCount threads(settings.threads);
        Start();
        if (duration > 0) steps = std::size_t(std::max<Real>(1, std::round(duration / world->TimeStep())));
        stepper->SetSubsteps(steps);
        stepper->Step();
    }
};

Soil::Soil(const SoilSettings& settings) : mImpl(std::make_unique<Impl>())
{
    Guard(
        [&]
        {
            Require(settings.threads >= 1, "grit::Soil: SoilSettings::threads must be >= 1, got ",
                    settings.threads);
            Require(settings.timeStep >= 0 && std::isfinite(settings.timeStep),
                    "grit::Soil: SoilSettings::timeStep must be >= 0 s (0: a fraction of the Rayleigh step)");
            Require(settings.rayleighFraction > 0 && settings.rayleighFraction <= 1,
                    "grit::Soil: SoilSettings::rayleighFraction must lie in (0, 1], got ",
                    settings.rayleighFraction);
            mImpl->settings = settings;
            WorldSettings w;
            w.gravity = In(settings.gravity);
            mImpl->Attach(std::make_unique<GranularWorld>(w));
            ContactModelRegistry registry = MakeBuiltinRegistry();
            if (!settings.pluginLibrary.empty()) registry.LoadLibrary(settings.pluginLibrary);
            std::map<std::string, std::string> values(settings.contactSettings.begin(),
                                                      settings.contactSettings.end());
            mImpl->world->SetContactModel(registry.Create(
                settings.contactModel, PluginSettings("SoilSettings::contactSettings", values)));
        });
}

Soil Soil::FromScene(const std::string& path, const std::vector<std::string>& overrides)
{
    return Guard(
        [&]
        {
            const Scene scene = LoadScene(path, overrides);
            std::unique_ptr<SavedBed> bed;
            if (scene.bed) bed = std::make_unique<SavedBed>(ObtainBed(scene));
            Soil soil;
            Impl& s = *soil.mImpl;
            s.Attach(MakeSoil(scene, bed.get()));
            AddSceneWalls(scene, *s.world);
            // The bin's walls, as a scene run has them (Simulation).
            if (scene.bed)
                for (auto& w : BinWalls(*scene.bed, s.world->Materials().Find(scene.bed->wallMaterial)))
                    s.world->AddWall(std::move(w));
            s.settings.gravity = Out(scene.gravity);
            s.settings.timeStep = scene.solver.timeStep;
            s.settings.rayleighFraction = scene.solver.rayleighFraction;
            s.settings.threads = scene.solver.threads > 0 ? scene.solver.threads : GetThreadCount();
            s.settings.contactModel = s.world->Model()->Name();
            return soil;
        });
}

Soil::~Soil() = default;
Soil::Soil(Soil&&) noexcept = default;
Soil& Soil::operator=(Soil&&) noexcept = default;

MaterialHandle Soil::AddMaterial(const MaterialProperties& m)
{
    return Guard(
        [&]
        {
            MaterialProps p;
            p.name = m.name;
            p.density = m.density;
            p.youngsModulus = m.youngsModulus;
            p.poissonRatio = m.poissonRatio;
            p.rigid = m.rigid;
            return mImpl->Make<MaterialHandle>(mImpl->world->Materials().Add(p));
        });
}

MaterialHandle Soil::FindMaterial(const std::string& name) const
{
    return Guard([&] { return mImpl->Make<MaterialHandle>(mImpl->world->Materials().Find(name)); });
}

void Soil::SetPair(MaterialHandle a, MaterialHandle b, const PairProperties& p)
{
    Guard(
        [&]
        {
            const std::size_t n = mImpl->world->Materials().Count();
            PairProps q;
            q.restitution = p.restitution;
            q.staticFriction = p.staticFriction;
            q.rollingFriction = p.rollingFriction;
            q.surfaceEnergy = p.surfaceEnergy;
            mImpl->world->Materials().SetPair(mImpl->Check(a, n, "material"), mImpl->Check(b, n, "material"),
                                              q);
        });
}

TemplateHandle Soil::AddSphereTemplate(double radius)
{
    return AddClumpTemplate({Vector3{}}, {radius});
}

TemplateHandle Soil::AddClumpTemplate(const std::vector<Vector3>& centres, const std::vector<double>& radii)
{
    return Guard(
        [&]
        {
            Require(centres.size() == radii.size(), "grit::Soil::AddClumpTemplate: ", centres.size(),
                    " centres but ", radii.size(), " radii");
            std::vector<TemplateSphere> spheres;
            for (std::size_t k = 0; k < centres.size(); ++k)
                spheres.push_back({In(centres[k]), radii[k]});
            const std::string name = "template" + std::to_string(mImpl->world->Particles().ClumpCount());
            return mImpl->Make<TemplateHandle>(mImpl->world->AddTemplate(ClumpTemplate(name, spheres)));
        });
}

std::size_t Soil::AddParticle(TemplateHandle t, MaterialHandle m, const Vector3& position,
                              const Quaternion& orientation, const Vector3& velocity)
{
    return Guard(
        [&]
        {
            GranularWorld& w = *mImpl->world;
            const TemplateId tpl = mImpl->Check(t, w.TemplateCount(), "template");
            const MaterialId mat = mImpl->Check(m, w.Materials().Count(), "material");
            const Quat q = In(orientation);
            Require(std::abs(q.norm() - 1) < 1e-6, "grit::Soil::AddParticle: orientation norm ", q.norm(),
                    ", expected a unit quaternion");
            return std::size_t(w.AddClump(tpl, In(position), q, 1, mat, In(velocity)));
        });
}

WallHandle Soil::AddPlane(const Vector3& point, const Vector3& normal, MaterialHandle m)
{
    return Guard(
        [&]
        {
            GranularWorld& w = *mImpl->world;
            const MaterialId mat = mImpl->Check(m, w.Materials().Count(), "material");
            mImpl->planes.push_back(w.AddWall(std::make_unique<PlaneWall>(In(point), In(normal), mat)));
            return mImpl->Make<WallHandle>(mImpl->planes.size() - 1);
        });
}

BodyHandle Soil::AddBody(const Mesh& surface, MaterialHandle m)
{
    return Guard(
        [&]
        {
            GranularWorld& w = *mImpl->world;
            const MaterialId mat = mImpl->Check(m, w.Materials().Count(), "material");
            TriangleMesh mesh;
            for (const Vector3& v : surface.vertices)
                mesh.vertices.push_back(In(v));
            for (const auto& t : surface.triangles)
            {
                for (std::uint32_t i : t)
                    Require(i < mesh.vertices.size(), "grit::Soil::AddBody: triangle vertex ", i, " of ",
                            mesh.vertices.size());
                mesh.triangles.push_back(t);
            }
            Require(!mesh.triangles.empty(), "grit::Soil::AddBody: the surface has no triangles");
            Impl& s = *mImpl;
            const RigidBodyId id = RigidBodyId(s.host.bodies.size());
            s.host.bodies.emplace_back();
            s.bodies.push_back({s.coupling->Couple(id, mesh, mat), 0, true});
            return s.Make<BodyHandle>(s.bodies.size() - 1);
        });
}

void Soil::RemoveBody(BodyHandle b)
{
    Guard(
        [&]
        {
            mImpl->CheckBody(b);
            Impl::Body& body = mImpl->bodies[b.index];
            mImpl->world->RemoveWall(mImpl->coupling->Wall(body.coupling));
            body.alive = false;
            ++body.generation;
        });
}

void Soil::SetBodyState(BodyHandle b, const BodyState& s)
{
    Guard(
        [&]
        {
            HostBodies::Body& body = mImpl->CheckBody(b);
            const Quat q = In(s.orientation);
            Require(std::abs(q.norm() - 1) < 1e-6, "grit::Soil::SetBodyState: orientation norm ", q.norm(),
                    ", expected a unit quaternion");
            for (const Vector3* v : {&s.position, &s.velocity, &s.angularVelocity})
                Require(In(*v).allFinite(), "grit::Soil::SetBodyState: a position or velocity is not finite");
            body.x = In(s.position);
            body.q = q;
            body.v = In(s.velocity);
            body.w = In(s.angularVelocity);
        });
}

BodyState Soil::GetBodyState(BodyHandle b) const
{
    return Guard(
        [&]
        {
            const HostBodies::Body& body = mImpl->CheckBody(b);
            return BodyState{Out(body.x), Out(body.q), Out(body.v), Out(body.w)};
        });
}

Wrench Soil::BodyWrench(BodyHandle b) const
{
    return Guard(
        [&]
        {
            const HostBodies::Body& body = mImpl->CheckBody(b);
            return Wrench{Out(body.force), Out(body.torque)};
        });
}

void Soil::Advance(double duration)
{
    Guard(
        [&]
        {
            Require(duration > 0 && std::isfinite(duration),
                    "grit::Soil::Advance: duration must be > 0 s, got ", duration);
            mImpl->Run(0, duration);
        });
}

void Soil::Step(std::size_t steps)
{
    Guard([&] { mImpl->Run(steps); });
}

double Soil::Time() const
{
    return mImpl->world->Time();
}

double Soil::TimeStep() const
{
    const Impl& s = *mImpl;
    if (s.started) return s.world->TimeStep();
    if (s.settings.timeStep > 0) return s.settings.timeStep;
    return Guard([&] { return s.settings.rayleighFraction * s.world->RayleighTimeStep(); });
}

void Soil::SetThreads(int threads)
{
    Guard(
        [&]
        {
            Require(threads >= 1, "grit::Soil::SetThreads: threads must be >= 1, got ", threads);
            mImpl->settings.threads = threads;
        });
}

std::uint64_t Soil::StepCount() const
{
    return mImpl->world->StepCount();
}
std::size_t Soil::ParticleCount() const
{
    return mImpl->world->Particles().ClumpCount();
}
double Soil::KineticEnergy() const
{
    return mImpl->world->KineticEnergy();
}
std::uint64_t Soil::StateHash() const
{
    return mImpl->world->StateHash();
}

ParticleState Soil::Particles() const
{
    const ParticleStore& P = mImpl->world->Particles();
    ParticleState s;
    s.id = P.id;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
    {
        s.position.push_back(Out(P.position[c]));
        s.velocity.push_back(Out(P.velocity[c]));
        s.angularVelocity.push_back(Out(P.angularVelocity[c]));
        s.orientation.push_back(Out(P.orientation[c]));
    }
    for (std::size_t k = 0; k < P.SphereCount(); ++k)
        s.spherePosition.push_back(Out(P.spherePosition[k]));
    s.sphereRadius = P.sphereRadius;
    s.sphereOwner = P.sphereOwner;
    return s;
}

} // namespace grit
