// The Python module grit._grit: the public API (include/grit/) for Python, arrays as numpy.
// Vectors are any 3-sequence (m, m/s, rad/s, N); quaternions (w, x, y, z). python/grit/__init__.py
// re-exports it with the result-file reader.
#include <grit/grit.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>

namespace py = pybind11;
using Arr3 = std::array<double, 3>;
using Arr4 = std::array<double, 4>;

namespace
{

grit::Vector3 V(const Arr3& a)
{
    return {a[0], a[1], a[2]};
}
grit::Quaternion Q(const Arr4& a)
{
    return {a[0], a[1], a[2], a[3]};
}
py::array_t<double> A(const grit::Vector3& v)
{
    return py::array_t<double>(3, &v.x);
}

/// An (n, 3) array of vectors.
py::array_t<double> A(const std::vector<grit::Vector3>& v)
{
    py::array_t<double> out({py::ssize_t(v.size()), py::ssize_t(3)});
    auto m = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < v.size(); ++i)
        m(i, 0) = v[i].x, m(i, 1) = v[i].y, m(i, 2) = v[i].z;
    return out;
}

py::dict State(const grit::BodyState& s)
{
    py::dict d;
    d["position"] = A(s.position);
    d["orientation"] = py::array_t<double>(4, &s.orientation.w);
    d["velocity"] = A(s.velocity);
    d["angular_velocity"] = A(s.angularVelocity);
    return d;
}

grit::Mesh MeshFrom(py::array_t<double, py::array::c_style | py::array::forcecast> vertices,
                    py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> triangles)
{
    if (vertices.ndim() != 2 || vertices.shape(1) != 3)
        throw grit::Error("vertices: expected an (n, 3) array (m)");
    if (triangles.ndim() != 2 || triangles.shape(1) != 3)
        throw grit::Error("triangles: expected an (m, 3) array of vertex indices");
    grit::Mesh m;
    auto v = vertices.unchecked<2>();
    for (py::ssize_t i = 0; i < v.shape(0); ++i)
        m.vertices.push_back({v(i, 0), v(i, 1), v(i, 2)});
    auto t = triangles.unchecked<2>();
    for (py::ssize_t i = 0; i < t.shape(0); ++i)
    {
        std::array<std::uint32_t, 3> f{};
        for (int k = 0; k < 3; ++k)
        {
            if (t(i, k) < 0 || t(i, k) >= v.shape(0))
                throw grit::Error("triangles: a vertex index out of range");
            f[k] = std::uint32_t(t(i, k));
        }
        m.triangles.push_back(f);
    }
    return m;
}

} // namespace

