// The scene's wheel body: mass from a density and the mesh's volume, inertia from the mesh or given.
#include "SceneFiles.h"
#include "core/Error.h"
#include "rigid/MeshImport.h"
#include "rigid/MeshMass.h"
#include "scene/SceneBuild.h"
#include "scene/Simulation.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

using namespace grit;
using namespace grit::test;

TEST_CASE("A wheel given by density gets the mass of its mesh's solid", "[scene]")
{
    const auto dir = ScratchDir("wheel-density");
    const std::string scene = GRIT_SOURCE_DIR "/tests/data/tiny_rig.yaml";
    const std::vector<std::string> common = {"variables.bed_dir=" + (dir / "beds").string(), "wheel.mass=~"};
    std::vector<std::string> o = common;
    o.push_back("wheel.density=500");
    Simulation sim(LoadScene(scene, o));
    const MeshMass m = ComputeMeshMass(LoadMesh(GRIT_SOURCE_DIR "/meshes/wheel_smooth.obj"), "wheel");
    CHECK(sim.Rigid()->Mass(sim.Rig()->Wheel()) == Approx(500 * m.volume).epsilon(1e-6));

    o = common;
    o.insert(o.end(), {"wheel.density=500", "wheel.inertia=[1, 2, 3]"});
    CHECK_NOTHROW(Simulation(LoadScene(scene, o)));
    o = common;
    CHECK_THROWS_WITH(LoadScene(scene, o), Catch::Contains("exactly one of 'mass'"));
    o = common;
    o.insert(o.end(), {"wheel.density=500", "wheel.inertia=[1, -2, 3]"});
    CHECK_THROWS_WITH(LoadScene(scene, o), Catch::Contains("wheel.inertia"));
}

TEST_CASE(
    "solver.rigid_origin: axle (the default with a wheel) puts Bullet's origin at the wheel's start height",
    "[scene]")
{
    const auto dir = ScratchDir("wheel-origin");
    const std::string scene = GRIT_SOURCE_DIR "/tests/data/tiny_rig.yaml";
    const std::string beds = "variables.bed_dir=" + (dir / "beds").string();
    Simulation plain(LoadScene(scene, {beds, "solver.rigid_origin=[0, 0, 0]"}));
    CHECK(plain.Rigid()->Origin() == Vec3::Zero());
    // The default with a wheel is the axle.
    CHECK(Simulation(LoadScene(scene, {beds})).Rigid()->Origin() ==
          Simulation(LoadScene(scene, {beds, "solver.rigid_origin=axle"})).Rigid()->Origin());
    Simulation axle(LoadScene(scene, {beds, "solver.rigid_origin=axle"}));
    const Vec3 o = axle.Rigid()->Origin();
    const Vec3 x = axle.Rigid()->Position(axle.Rig()->Wheel());
    CHECK(o.x() == 0.0);
    CHECK(o.y() == 0.0);
    // The wheel starts at the origin's height, so Bullet holds its height as 0 exactly.
    CHECK(x.z() == o.z());
    CHECK(x.z() == Approx(plain.Rigid()->Position(plain.Rig()->Wheel()).z()).epsilon(1e-7));
    Simulation point(LoadScene(scene, {beds, "solver.rigid_origin=[0.1, 0, 0.5]"}));
    CHECK(point.Rigid()->Origin() == Vec3(0.1, 0, 0.5));
    CHECK_THROWS_WITH(LoadScene(scene, {beds, "solver.rigid_origin=wheel"}),
                      Catch::Contains("solver.rigid_origin"));
    CHECK_THROWS_WITH(LoadScene(scene, {beds, "solver.rigid_origin=[0, 1]"}),
                      Catch::Contains("solver.rigid_origin"));
}

