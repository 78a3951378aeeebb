// The scene's wheel body: mass from a density and the mesh's volume, inertia from the mesh or given.
#include "SceneFiles.h"
#include "rigid/MeshImport.h"
#include "rigid/MeshMass.h"
#include "scene/Simulation.h"

#include <catch2/catch.hpp>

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
