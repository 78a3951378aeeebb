#include "scene/Scene.h"

#include "core/Error.h"
#include "core/Log.h"
#include "core/NumberText.h"
#include "scene/SceneBuild.h"
#include "scene/SceneReader.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace grit
{

namespace
{
// A value of the right form but far outside what its quantity takes in any physical scene (a slipped
// unit, a mistyped exponent) is accepted, since a user may mean it, with a warning naming where it
// was written. `at` is the node the value came from; `typical` says what values of it look like.
void Plausible(Scene& s, const SceneNode* at, const std::string& key, Real v, Real lo, Real hi,
               const std::string& unit, const std::string& typical)
{
    if (v >= lo && v <= hi) return;
    std::ostringstream m;
    m << (at ? at->Where() : s.file) << ": " << key << " = " << v << (unit.empty() ? "" : " " + unit)
      << " lies outside [" << lo << ", " << hi << "]" << (unit.empty() ? "" : " " + unit) << " (" << typical
      << "); accepted, but check its value and unit (SI throughout)";
    s.warnings.push_back(m.str());
}

void ReadMaterials(const SceneReader& root, Scene& s)
{
    for (const auto& [name, r] : root.NamedMaps("materials"))
    {
        MaterialProps m;
        m.name = name;
        m.rigid = r.Bool("rigid", false);
        if (!m.rigid)
        {
            m.youngsModulus = r.Number("youngs_modulus", Range::Positive(), "Pa");
            m.poissonRatio = r.Number("poisson_ratio", {0, 0.5, false, true}, "");
            m.density = r.Number("density", Range::Positive(), "kg/m^3");
            Plausible(s, r.Node().Find("youngs_modulus"), r.Child("youngs_modulus"), m.youngsModulus, 1e3,
                      1e13, "Pa", "solids run from soft gels, about 1e4 Pa, to diamond, 1.2e12 Pa");
            Plausible(
                s, r.Node().Find("density"), r.Child("density"), m.density, 1, 1e9, "kg/m^3",
                "solids run from about 100 to 22 600 kg/m^3, and density scaling goes some decades higher");
        }
        else
        {
            // A rigid wall material still needs nu for E* (its 1/E term is zero anyway).
            m.poissonRatio = r.Number("poisson_ratio", {0, 0.5, false, true}, "", 0.0);
            m.density = r.Number("density", Range::NonNegative(), "kg/m^3", 0.0);
        }
        r.Finish();
        s.materials.push_back(m);
    }
}

bool KnownMaterial(const Scene& s, const std::string& name)
{
    for (const auto& m : s.materials)
        if (m.name == name) return true;
    return false;
}

std::string MaterialRef(const SceneReader& r, const std::string& key, const Scene& s)
{
    const std::string name = r.String(key);
    if (!KnownMaterial(s, name)) r.Error(key, "the name of a material under 'materials'");
    return name;
}

void ReadPairs(const SceneReader& root, Scene& s)
{
    for (const SceneReader& r : root.MapList("pairs"))
    {
        const SceneNode* names = r.Node().Find("materials");
        PairSpec p;
        if (names == nullptr || names->kind != SceneNode::Kind::Sequence || names->seq.size() != 2 ||
            names->seq[0].kind != SceneNode::Kind::Scalar || names->seq[1].kind != SceneNode::Kind::Scalar)
            r.Error("materials", "a list of two material names");
        r.Has("materials");
        p.a = names->seq[0].scalar;
        p.b = names->seq[1].scalar;
        if (!KnownMaterial(s, p.a) || !KnownMaterial(s, p.b))
            r.Error("materials", "two names of materials under 'materials'");
        p.props.restitution = r.Number("restitution", {0, 1, true, false}, "");
        p.props.staticFriction = r.Number("static_friction", Range::NonNegative(), "");
        p.props.rollingFriction = r.Number("rolling_friction", Range::NonNegative(), "");
        p.props.surfaceEnergy = r.Number("surface_energy", Range::NonNegative(), "J/m^2", 0.0);
        if (const SceneNode* g = r.Node().Find("surface_energy"))
            p.surfaceEnergyWhere = g->Where() + ": " + r.Child("surface_energy");
        for (const auto& [key, v] : {std::pair<const char*, Real>{"static_friction", p.props.staticFriction},
                                     {"rolling_friction", p.props.rollingFriction}})
            Plausible(s, r.Node().Find(key), r.Child(key), v, 0, 10, "",
                      "friction coefficients of granular contacts lie between 0 and about 1");
        Plausible(s, r.Node().Find("surface_energy"), r.Child("surface_energy"), p.props.surfaceEnergy, 0,
                  1e3, "J/m^2", "JKR surface energies of soils and powders are up to some tens of J/m^2");
        // The damping law's beta = ln e / sqrt(ln^2 e + pi^2) tends to -1 only logarithmically: a
        // head-on drop (chung_ooi_3_restitution.yaml) rebounds at 0.00093 for e = 1e-6 and 0.0011
        // for e = 1e-300, so a nominal e below 1e-3 is not the one a contact gets.
        Plausible(
            s, r.Node().Find("restitution"), r.Child("restitution"), p.props.restitution, 1e-3, 1, "",
            "the Hertz-Mindlin damping gives no rebound below about e = 0.001, whatever smaller e is set");
        r.Finish();
        s.pairs.push_back(p);
    }
}

constexpr const char* kRadiusTypical =
    "DEM spheres run from powders, about 1e-6 m, to boulders about two metres across";

void ReadTemplates(const SceneReader& root, Scene& s)
{
    for (const auto& [name, r] : root.NamedMaps("templates"))
    {
        TemplateSpec t;
        t.name = name;
        if (r.Has("chain"))
        {
            const SceneReader c = r.Map("chain");
            const int n = int(c.Integer("count", 1, 64));
            const Real radius = c.Number("radius", Range::Positive(), "m");
            Plausible(s, c.Node().Find("radius"), c.Child("radius"), radius, 1e-7, 1, "m", kRadiusTypical);
            const Real overlap = c.Number("overlap", {0, 2, false, true}, "fraction of the radius");
            c.Finish();
            const ClumpTemplate chain = MakeSphereChainTemplate(name, n, radius, overlap);
            t.spheres = chain.BodySpheres();
        }
        else
        {
            const SceneNode* list = r.Node().Find("spheres");
            r.Has("spheres");
            if (list == nullptr || list->kind != SceneNode::Kind::Sequence || list->seq.empty())
                r.Error("spheres", "a list of [x, y, z, r] spheres (m), or a 'chain' map");
            for (std::size_t k = 0; k < list->seq.size(); ++k)
            {
                const SceneNode& item = list->seq[k];
                const std::string path = r.Child("spheres") + "." + std::to_string(k);
                Require(item.kind == SceneNode::Kind::Sequence && item.seq.size() == 4,
                        DescribeAt(item, path, "[x, y, z, r] (m)"));
                Real v[4];
                for (int q = 0; q < 4; ++q)
                {
                    const bool ok = item.seq[q].kind == SceneNode::Kind::Scalar &&
                                    ParseNumberText(item.seq[q].scalar, v[q]) && std::isfinite(v[q]) &&
                                    (q < 3 || v[q] > 0);
                    Require(ok, DescribeAt(item.seq[q], path + "." + std::to_string(q),
                                           q < 3 ? "a finite coordinate (m)" : "a positive radius (m)"));
                }
                Plausible(s, &item.seq[3], path + ".3", v[3], 1e-7, 1, "m", kRadiusTypical);
                t.spheres.push_back({Vec3(v[0], v[1], v[2]), v[3]});
            }
        }
        r.Finish();
        s.templates.push_back(t);
    }
}

bool KnownTemplate(const Scene& s, const std::string& name)
{
    for (const auto& t : s.templates)
        if (t.name == name) return true;
    return false;
}

void ReadDistributions(const SceneReader& root, Scene& s)
{
    for (const auto& [name, r] : root.NamedMaps("distributions"))
    {
        DistributionSpec d;
        d.name = name;
        const std::string type = r.Choice("type", {"fixed", "normal", "discrete"});
        if (type == "normal")
        {
            d.scale.sigma = r.Number("sigma", Range::Positive(), "");
            d.scale.minScale = r.Number("min", Range::Positive(), "");
            d.scale.maxScale = r.Number("max", Range::Closed(d.scale.minScale, 1e6), "");
        }
        else if (type == "discrete")
        {
            d.scale.scales = r.NumberList("scales", Range::Positive(), "");
            d.scale.weights = r.NumberList("weights", Range::Positive(), "");
            if (d.scale.weights.size() != d.scale.scales.size())
                r.Error("weights", "one positive weight per entry of 'scales'");
            d.scale.minScale = d.scale.maxScale = 1;
        }
        r.Finish();
        s.distributions.push_back(d);
    }
}

Quat ReadOrientation(const SceneReader& r)
{
    if (!r.Has("orientation")) return Quat::Identity();
    const std::vector<Real> q = r.Numbers("orientation", 4, "unit quaternion w, x, y, z");
    const Quat out(q[0], q[1], q[2], q[3]);
    if (std::abs(out.norm() - 1) > 1e-6)
    {
        std::ostringstream what;
        what << "a unit quaternion [w, x, y, z] (norm within 1e-6 of 1; this one's norm is "
             << std::setprecision(10) << out.norm() << ")";
        r.Error("orientation", what.str());
    }
    return out.normalized();
}

void ReadParticles(const SceneReader& root, Scene& s)
{
    for (const SceneReader& r : root.MapList("particles"))
    {
        ParticleSpec p;
        p.templateName = r.String("template");
        if (!KnownTemplate(s, p.templateName))
            r.Error("template", "the name of a template under 'templates'");
        p.material = MaterialRef(r, "material", s);
        p.position = r.Vector("position", "m");
        p.orientation = ReadOrientation(r);
        p.velocity = r.Vector("velocity", "m/s", Vec3::Zero());
        p.angularVelocity = r.Vector("angular_velocity", "rad/s", Vec3::Zero());
        p.scale = r.Number("scale", Range::Positive(), "", 1.0);
        p.externalForce = r.Vector("external_force", "N", Vec3::Zero());
        p.record = r.Bool("record", false);
        r.Finish();
        s.particles.push_back(p);
    }
}

void ReadWalls(const SceneReader& root, Scene& s)
{
    std::set<std::string> names;
    for (const SceneReader& r : root.MapList("walls"))
    {
        WallSpec w;
        w.name = r.String("name");
        if (!names.insert(w.name).second) r.Error("name", "a wall name not used before");
        w.type = r.Choice("type", {"plane", "box", "mesh"});
        w.material = MaterialRef(r, "material", s);
        w.record = r.Bool("record", false);
        w.until = r.Number("until", Range::Positive(), "s", 0.0);
        if (w.type == "plane")
        {
            w.point = r.Vector("point", "m");
            w.normal = r.Vector("normal", "unit vector");
            // A huge vector's norm overflows: bring it to order one first, as its direction is all
            // that counts (normals of other sizes are used as given, so their bits stay).
            if (!std::isfinite(w.normal.norm())) w.normal /= w.normal.cwiseAbs().maxCoeff();
            if (w.normal.norm() < 1e-12) r.Error("normal", "a non-zero normal vector");
        }
        else if (w.type == "box")
        {
            w.lo = r.Vector("lo", "m");
            w.hi = r.Vector("hi", "m");
            if (!(w.hi.array() > w.lo.array()).all()) r.Error("hi", "a corner above 'lo' on every axis");
            w.openTop = r.Bool("open_top", false);
        }
        else
        {
            w.file = r.ExistingFile("file");
            w.position = r.Vector("position", "m", Vec3::Zero());
            w.meshScale = r.Number("scale", Range::Positive(), "m per mesh unit", 1.0);
        }
        r.Finish();
        s.walls.push_back(w);
    }
}

std::pair<Real, Real> ReadWindow(const SceneReader& r, const std::string& key, const std::string& unit)
{
    const std::vector<Real> w = r.Numbers(key, 2, unit);
    if (!(w[1] > w[0])) r.Error(key, "[from, to] with to > from (" + unit + ")");
    return {w[0], w[1]};
}

void ReadBed(const SceneReader& root, Scene& s)
{
    const SceneReader r = root.Map("bed");
    BedSpec b;
    b.file = r.Path("file");
    const SceneReader box = r.Map("box");
    b.lo = box.Vector("lo", "m");
    b.hi = box.Vector("hi", "m");
    if (!(b.hi.array() > b.lo.array()).all()) box.Error("hi", "a corner above 'lo' on every axis (m)");
    box.Finish();
    b.wallMaterial = MaterialRef(r, "wall_material", s);
    b.templateName = r.String("template");
    if (!KnownTemplate(s, b.templateName)) r.Error("template", "the name of a template under 'templates'");
    b.material = MaterialRef(r, "material", s);
    b.distribution = r.String("distribution", "");
    if (!b.distribution.empty())
    {
        bool found = false;
        for (const auto& d : s.distributions)
            found |= d.name == b.distribution;
        if (!found) r.Error("distribution", "the name of a distribution under 'distributions'");
    }
    b.fillHeight = r.Number("fill_height", Range::Positive(), "m");
    b.blocks = int(r.Integer("blocks", 1, 100, 1));
    b.layers = int(r.Integer("layers", 1, 1000, 1));
    b.blockSettleTime = r.Number("block_settle_time", Range::NonNegative(), "s", 0.0);
    if ((b.blocks > 1 || b.layers > 1) && b.blockSettleTime <= 0)
        r.Error("block_settle_time",
                "a settling time > 0 (s) for each layer of the block when blocks or layers > 1");
    b.maxSettleTime = r.Number("max_settle_time", Range::Positive(), "s");
    b.kineticEnergy = r.Number("kinetic_energy", Range::Positive(), "J");
    b.timeStepFraction = r.Number("time_step_fraction", {0, 1, true, false}, "of the Rayleigh step", 0.2);
    b.seed = std::uint64_t(r.Integer("seed", 0, 1L << 62, 1));
    r.Finish();
    // What a run does with the bin is not part of the bed, so it has its own top-level key.
    if (root.Has("bin_release"))
    {
        const SceneReader run = root.Map("bin_release");
        b.removeSide = run.Choice("side", {"x_lo", "x_hi", "y_lo", "y_hi"});
        b.removeAt = run.Number("time", Range::NonNegative(), "s");
        run.Finish();
    }
    // What the bed is, not where it is stored: a saved bed moved or shared keeps matching.
    // Gravity shapes the settled bed (a tilted one for slopes), so it is part of what the bed is.
    SceneNode section = r.Node();
    std::erase_if(section.map, [](const auto& kv) { return kv.first == "file"; });
    SceneNode g;
    g.kind = SceneNode::Kind::Scalar;
    std::ostringstream gs;
    gs.precision(17);
    gs << s.gravity.x() << " " << s.gravity.y() << " " << s.gravity.z();
    g.scalar = gs.str();
    section.map.emplace_back("gravity", g);
    // Everything else that shapes the settled bed: its two materials, the pairs among them, its
    // template and size distribution, and the contact law. A bed settled under other values is
    // another bed (a changed friction packs differently), so it does not match.
    const SceneNode& top = root.Node();
    SceneNode materials;
    materials.kind = SceneNode::Kind::Map;
    for (const std::string& name : {b.material, b.wallMaterial})
        if (const SceneNode* m = top.Find("materials") ? top.Find("materials")->Find(name) : nullptr)
            if (!materials.Find(name)) materials.map.emplace_back(name, *m);
    section.map.emplace_back("shaped_by_materials", materials);
    SceneNode pairs;
    pairs.kind = SceneNode::Kind::Sequence;
    if (const SceneNode* list = top.Find("pairs"))
        for (const SceneNode& p : list->seq)
            if (const SceneNode* names = p.Find("materials"); names && names->seq.size() == 2)
            {
                const auto in = [&](const SceneNode& n)
                { return n.scalar == b.material || n.scalar == b.wallMaterial; };
                if (in(names->seq[0]) && in(names->seq[1])) pairs.seq.push_back(p);
            }
    section.map.emplace_back("shaped_by_pairs", pairs);
    if (const SceneNode* t = top.Find("templates") ? top.Find("templates")->Find(b.templateName) : nullptr)
        section.map.emplace_back("shaped_by_template", *t);
    if (!b.distribution.empty())
        if (const SceneNode* d =
                top.Find("distributions") ? top.Find("distributions")->Find(b.distribution) : nullptr)
            section.map.emplace_back("shaped_by_distribution", *d);
    if (const SceneNode* c = top.Find("contact_model"))
        section.map.emplace_back("shaped_by_contact_model", *c);
    b.sectionText = EmitScene(section);
    s.bed = b;
}

void ReadWheel(const SceneReader& root, Scene& s)
{
    const SceneReader r = root.Map("wheel");
    WheelSpec w;
    w.mesh = r.ExistingFile("mesh");
    w.meshScale = r.Number("mesh_scale", Range::Positive(), "", 1.0);
    w.material = MaterialRef(r, "material", s);
    w.radius = r.Number("radius", Range::Positive(), "m");
    w.width = r.Number("width", Range::Positive(), "m");
    w.radiusWhere = r.Node().Find("radius")->Where() + ": " + r.Child("radius");
    w.widthWhere = r.Node().Find("width")->Where() + ": " + r.Child("width");
    if (r.Has("mass") == r.Has("density"))
        root.Error("wheel", "exactly one of 'mass' (kg) and 'density' (kg/m^3)");
    w.mass = r.Number("mass", Range::Positive(), "kg", 0.0);
    w.density = r.Number("density", Range::Positive(), "kg/m^3", 0.0);
    if (r.Has("inertia"))
    {
        const SceneNode* n = r.Node().Find("inertia");
        if (n->kind == SceneNode::Kind::Scalar)
            w.inertiaFrom = r.Choice("inertia", {"cylinder", "mesh"});
        else
        {
            w.inertia = r.Vector("inertia", "kg m^2: principal moments about x, y (axle), z");
            if (!(w.inertia.array() > 0).all())
                r.Error("inertia", "three positive moments (kg m^2), 'cylinder' or 'mesh'");
            w.inertiaFrom = "given";
        }
    }
    if (w.density > 0 && w.inertiaFrom == "cylinder" && !r.Has("inertia"))
        w.inertiaFrom = "mesh"; // a density means the mesh's own solid
    w.startX = r.Number("start_x", Range::Any(), "m");
    w.clearance = r.Number("clearance", Range::Any(), "m");
    if (r.Has("clearance_from"))
        w.clearGrains = r.Choice("clearance_from", {"surface", "grains"}) == "grains";
    w.maxMotorTorque = r.Number("max_motor_torque", Range::Positive(), "N m", 1e5);
    const SceneReader d = r.Map("driver");
    w.driver = d.String("name");
    w.driverWhere = d.Node().Find("name")->Where();
    if (d.Has("settings")) w.driverSettings = d.ScalarMap("settings");
    if (d.Has("library")) w.driverLibrary = d.ExistingFile("library");
    d.Finish();
    r.Finish();
    if (!s.bed) root.Error("wheel", "a 'bed' section as well (the wheel rig runs on a bed)");
    s.wheel = w;
}

void ReadBodies(const SceneReader& root, Scene& s)
{
    if (root.Has("ground"))
    {
        const SceneReader g = root.Map("ground");
        GroundSpec gs;
        gs.mesh = g.ExistingFile("mesh");
        gs.position = g.Vector("position", "m", Vec3::Zero());
        gs.friction = g.Number("friction", Range::NonNegative(), "");
        g.Finish();
        s.ground = gs;
    }
    std::set<std::string> names = {"world"};
    if (root.Has("bodies"))
        for (const SceneReader& r : root.MapList("bodies"))
        {
            BodySpec b;
            b.name = r.String("name");
            if (!names.insert(b.name).second) r.Error("name", "a body name not used before (nor 'world')");
            if (r.Has("mesh")) b.mesh = r.ExistingFile("mesh");
            if (r.Has("mass") == r.Has("density"))
                r.Error("mass", "exactly one of 'mass' (kg) and 'density' (kg/m^3)");
            b.mass = r.Number("mass", Range::Positive(), "kg", 0.0);
            b.density = r.Number("density", Range::Positive(), "kg/m^3", 0.0);
            if (r.Has("inertia"))
            {
                b.inertia = r.Vector("inertia", "kg m^2");
                if (!(b.inertia.array() > 0).all())
                    r.Error("inertia", "three positive principal moments (kg m^2)");
            }
            if ((b.density > 0 || !r.Has("inertia")) && b.mesh.empty())
                r.Error("mesh",
                        "a closed mesh (the mass properties come from it without 'mass' and 'inertia')");
            b.position = r.Vector("position", "m");
            b.orientation = ReadOrientation(r);
            b.velocity = r.Vector("velocity", "m/s", Vec3::Zero());
            b.angularVelocity = r.Vector("angular_velocity", "rad/s", Vec3::Zero());
            if (r.Has("soil_material"))
            {
                b.soilMaterial = MaterialRef(r, "soil_material", s);
                if (b.mesh.empty()) r.Error("mesh", "a mesh: the particles touch a body through its mesh");
            }
            if (r.Has("shape"))
            {
                const SceneReader sh = r.Map("shape");
                b.shape = sh.Choice("type", {"none", "box", "sphere", "cylinder", "convex"});
                if (b.shape == "box") b.halfExtents = sh.Vector("half_extents", "m");
                if (b.shape == "sphere" || b.shape == "cylinder")
                    b.radius = sh.Number("radius", Range::Positive(), "m");
                if (b.shape == "cylinder") b.halfWidth = sh.Number("half_width", Range::Positive(), "m");
                if (b.shape == "convex" && b.mesh.empty())
                    sh.Error("type", "a body 'mesh' for a convex shape");
                b.friction = sh.Number("friction", Range::NonNegative(), "", 0.8);
                sh.Finish();
            }
            b.wheelRadius = r.Number("wheel_radius", Range::Positive(), "m", 0.0);
            r.Finish();
            s.bodies.push_back(b);
        }
    if (root.Has("joints"))
        for (const SceneReader& r : root.MapList("joints"))
        {
            JointSpec j;
            j.name = r.String("name");
            j.type = r.Choice("type", {"revolute", "prismatic", "fixed"});
            j.a = r.String("a");
            j.b = r.String("b");
            if (!names.count(j.a)) r.Error("a", "the name of a body under 'bodies', or 'world'");
            if (!names.count(j.b) || j.b == "world") r.Error("b", "the name of a body under 'bodies'");
            j.anchor = r.Vector("anchor", "m");
            j.axis = r.Vector("axis", "unit vector", Vec3::UnitY());
            if (j.axis.norm() < 1e-12) r.Error("axis", "a non-zero axis");
            if (j.type == "prismatic")
            {
                j.stiffness = r.Number("stiffness", Range::NonNegative(), "N/m", 0.0);
                j.damping = r.Number("damping", Range::NonNegative(), "N s/m", 0.0);
            }
            if (r.Has("driver"))
            {
                if (j.type != "revolute") r.Error("driver", "a revolute joint (drivers turn axles)");
                const SceneReader d = r.Map("driver");
                j.driver = d.String("name");
                j.driverWhere = d.Node().Find("name")->Where();
                if (d.Has("settings")) j.driverSettings = d.ScalarMap("settings");
                if (d.Has("library")) j.driverLibrary = d.ExistingFile("library");
                d.Finish();
            }
            r.Finish();
            s.joints.push_back(j);
        }
    if (!s.bodies.empty() && s.wheel)
        root.Error("bodies", "either 'bodies' (a vehicle) or the 'wheel' rig, not both");
}

void ReadSolver(const SceneReader& root, Scene& s)
{
    const SceneReader r = root.Map("solver");
    SolverSpec& v = s.solver;
    if (r.Has("time_step") == r.Has("rayleigh_fraction"))
        root.Error("solver", "exactly one of 'time_step' (s) and 'rayleigh_fraction'");
    v.timeStep = r.Number("time_step", Range::Positive(), "s", 0.0);
    v.rayleighFraction = r.Number("rayleigh_fraction", {0, 1, true, false}, "", 0.0);
    if (r.Has("end_time") == r.Has("end_wheel_x"))
        root.Error("solver", "exactly one of 'end_time' (s) and 'end_wheel_x' (m)");
    v.endTime = r.Number("end_time", Range::Positive(), "s", 0.0);
    if (r.Has("end_wheel_x"))
    {
        if (!s.wheel) r.Error("end_wheel_x", "a scene with a 'wheel' section");
        v.endWheelX = r.Number("end_wheel_x", Range::Any(), "m");
        // A travel end still needs a time limit, so a stuck wheel cannot run forever.
        v.endTime = r.Number("max_time", Range::Positive(), "s");
    }
    v.threads = int(r.Integer("threads", 0, 1024, 0));
    v.soilSubsteps = r.Integer("soil_substeps", 1, 100000, 1);
    if (const SceneNode* n = r.Node().Find("soil_substeps")) v.soilSubstepsWhere = n->Where();
    v.skin = r.Number("skin", Range::NonNegative(), "m", 0.0);
    v.maxInitialOverlap = r.Number("max_initial_overlap", Range::NonNegative(), "", 0.1);
    v.maxSpeed = r.Number("max_speed", Range::NonNegative(), "m/s", -1.0);
    v.maxOverlap = r.Number("max_overlap", Range::NonNegative(), "", 1.0);
    v.maxEnergyGain = r.Number("max_energy_gain", Range::NonNegative(), "", 1.0);
    // On for a wheel rig (its soil far ahead of and behind the wheel is at rest), off otherwise.
    ActiveRegionSettings& a = v.activeRegion;
    a.enabled = s.wheel.has_value();
    if (r.Has("active_region"))
    {
        const SceneReader ar = r.Map("active_region");
        a.enabled = ar.Bool("enabled", true);
        a.margin = ar.Number("margin", Range::NonNegative(), "m", a.margin);
        a.restSpeed = ar.Number("rest_speed", Range::Positive(), "m/s", a.restSpeed);
        a.restForce = ar.Number("rest_force", Range::Positive(), "", a.restForce);
        a.restTime = ar.Number("rest_time", Range::NonNegative(), "s", a.restTime);
        ar.Finish();
    }
    // `axle` (a wheel rig) or a point [x, y, z] in m.
    const SceneNode* origin = r.Node().Find("rigid_origin");
    if (origin && origin->kind == SceneNode::Kind::Scalar)
    {
        v.rigidOriginAtAxle = r.Choice("rigid_origin", {"axle"}) == "axle";
        if (!s.wheel) r.Error("rigid_origin", "a point [x, y, z] in m ('axle' needs a 'wheel' section)");
    }
    else if (origin)
        v.rigidOrigin = r.Vector("rigid_origin", "m");
    else
        v.rigidOriginAtAxle = s.wheel.has_value(); // a wheel's sinkage needs its height resolved
    r.Finish();
}

void ReadOutput(const SceneReader& root, Scene& s)
{
    OutputSpec& o = s.output;
    if (!root.Has("output")) return;
    const SceneReader r = root.Map("output");
    o.timeseriesEvery = r.Integer("timeseries_every", 1, 1L << 40, 100);
    o.flushEvery = r.Integer("flush_every", 1, 1L << 40, 10);
    o.snapshotEvery = r.Integer("snapshot_every", 0, 1L << 40, 0);
    o.checkpointEvery = r.Integer("checkpoint_every", 0, 1L << 40, 0);
    if (r.Has("summary"))
    {
        const SceneReader w = r.Map("summary");
        if (w.Has("wheel_x") == w.Has("time"))
            r.Error("summary", "exactly one of 'time' or 'wheel_x' windows");
        o.windowBy = w.Has("wheel_x") ? "wheel_x" : "time";
        if (o.windowBy == "wheel_x" && !s.wheel) w.Error("wheel_x", "a scene with a 'wheel' section");
        std::tie(o.windowLo, o.windowHi) = ReadWindow(w, o.windowBy, o.windowBy == "time" ? "s" : "m");
        w.Finish();
    }
    r.Finish();
}

void ReadExpects(const SceneReader& root, Scene& s)
{
    for (const SceneReader& r : root.MapList("expect"))
    {
        ExpectSpec e;
        e.where = r.Node().Where();
        e.name = r.String("name");
        e.quantity = r.String("quantity");
        e.stat = r.Choice("stat", {"mean", "max", "min", "final", "initial", "std", "duration"});
        if (r.Has("time") && r.Has("wheel_x"))
            r.Error("wheel_x", "at most one of 'time' and 'wheel_x' windows");
        if (r.Has("time") || r.Has("wheel_x"))
        {
            e.windowBy = r.Has("time") ? "time" : "wheel_x";
            std::tie(e.windowLo, e.windowHi) = ReadWindow(r, e.windowBy, e.windowBy == "time" ? "s" : "m");
        }
        e.value = r.Number("value", Range::Any(), "");
        if (!r.Has("tolerance") && !r.Has("absolute_tolerance"))
            r.Error("tolerance", "'tolerance' (relative) and/or 'absolute_tolerance'");
        e.tolerance = r.Number("tolerance", Range::NonNegative(), "relative", 0.0);
        e.absoluteTolerance = r.Number("absolute_tolerance", Range::NonNegative(), "", 0.0);
        r.Finish();
        s.expects.push_back(e);
    }
}
} // namespace

namespace
{
// Every pair of materials that can meet needs its interaction: each particle material with every
// particle material and with the material of every wall, the bin, the wheel and each soil-coupled
// body (as LIGGGHTS and EDEM require). Checked here, as the engine finds a missing one only at the
// first contact of the pair, part way through a run.
void RequirePairs(const Scene& s)
{
    std::vector<std::pair<std::string, std::string>> grains, solids; // material, the key using it
    auto use = [](auto& list, const std::string& material, const std::string& key)
    {
        for (const auto& [m, k] : list)
            if (m == material) return;
        list.emplace_back(material, key);
    };
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        use(grains, s.particles[i].material, "particles." + std::to_string(i) + ".material");
    if (s.bed) use(grains, s.bed->material, "bed.material");
    solids = grains;
    for (std::size_t k = 0; k < s.walls.size(); ++k)
        use(solids, s.walls[k].material, "walls." + std::to_string(k) + ".material");
    if (s.bed) use(solids, s.bed->wallMaterial, "bed.wall_material");
    if (s.wheel) use(solids, s.wheel->material, "wheel.material");
    for (std::size_t k = 0; k < s.bodies.size(); ++k)
        if (!s.bodies[k].soilMaterial.empty())
            use(solids, s.bodies[k].soilMaterial, "bodies." + std::to_string(k) + ".soil_material");
    for (const auto& [a, ka] : grains)
        for (const auto& [b, kb] : solids)
        {
            const bool found = std::any_of(s.pairs.begin(), s.pairs.end(),
                                           [&](const PairSpec& p)
                                           { return (p.a == a && p.b == b) || (p.a == b && p.b == a); });
            Require(found, s.file, ": pairs: no entry for materials '", a, "' (", ka, ") and '", b, "' (", kb,
                    "), which can meet; add {materials: [", a, ", ", b,
                    "], restitution: ..., static_friction: ..., rolling_friction: ...}");
        }
}
} // namespace

Scene ReadScene(const SceneNode& tree, const std::string& file)
{
    Scene s;
    s.file = file;
    const SceneReader root(tree, "");
    const long version = root.Integer("grit", 1, 1000);
    if (version != kSceneFormatVersion)
        root.Error("grit",
                   "format version " + std::to_string(kSceneFormatVersion) + " (this grit reads no other)");
    root.Has("variables");
    s.gravity = root.Vector("gravity", "m/s^2", Vec3(0, 0, -9.81));
    Plausible(s, root.Node().Find("gravity"), "|gravity|", s.gravity.stableNorm(), 0, 1e4, "m/s^2",
              "9.81 m/s^2 on Earth, 1.62 on the Moon, a geotechnical centrifuge some hundreds of g");
    if (root.Has("periodic"))
    {
        const SceneReader p = root.Map("periodic");
        const SceneNode* axes = p.Node().Find("axes");
        p.Has("axes");
        if (axes == nullptr || axes->kind != SceneNode::Kind::Sequence || axes->seq.empty())
            p.Error("axes", "a list of axes among x, y");
        for (const auto& a : axes->seq)
        {
            const int k = a.scalar == "x" ? 0 : a.scalar == "y" ? 1 : -1;
            Require(k >= 0, DescribeAt(a, p.Child("axes"), "x or y"));
            s.periodic[k] = true;
        }
        s.periodicLo = p.Vector("lo", "m");
        s.periodicHi = p.Vector("hi", "m");
        p.Finish();
    }
    ReadMaterials(root, s);
    if (root.Has("pairs")) ReadPairs(root, s);
    if (root.Has("templates")) ReadTemplates(root, s);
    if (root.Has("distributions")) ReadDistributions(root, s);
    {
        const SceneReader m = root.Map("contact_model");
        s.contactModel = m.String("name");
        s.contactModelWhere = m.Node().Find("name")->Where();
        if (m.Has("settings")) s.contactSettings = m.ScalarMap("settings");
        if (m.Has("library")) s.pluginLibrary = m.ExistingFile("library");
        m.Finish();
    }
    if (root.Has("particles")) ReadParticles(root, s);
    if (root.Has("walls")) ReadWalls(root, s);
    if (root.Has("bed")) ReadBed(root, s);
    if (!s.bed && root.Has("bin_release"))
        root.Error("bin_release", "a scene with a 'bed' (it opens a side of the bin)");
    if (root.Has("wheel")) ReadWheel(root, s);
    ReadBodies(root, s);
    ReadSolver(root, s);
    ReadOutput(root, s);
    // Records, snapshots and checkpoints fall between coupled steps, which are soil_substeps soil
    // steps long: their intervals must be multiples of it.
    if (s.solver.soilSubsteps > 1)
        for (const auto& [key, every] :
             {std::pair<const char*, long>{"timeseries_every", s.output.timeseriesEvery},
              {"snapshot_every", s.output.snapshotEvery},
              {"checkpoint_every", s.output.checkpointEvery}})
            if (every % s.solver.soilSubsteps != 0)
                Fail(s.solver.soilSubstepsWhere, ": solver.soil_substeps = ", s.solver.soilSubsteps,
                     ": output.", key, " = ", every,
                     " steps is not a multiple of it (records, snapshots and checkpoints fall "
                     "between coupled steps); give output.",
                     key, " a multiple of ", s.solver.soilSubsteps);
    if (root.Has("expect")) ReadExpects(root, s);
    root.Finish();
    if (s.particles.empty() && !s.bed && s.bodies.empty())
        root.Error("particles", "'particles', a 'bed' or 'bodies' (a scene needs something to move)");
    RequirePairs(s);
    s.resolvedText = EmitScene(tree);
    return s;
}

Scene LoadScene(const std::string& path, const std::vector<std::string>& overrides, bool loadPlugins)
{
    SceneNode tree = LoadSceneFile(path);
    for (const auto& o : overrides)
        ApplyOverride(tree, o);
    SubstituteVariables(tree);
    Scene s = ReadScene(tree, path);
    ValidatePlugins(s, loadPlugins);
    for (const std::string& w : s.warnings)
        Log(LogLevel::Warning, w);
    return s;
}

} // namespace grit