TEST_CASE("A driver's own check of its settings names the scene file and the key path", "[scene]")
{
    const std::string scene = GRIT_SOURCE_DIR "/tests/data/tiny_rig.yaml";
    // The driver's range check (slip below 1) and required key, as PluginSettings' own checks do.
    CHECK_THROWS_WITH(LoadScene(scene, {"wheel.driver.settings.slip=1.5"}),
                      Catch::Contains("tiny_rig.yaml:") && Catch::Contains(": wheel.driver.settings: ") &&
                          Catch::Contains("'slip'"));
    CHECK_THROWS_WITH(LoadScene(scene, {"wheel.driver.settings={slip: 0.2}"}),
                      Catch::Contains("tiny_rig.yaml:") && Catch::Contains(": wheel.driver.settings: ") &&
                          Catch::Contains("'omega'"));
    // A message that already starts with where the settings came from is not given it twice.
    const std::string twice = [&]
    {
        try
        {
            LoadScene(scene, {"wheel.driver.settings.spin=2"});
        }
        catch (const GritError& e)
        {
            return std::string(e.what());
        }
        return std::string();
    }();
    CHECK_THAT(twice, Catch::Contains("unknown key 'spin'"));
    CHECK(twice.find("wheel.driver.settings") == twice.rfind("wheel.driver.settings"));
}

TEST_CASE("grit check's mesh validation loads each mesh and names the scene and key of a bad one", "[scene]")
{
    const std::string scene = GRIT_SOURCE_DIR "/tests/data/tiny_rig.yaml";
    CHECK_NOTHROW(ValidateMeshes(LoadScene(scene)));
    const auto dir = ScratchDir("mesh-check");
    const std::string junk = WriteText(dir, "junk.obj", "this is not a mesh\n");
    const Scene s = LoadScene(scene, {"wheel.mesh=" + junk});
    CHECK_THROWS_WITH(ValidateMeshes(s),
                      Catch::Contains("tiny_rig.yaml: wheel.mesh: mesh file '" + junk + "'"));
}

TEST_CASE("A wheel radius or width that does not match its mesh is refused, naming the key and the mesh",
          "[scene]")
{
    const auto dir = ScratchDir("wheel-mesh-size");
    const std::string scene = GRIT_SOURCE_DIR "/tests/data/tiny_rig.yaml";
    const std::string beds = "variables.bed_dir=" + (dir / "beds").string();
    CHECK_NOTHROW(ValidateMeshes(LoadScene(scene, {beds})));
    CHECK_THROWS_WITH(ValidateMeshes(LoadScene(scene, {beds, "wheel.radius=0.2"})),
                      Catch::Contains("wheel.radius = 0.2 m does not match the mesh") &&
                          Catch::Contains("whose vertices reach 0.267"));
    CHECK_THROWS_WITH(ValidateMeshes(LoadScene(scene, {beds, "wheel.width=0.3"})),
                      Catch::Contains("wheel.width = 0.3 m does not match") && Catch::Contains("0.1699"));
    // The same wheel from a CAD file in millimetres: refused as it is, right with mesh_scale.
    std::ifstream in(GRIT_SOURCE_DIR "/meshes/wheel_smooth.obj");
    std::ofstream out(dir / "wheel_mm.obj");
    for (std::string line; std::getline(in, line);)
    {
        if (line.rfind("v ", 0) == 0)
        {
            std::istringstream v(line.substr(2));
            double x, y, z;
            v >> x >> y >> z;
            out << "v " << 1000 * x << " " << 1000 * y << " " << 1000 * z << "\n";
        }
        else
            out << line << "\n";
    }
    out.close();
    const std::string mm = "wheel.mesh=" + (dir / "wheel_mm.obj").string();
    CHECK_THROWS_WITH(ValidateMeshes(LoadScene(scene, {beds, mm})),
                      Catch::Contains("reach 267") && Catch::Contains("wheel.mesh_scale"));
    CHECK_NOTHROW(ValidateMeshes(LoadScene(scene, {beds, mm, "wheel.mesh_scale=0.001"})));
}
