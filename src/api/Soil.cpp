// grit::Soil (include/grit/Soil.h): the public terrain-node API over the granular engine. Every
// call checks its handles and turns the engine's errors into grit::Error.
#include "grit/Soil.h"

#include "ApiGuard.h"
#include "BuiltinPlugins.h"
#include "core/Parallel.h"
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

Vec3 In(const Vector3& v)
{
    return Vec3(v.x, v.y, v.z);
}
Vector3 Out(const Vec3& v)
{
    return {v.x(), v.y(), v.z()};
}
Quat In(const Quaternion& q)
{
    return Quat(q.w, q.x, q.y, q.z);
}
Quaternion Out(const Quat& q)
{
    return {q.w(), q.x(), q.y(), q.z()};
}

std::uint32_t NextSoilId()
{
    static std::atomic<std::uint32_t> next{1};
    return next++;
}

} // namespace

struct Soil::Impl
{
    struct Body
    {
        std::size_t wall = 0;
        MeshWall* mesh = nullptr;
        std::uint32_t generation = 0;
        bool alive = true;
        BodyState state;
        Wrench wrench;
    };

    std::uint32_t id = NextSoilId();
    SoilSettings settings;
    std::unique_ptr<GranularWorld> world;
    std::vector<std::size_t> planes; // wall index per WallHandle
    std::vector<Body> bodies;
    bool started = false;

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
    Body& CheckBody(const BodyHandle& b)
    {
        Body& body = bodies[Check(b, bodies.size(), "body")];
        if (!body.alive || body.generation != b.generation)
            Fail("grit::Soil: body handle ", b.index, " refers to a removed body");
        return body;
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
    /// Places every body at its state moved on by `t` s at its velocities.
    void PlaceBodies(Real t)
    {
        for (Body& b : bodies)
        {
            if (!b.alive) continue;
            const Vec3 v = In(b.state.velocity), w = In(b.state.angularVelocity);
            Quat q = In(b.state.orientation);
            const Real angle = w.norm() * t;
            if (angle > 0) q = Quat(Eigen::AngleAxis<Real>(angle, w.normalized())) * q;
            b.mesh->SetPose(In(b.state.position) + v * t, q, v, w);
        }
    }
    void Run(std::size_t steps)
    {
        Require(steps >= 1, "grit::Soil: at least one step");
        ScopedThreadCount threads(settings.threads);
        Start();
        std::vector<Vec3> force(bodies.size(), Vec3::Zero()), torque(bodies.size(), Vec3::Zero());
        const Real dt = world->TimeStep();
        for (std::size_t k = 0; k < steps; ++k)
        {
            PlaceBodies(Real(k) * dt);
            world->Step(1);
            for (std::size_t i = 0; i < bodies.size(); ++i)
            {
                if (!bodies[i].alive) continue;
                Vec3 f, m;
                world->WallWrench(bodies[i].wall, bodies[i].mesh->Position(), f, m);
                force[i] += f;
                torque[i] += m;
            }
        }
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            Body& b = bodies[i];
            if (!b.alive) continue;
            b.wrench = {Out(force[i] / Real(steps)), Out(torque[i] / Real(steps))};
            // The state the bodies reached, as the host would set it for a body that kept moving.
            b.state.position = Out(b.mesh->Position() + In(b.state.velocity) * dt);
            const Vec3 w = In(b.state.angularVelocity);
            Quat q = b.mesh->Orientation();
            if (w.norm() * dt > 0) q = Quat(Eigen::AngleAxis<Real>(w.norm() * dt, w.normalized())) * q;
            b.state.orientation = Out(q.normalized());
        }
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
            mImpl->world = std::make_unique<GranularWorld>(w);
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
            s.world = MakeSoil(scene, bed.get());
            AddSceneWalls(scene, *s.world);
            // The bin's walls, as a scene run has them (Simulation).
            if (scene.bed)
                for (auto& w : MakeBoxWalls(
                         scene.bed->lo, Vec3(scene.bed->hi.x(), scene.bed->hi.y(), scene.bed->hi.z() + 10.0),
                         s.world->Materials().Find(scene.bed->wallMaterial), false))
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
            auto wall = std::make_unique<MeshWall>(std::move(mesh), mat);
            Impl::Body b;
            b.mesh = wall.get();
            b.wall = w.AddWall(std::move(wall));
            mImpl->bodies.push_back(b);
            return mImpl->Make<BodyHandle>(mImpl->bodies.size() - 1);
        });
}

void Soil::RemoveBody(BodyHandle b)
{
    Guard(
        [&]
        {
            Impl::Body& body = mImpl->CheckBody(b);
            mImpl->world->RemoveWall(body.wall);
            body.alive = false;
            ++body.generation;
        });
}

void Soil::SetBodyState(BodyHandle b, const BodyState& s)
{
    Guard(
        [&]
        {
            Impl::Body& body = mImpl->CheckBody(b);
            const Quat q = In(s.orientation);
            Require(std::abs(q.norm() - 1) < 1e-6, "grit::Soil::SetBodyState: orientation norm ", q.norm(),
                    ", expected a unit quaternion");
            for (const Vector3* v : {&s.position, &s.velocity, &s.angularVelocity})
                Require(In(*v).allFinite(), "grit::Soil::SetBodyState: a position or velocity is not finite");
            body.state = s;
        });
}

BodyState Soil::GetBodyState(BodyHandle b) const
{
    return Guard([&] { return mImpl->CheckBody(b).state; });
}

Wrench Soil::BodyWrench(BodyHandle b) const
{
    return Guard([&] { return mImpl->CheckBody(b).wrench; });
}

void Soil::Advance(double duration)
{
    Guard(
        [&]
        {
            Require(duration > 0 && std::isfinite(duration),
                    "grit::Soil::Advance: duration must be > 0 s, got ", duration);
            {
                ScopedThreadCount threads(mImpl->settings.threads);
                mImpl->Start();
            }
            const Real steps = std::round(duration / mImpl->world->TimeStep());
            mImpl->Run(std::size_t(std::max<Real>(1, steps)));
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
