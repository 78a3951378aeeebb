// A resolved scene survives being written into a result file's attributes and read back.
#include "SceneFiles.h"
#include "granular/Gemm.h"
#include "io/H5.h"
#include "scene/Scene.h"
#include "scene/SceneTree.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("Scene round trip: load, resolve, write to HDF5, reload, equal", "[scene][io]")
{
    const auto dir = ScratchDir("roundtrip");
    const std::string top =
        WriteText(dir, "top.yaml", std::string(kMinimalScene) + "variables: {size: 1.5}\n");
    SceneNode tree = LoadSceneFile(top);
    ApplyOverride(tree, "particles.0.velocity=[0, 0, -1.5]");
    ApplyOverride(tree, "particles.0.scale=${size}");
    SubstituteVariables(tree);
    const Scene first = ReadScene(tree, top);
    REQUIRE(first.particles[0].velocity.z() == -1.5);
    REQUIRE(first.particles[0].scale == 1.5);

    const std::string h5path = (dir / "r.h5").string();
    {
        h5::File f(h5path, h5::Mode::Create);
        h5::SetAttr(f.Id(), "scene", first.resolvedText);
    }
    std::string text;
    {
        h5::File f(h5path, h5::Mode::ReadOnly);
        text = h5::GetAttrString(f.Id(), "scene");
    }
    CHECK(text == first.resolvedText);
    const SceneNode back = ParseSceneText(text, "attribute");
    CHECK(SameContent(back, tree));
    const Scene second = ReadScene(back, "attribute");
    CHECK(second.resolvedText == first.resolvedText);
    CHECK(second.particles[0].velocity == first.particles[0].velocity);
    CHECK(second.materials[0].youngsModulus == first.materials[0].youngsModulus);
    CHECK(second.solver.endTime == first.solver.endTime);
}

TEST_CASE("The shipped GEMM library equals the built-in GEMM table", "[scene]")
{
    const SceneNode tree = LoadSceneFile(GRIT_SOURCE_DIR "/scenes/materials/gemm.yaml");
    const SceneNode* pairs = tree.Find("pairs");
    REQUIRE(pairs != nullptr);
    REQUIRE(pairs->seq.size() == 2 * GemmMaterials().size());
    CHECK(tree.Find("materials")->map.size() == 2 * GemmMaterials().size());
    auto number = [](const SceneNode& n, const char* key) { return std::stod(n.Find(key)->scalar); };
    for (const GemmMaterial& g : GemmMaterials())
        for (int geometry = 0; geometry < 2; ++geometry)
        {
            const std::string a = "gemm" + g.name, b = a + (geometry ? "_geometry" : "");
            const SceneNode* found = nullptr;
            for (const auto& p : pairs->seq)
                if (p.Find("materials")->seq[0].scalar == a && p.Find("materials")->seq[1].scalar == b)
                    found = &p;
            INFO(a << " with " << b);
            REQUIRE(found != nullptr);
            const PairProps& want = geometry ? g.geometry : g.particle;
            CHECK(number(*found, "restitution") == want.restitution);
            CHECK(number(*found, "static_friction") == want.staticFriction);
            CHECK(number(*found, "rolling_friction") == want.rollingFriction);
            CHECK(number(*found, "surface_energy") == want.surfaceEnergy);
        }
}