PYBIND11_MODULE(_grit, m)
{
    m.doc() = "grit: granular soil (DEM) a Python program drives, SI units";
    m.attr("__version__") = grit::LibraryVersion();
    py::register_exception<grit::Error>(m, "Error", PyExc_RuntimeError);

    py::class_<grit::MaterialHandle>(m, "MaterialHandle");
    py::class_<grit::TemplateHandle>(m, "TemplateHandle");
    py::class_<grit::WallHandle>(m, "WallHandle");
    py::class_<grit::BodyHandle>(m, "BodyHandle");

    m.def(
        "read_mesh",
        [](const std::string& path, double scale)
        {
            const grit::Mesh mesh = grit::ReadMesh(path, scale);
            py::array_t<std::uint32_t> tri({py::ssize_t(mesh.triangles.size()), py::ssize_t(3)});
            auto t = tri.mutable_unchecked<2>();
            for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    t(i, k) = mesh.triangles[i][k];
            return py::make_tuple(A(mesh.vertices), tri);
        },
        py::arg("path"), py::arg("scale") = 1.0, "(vertices (n, 3) m, triangles (m, 3)) of a mesh file");

    m.def(
        "run_scene",
        [](const std::string& scene, const std::string& out, const std::vector<std::string>& overrides,
           int threads, bool replace, const std::string& resume)
        {
            grit::RunRequest r{scene, overrides, out, threads, replace, resume};
            grit::RunReport rep;
            {
                py::gil_scoped_release release;
                rep = grit::RunScene(r);
            }
            py::dict d;
            d["exit_code"] = rep.exitCode;
            d["result"] = rep.resultPath;
            d["steps"] = rep.steps;
            d["wall_seconds"] = rep.wallSeconds;
            d["state_hash"] = rep.stateHash;
            return d;
        },
        py::arg("scene"), py::arg("out_dir") = "", py::arg("overrides") = std::vector<std::string>{},
        py::arg("threads") = 0, py::arg("replace") = false, py::arg("resume") = "",
        "runs a scene file as `grit run` does; returns exit_code, result (path), steps, wall_seconds");

    py::class_<grit::Soil>(m, "Soil")
        .def(py::init(
                 [](const Arr3& gravity, double timeStep, double fraction, int threads,
                    const std::string& model, const std::string& library,
                    const std::map<std::string, std::string>& settings)
                 {
                     grit::SoilSettings s;
                     s.gravity = V(gravity);
                     s.timeStep = timeStep;
                     s.rayleighFraction = fraction;
                     s.threads = threads;
                     s.contactModel = model;
                     s.pluginLibrary = library;
                     s.contactSettings.assign(settings.begin(), settings.end());
                     return grit::Soil(s);
                 }),
             py::arg("gravity") = Arr3{0, 0, -9.81}, py::arg("time_step") = 0.0,
             py::arg("rayleigh_fraction") = 0.2, py::arg("threads") = 1,
             py::arg("contact_model") = "hertz_mindlin", py::arg("plugin_library") = "",
             py::arg("contact_settings") = std::map<std::string, std::string>{})
        .def_static("from_scene", &grit::Soil::FromScene, py::arg("path"),
                    py::arg("overrides") = std::vector<std::string>{},
                    "the soil of a scene file (bed included), without its wheel or bodies")
        .def(
            "add_material",
            [](grit::Soil& s, const std::string& name, double density, double E, double nu, bool rigid) {
                return s.AddMaterial({name, density, E, nu, rigid});
            },
            py::arg("name"), py::arg("density") = 0.0, py::arg("youngs_modulus") = 0.0,
            py::arg("poisson_ratio") = 0.0, py::arg("rigid") = false)
        .def("find_material", &grit::Soil::FindMaterial)
        .def(
            "set_pair",
            [](grit::Soil& s, grit::MaterialHandle a, grit::MaterialHandle b, double e, double mus,
               double mur, double gamma) {
                s.SetPair(a, b, {e, mus, mur, gamma});
            },
            py::arg("a"), py::arg("b"), py::arg("restitution"), py::arg("static_friction"),
            py::arg("rolling_friction") = 0.0, py::arg("surface_energy") = 0.0)
        .def("add_sphere_template", &grit::Soil::AddSphereTemplate, py::arg("radius"))
        .def(
            "add_clump_template",
            [](grit::Soil& s, const std::vector<Arr3>& centres, const std::vector<double>& radii)
            {
                std::vector<grit::Vector3> c;
                for (const auto& x : centres)
                    c.push_back(V(x));
                return s.AddClumpTemplate(c, radii);
            },
            py::arg("centres"), py::arg("radii"))
        .def(
            "add_particle",
            [](grit::Soil& s, grit::TemplateHandle t, grit::MaterialHandle mat, const Arr3& x, const Arr4& q,
               const Arr3& v) { return s.AddParticle(t, mat, V(x), Q(q), V(v)); },
            py::arg("template"), py::arg("material"), py::arg("position"),
            py::arg("orientation") = Arr4{1, 0, 0, 0}, py::arg("velocity") = Arr3{0, 0, 0})
        .def(
            "add_plane",
            [](grit::Soil& s, const Arr3& p, const Arr3& n, grit::MaterialHandle mat)
            { return s.AddPlane(V(p), V(n), mat); },
            py::arg("point"), py::arg("normal"), py::arg("material"))
        .def(
            "add_body",
            [](grit::Soil& s, py::array_t<double> vertices, py::array_t<std::int64_t> triangles,
               grit::MaterialHandle mat) { return s.AddBody(MeshFrom(vertices, triangles), mat); },
            py::arg("vertices"), py::arg("triangles"), py::arg("material"),
            "a rigid body's surface in its body frame; the host moves it with set_body_state")
        .def("remove_body", &grit::Soil::RemoveBody)
        .def(
            "set_body_state",
            [](grit::Soil& s, grit::BodyHandle b, const Arr3& x, const Arr4& q, const Arr3& v, const Arr3& w)
            {
                s.SetBodyState(b, {V(x), Q(q), V(v), V(w)});
            },
            py::arg("body"), py::arg("position"), py::arg("orientation") = Arr4{1, 0, 0, 0},
            py::arg("velocity") = Arr3{0, 0, 0}, py::arg("angular_velocity") = Arr3{0, 0, 0})
        .def("body_state", [](const grit::Soil& s, grit::BodyHandle b) { return State(s.GetBodyState(b)); })
        .def(
            "body_wrench",
            [](const grit::Soil& s, grit::BodyHandle b)
            {
                const grit::Wrench w = s.BodyWrench(b);
                return py::make_tuple(A(w.force), A(w.torque));
            },
            "(force N, torque N m about the body's origin), averaged over the last advance")
        .def(
            "advance",
            [](grit::Soil& s, double t)
            {
                py::gil_scoped_release release;
                s.Advance(t);
            },
            py::arg("duration"))
        .def(
            "step",
            [](grit::Soil& s, std::size_t n)
            {
                py::gil_scoped_release release;
                s.Step(n);
            },
            py::arg("steps") = 1)
        .def("set_threads", &grit::Soil::SetThreads)
        .def_property_readonly("time", &grit::Soil::Time)
        .def_property_readonly("time_step", &grit::Soil::TimeStep)
        .def_property_readonly("step_count", &grit::Soil::StepCount)
        .def_property_readonly("particle_count", &grit::Soil::ParticleCount)
        .def_property_readonly("kinetic_energy", &grit::Soil::KineticEnergy)
        .def_property_readonly("state_hash", &grit::Soil::StateHash)
        .def("particles",
             [](const grit::Soil& s)
             {
                 const grit::ParticleState p = s.Particles();
                 py::dict d;
                 d["id"] = py::array_t<std::uint64_t>(p.id.size(), p.id.data());
                 d["position"] = A(p.position);
                 d["velocity"] = A(p.velocity);
                 d["angular_velocity"] = A(p.angularVelocity);
                 py::array_t<double> q({py::ssize_t(p.orientation.size()), py::ssize_t(4)});
                 auto qm = q.mutable_unchecked<2>();
                 for (std::size_t i = 0; i < p.orientation.size(); ++i)
                     qm(i, 0) = p.orientation[i].w, qm(i, 1) = p.orientation[i].x,
                           qm(i, 2) = p.orientation[i].y, qm(i, 3) = p.orientation[i].z;
                 d["orientation"] = q;
                 d["sphere_position"] = A(p.spherePosition);
                 d["sphere_radius"] = py::array_t<double>(p.sphereRadius.size(), p.sphereRadius.data());
                 d["sphere_owner"] = py::array_t<std::uint32_t>(p.sphereOwner.size(), p.sphereOwner.data());
                 return d;
             });
}
