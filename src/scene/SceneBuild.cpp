#include "scene/SceneBuild.h"

#include "BuiltinDrivers.h"
#include "BuiltinPlugins.h"
#include "core/Error.h"
#include "coupling/LibraryDrivers.h"
#include "granular/MeshWall.h"
#include "rigid/MeshImport.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace grit
{

WorldSettings MakeWorldSettings(const Scene& s)
{
    WorldSettings w;
    w.gravity = s.gravity;
    for (int k = 0; k < 3; ++k)
    {
        w.domain.periodic[k] = s.periodic[k];
        w.domain.lo[k] = s.periodicLo[k];
        w.domain.hi[k] = s.periodicHi[k];
    }
    w.skin = s.solver.skin;
    w.maxInitialOverlap = s.solver.maxInitialOverlap;
    w.maxSpeed = s.solver.maxSpeed;
    w.maxOverlap = s.solver.maxOverlap;
    w.maxEnergyGain = s.solver.maxEnergyGain;
    w.activeRegion = s.solver.activeRegion;
    return w;
}

namespace
{
// A plugin's own checks (a required key, a value's range) know its settings but not where they came
// from: its message gains them here, unless PluginSettings' checks already put them first.
template <typename F> auto WithContext(const std::string& context, F&& make) -> decltype(make())
{
    try
    {
        return make();
    }
    catch (const GritError& e)
    {
        const std::string what = e.what();
        if (what.rfind(context, 0) == 0) throw;
        Fail(context, ": ", what);
    }
}
} // namespace

std::unique_ptr<ContactModel> MakeContactModel(const Scene& s)
{
    ContactModelRegistry registry = MakeBuiltinRegistry();
    if (!s.pluginLibrary.empty()) registry.LoadLibrary(s.pluginLibrary);
    std::string name = s.contactModel;
    // Only pairs that can meet count: a material library may hold cohesive materials unused here.
    std::set<std::string> used;
    for (const auto& p : s.particles)
        used.insert(p.material);
    for (const auto& w : s.walls)
        used.insert(w.material);
    if (s.bed) used.insert({s.bed->material, s.bed->wallMaterial});
    if (s.wheel) used.insert(s.wheel->material);
    for (const auto& b : s.bodies)
        if (!b.soilMaterial.empty()) used.insert(b.soilMaterial);
    if (name == "auto")
    {
        name = "hertz_mindlin";
        for (const auto& p : s.pairs)
            if (p.props.surfaceEnergy > 0 && used.count(p.a) && used.count(p.b)) name = "hertz_mindlin_jkr";
    }
    // Hertz-Mindlin has no cohesion: a surface energy given to a pair that meets would be ignored.
    if (name == "hertz_mindlin")
        for (const auto& p : s.pairs)
            if (p.props.surfaceEnergy > 0 && used.count(p.a) && used.count(p.b))
                Fail(p.surfaceEnergyWhere.empty() ? s.file : p.surfaceEnergyWhere, " = ",
                     p.props.surfaceEnergy, " J/m^2 (", p.a, " - ", p.b,
                     ") would be ignored: contact_model hertz_mindlin (", s.contactModelWhere,
                     ") has no cohesion. Use contact_model: {name: hertz_mindlin_jkr} or "
                     "{name: auto}, or give this pair surface_energy: 0");
    std::map<std::string, std::string> values(s.contactSettings.begin(), s.contactSettings.end());
    if (!registry.Has(name))
    {
        std::string known = "auto";
        for (const auto& n : registry.Names())
            known += ", " + n;
        Fail(s.contactModelWhere, ": contact_model.name: unknown contact model '", name,
             "'; expected one of ", known);
    }
    const std::string where = s.contactModelWhere + ": contact_model.settings";
    return WithContext(where, [&] { return registry.Create(name, PluginSettings(where, values)); });
}

TriangleMesh LoadWheelMesh(const Scene& s)
{
    const WheelSpec& w = *s.wheel;
    MeshTransform t;
    t.scale = Vec3::Constant(w.meshScale);
    const TriangleMesh m = WithContext(s.file + ": wheel.mesh", [&] { return LoadMesh(w.mesh, t); });
    Real reach = 0, lo = 1e300, hi = -1e300;
    for (const Vec3& v : m.vertices)
    {
        reach = std::max(reach, std::hypot(v.x(), v.z()));
        lo = std::min(lo, v.y());
        hi = std::max(hi, v.y());
    }
    const std::string scaled = w.meshScale == 1 ? "" : " (after wheel.mesh_scale)";
    const std::string fix = "; give the mesh's size, or wheel.mesh_scale for a file in other units "
                            "(0.001 for millimetres), SI throughout";
    if (!(w.radius >= 0.8 * reach && w.radius <= 1.01 * reach))
        Fail(w.radiusWhere, " = ", w.radius, " m does not match the mesh ", w.mesh, ", whose vertices reach ",
             reach, " m from the axle", scaled, fix);
    if (std::abs((hi - lo) - w.width) > 0.02 * w.width)
        Fail(w.widthWhere, " = ", w.width, " m does not match the mesh ", w.mesh, ", ", hi - lo,
             " m along the axle (y)", scaled, fix);
    return m;
}

void ValidateMeshes(const Scene& s)
{
    const auto load = [&](const std::string& key, const std::string& file)
    { WithContext(s.file + ": " + key, [&] { return LoadMesh(file); }); };
    for (const auto& w : s.walls)
        if (w.type == "mesh") load("wall '" + w.name + "' file", w.file);
    if (s.wheel) LoadWheelMesh(s);
    if (s.ground) load("ground.mesh", s.ground->mesh);
    for (const auto& b : s.bodies)
        if (!b.mesh.empty()) load("body '" + b.name + "' mesh", b.mesh);
}

TemplateId TemplateIndex(const Scene& s, const std::string& name)
{
    for (std::size_t k = 0; k < s.templates.size(); ++k)
        if (s.templates[k].name == name) return TemplateId(k);
    Fail(s.file, ": no template '", name, "'");
}

const ScaleDistribution* FindDistribution(const Scene& s, const std::string& name)
{
    for (const auto& d : s.distributions)
        if (d.name == name) return &d.scale;
    return nullptr;
}

void AddSceneMaterials(const Scene& s, GranularWorld& w)
{
    for (const auto& m : s.materials)
        w.Materials().Add(m);
    for (const auto& p : s.pairs)
        w.Materials().SetPair(w.Materials().Find(p.a), w.Materials().Find(p.b), p.props);
    for (const auto& t : s.templates)
        w.AddTemplate(ClumpTemplate(t.name, t.spheres));
}

void ConfigureSoil(const Scene& s, GranularWorld& w)
{
    AddSceneMaterials(s, w);
    w.SetContactModel(MakeContactModel(s));
}

std::vector<std::vector<std::size_t>> AddSceneWalls(const Scene& s, GranularWorld& w)
{
    std::vector<std::vector<std::size_t>> out;
    for (const auto& spec : s.walls)
    {
        const MaterialId mat = w.Materials().Find(spec.material);
        std::vector<std::size_t> ids;
        if (spec.type == "plane")
            ids.push_back(w.AddWall(std::make_unique<PlaneWall>(spec.point, spec.normal.normalized(), mat)));
        else if (spec.type == "box")
            for (auto& wall : MakeBoxWalls(spec.lo, spec.hi, mat, !spec.openTop))
                ids.push_back(w.AddWall(std::move(wall)));
        else
        {
            MeshTransform t;
            t.scale = Vec3::Constant(spec.meshScale);
            auto mesh = std::make_unique<MeshWall>(LoadMesh(spec.file, t), mat);
            mesh->SetPose(spec.position, Quat::Identity());
            mesh->ResetMotion();
            ids.push_back(w.AddWall(std::move(mesh)));
        }
        out.push_back(ids);
    }
    return out;
}

void AddSceneParticles(const Scene& s, GranularWorld& w)
{
    for (const auto& p : s.particles)
    {
        const std::uint32_t c =
            w.AddClump(TemplateIndex(s, p.templateName), p.position, p.orientation, p.scale,
                       w.Materials().Find(p.material), p.velocity, p.angularVelocity);
        w.Particles().externalForce[c] = p.externalForce;
    }
}

DriverRegistry WheelDrivers(const WheelSpec& w)
{
    DriverRegistry r = MakeBuiltinDriverRegistry();
    if (!w.driverLibrary.empty()) LoadDriverLibrary(w.driverLibrary, &r, nullptr);
    return r;
}

JointDriverRegistry JointDrivers(const JointSpec& j)
{
    JointDriverRegistry r = MakeBuiltinJointDriverRegistry();
    if (!j.driverLibrary.empty()) LoadDriverLibrary(j.driverLibrary, nullptr, &r);
    return r;
}

void ValidatePlugins(const Scene& s, bool loadLibraries)
{
    // A plugin library's model or driver can be checked only by loading it, which runs its code.
    if (loadLibraries || s.pluginLibrary.empty()) MakeContactModel(s);
    for (const auto& j : s.joints)
        if (!j.driver.empty() && (loadLibraries || j.driverLibrary.empty()))
        {
            const JointDriverRegistry joints = JointDrivers(j);
            if (!joints.Has(j.driver))
            {
                std::string known;
                for (const auto& n : joints.Names())
                    known += (known.empty() ? "" : ", ") + n;
                Fail(j.driverWhere, ": joints.", j.name, ".driver.name: unknown joint driver '", j.driver,
                     "'; expected one of ", known);
            }
            std::map<std::string, std::string> values(j.driverSettings.begin(), j.driverSettings.end());
            const std::string where = j.driverWhere + ": joint '" + j.name + "' driver.settings";
            WithContext(where, [&] { return joints.Create(j.driver, PluginSettings(where, values)); });
        }
    if (s.wheel && (loadLibraries || s.wheel->driverLibrary.empty()))
    {
        std::map<std::string, std::string> values(s.wheel->driverSettings.begin(),
                                                  s.wheel->driverSettings.end());
        const DriverRegistry registry = WheelDrivers(*s.wheel);
        if (!registry.Has(s.wheel->driver))
        {
            std::string known;
            for (const auto& n : registry.Names())
                known += (known.empty() ? "" : ", ") + n;
            Fail(s.wheel->driverWhere, ": wheel.driver.name: unknown driver '", s.wheel->driver,
                 "'; expected one of ", known);
        }
        const std::string where = s.wheel->driverWhere + ": wheel.driver.settings";
        WithContext(where, [&] { return registry.Create(s.wheel->driver, PluginSettings(where, values)); });
    }
}

} // namespace grit
