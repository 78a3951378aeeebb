// Strict scene checking: every class of bad input gives an error naming the file, line, key path and
// what was expected.
#include "SceneFiles.h"
#include "core/Error.h"
#include "scene/Scene.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <sys/stat.h>

using namespace grit;
using namespace grit::test;

namespace
{
// Replaces the first occurrence of `from` in the minimal scene by `to`.
std::string Variant(const std::string& from, const std::string& to)
{
    std::string s = kMinimalScene;
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
}

// Loads `text` as scene.yaml and returns the error message (fails if it loads).
std::string ErrorOf(const std::string& text, const std::vector<std::string>& overrides = {})
{
    const auto dir = ScratchDir("errors");
    const std::string file = WriteText(dir, "scene.yaml", text);
    try
    {
        LoadScene(file, overrides);
    }
    catch (const GritError& e)
    {
        return e.what();
    }
    FAIL("the scene loaded without an error");
    return "";
}

void Names(const std::string& msg, const std::string& where, const std::string& key,
           const std::string& expected)
{
    INFO(msg);
    CHECK(msg.find("scene.yaml:" + where) != std::string::npos);
    CHECK(msg.find(key) != std::string::npos);
    CHECK(msg.find(expected) != std::string::npos);
}
} // namespace

TEST_CASE("The minimal test scene is valid", "[scene]")
{
    const auto dir = ScratchDir("valid");
    const Scene s = LoadScene(WriteText(dir, "scene.yaml", kMinimalScene));
    CHECK(s.materials.size() == 2);
    CHECK(s.particles.size() == 1);
    CHECK(s.solver.rayleighFraction == 0.1);
}

TEST_CASE("Scene errors name file, line, column, key path and the expected form", "[scene]")
{
    SECTION("unknown key")
    {
        Names(ErrorOf(Variant("  end_time: 0.02", "  end_time: 0.02\n  end_tme: 3")), "19:3",
              "solver.end_tme", "unknown key");
    }
    SECTION("wrong type")
    {
        Names(ErrorOf(Variant("end_time: 0.02", "end_time: soon")), "18:13", "solver.end_time",
              "expected a number > 0 (s), got 'soon'");
    }
    SECTION("active region: a key misspelt, a value out of range")
    {
        Names(ErrorOf(Variant("  end_time: 0.02", "  end_time: 0.02\n  active_region: {margn: 0.1}")),
              "19:19", "solver.active_region.margn", "unknown key");
        Names(ErrorOf(Variant("  end_time: 0.02", "  end_time: 0.02\n  active_region: {rest_speed: 0}")),
              "19:31", "solver.active_region.rest_speed", "number > 0 (m/s)");
        Names(ErrorOf(Variant("  end_time: 0.02", "  end_time: 0.02\n  active_region: {enabled: maybe}")),
              "19:28", "solver.active_region.enabled", "maybe");
    }
    SECTION("a list where a map belongs")
    {
        Names(ErrorOf(Variant("solver:\n", "solver: [1, 2]\nnothing:\n")), "16:9", "solver",
              "expected a map");
    }
    SECTION("missing required value")
    {
        Names(ErrorOf(Variant(", density: 2500}", "}")), "4:9", "materials.sand", "required key 'density'");
    }
    SECTION("out of range")
    {
        Names(ErrorOf(Variant("poisson_ratio: 0.25", "poisson_ratio: 0.7")), "4:48",
              "materials.sand.poisson_ratio", "in [0, 0.5)");
    }
    SECTION("one number grammar: forms YAML 1.1 tools read otherwise, tags, two documents")
    {
        Names(ErrorOf(Variant("end_time: 0.02", "end_time: 0x1p-6")), "18:13", "solver.end_time",
              "C hex floats");
        Names(ErrorOf(Variant("end_time: 0.02", "end_time: 002")), "18:13", "solver.end_time",
              "leading zero");
        Names(ErrorOf(Variant("end_time: 0.02", "end_time: 1e-320")), "18:13", "solver.end_time",
              "smallest normal double");
        Names(ErrorOf(Variant("end_time: 0.02", "end_time: !!str 0.02")), "18:13", "YAML tag", "no tags");
        CHECK_THAT(ErrorOf(std::string(kMinimalScene) + "---\ngrit: 1\n"),
                   Catch::Contains("scene.yaml") && Catch::Contains("2 YAML documents"));
    }
    SECTION("non-finite number")
    {
        Names(ErrorOf(Variant("density: 2500", "density: .inf")), "4:63", "materials.sand.density",
              "number > 0");
        Names(ErrorOf(Variant("density: 2500", "density: nan")), "4:63", "materials.sand.density",
              "number > 0");
    }
    SECTION("unknown material reference")
    {
        Names(ErrorOf(Variant("material: steel, record", "material: stee1, record")), "15:79",
              "walls.0.material", "the name of a material");
    }
    SECTION("unknown plugin name")
    {
        Names(ErrorOf(Variant("{name: hertz_mindlin}", "{name: hertz_mindlun}")), "11:23",
              "contact_model.name", "unknown contact model 'hertz_mindlun'");
    }
    SECTION("bad plugin setting")
    {
        Names(ErrorOf(Variant("{name: hertz_mindlin}",
                              "{name: hertz_mindlin, settings: {normal_tension: some}}")),
              "11:23", "contact_model.settings", "normal_tension");
    }
    SECTION("missing mesh file")
    {
        Names(ErrorOf(Variant("walls:\n",
                              "walls:\n  - {name: m, type: mesh, file: nothere.obj, material: steel}\n")),
              "15:33", "walls.0.file", "an existing file");
    }
    SECTION("unreadable include")
    {
        const std::string msg = ErrorOf(Variant("grit: 1\n", "grit: 1\ninclude: [missing.yaml]\n"));
        Names(msg, "2:11", "include", "cannot read scene file");
        CHECK(msg.find("missing.yaml") != std::string::npos);
    }
    SECTION("YAML syntax")
    {
        Names(ErrorOf(Variant("gravity: [0, 0, -9.81]", "gravity: [0, 0, -9.81")), "3:", "",
              "YAML syntax error");
    }
    SECTION("wrong format version")
    {
        Names(ErrorOf(Variant("grit: 1", "grit: 2")), "1:7", "grit", "format version 1");
    }
    SECTION("unknown variable")
    {
        Names(ErrorOf(Variant("material: sand, position", "material: \"${mat}\", position")), "13:32",
              "${mat}", "variables");
    }
    SECTION("a bad value held in a variable is reported where the variable was set")
    {
        // Line 22 is the variables entry appended below; the value is used on line 18.
        Names(ErrorOf(Variant("end_time: 0.02\n", "end_time: \"${t}\"\n") + "variables:\n  t: -1\n"), "22:6",
              "solver.end_time", "expected a number > 0 (s), got '-1'");
    }
    SECTION("an override of a misspelt key is an unknown key")
    {
        const std::string msg = ErrorOf(kMinimalScene, {"solver.end_tim=1"});
        INFO(msg);
        CHECK(msg.find("--set solver.end_tim") != std::string::npos);
        CHECK(msg.find("unknown key 'end_tim'") != std::string::npos);
    }
    SECTION("an override that makes up a path of new maps is an unknown key at that --set")
    {
        const std::string msg = ErrorOf(kMinimalScene, {"nothing.here.at_all=1"});
        INFO(msg);
        CHECK(msg.rfind("--set nothing.here.at_all", 0) == 0);
        CHECK(msg.find("unknown key 'nothing'") != std::string::npos);
    }
}

TEST_CASE("Includes merge maps and --set overrides win", "[scene]")
{
    const auto dir = ScratchDir("includes");
    WriteText(dir, "base.yaml", kMinimalScene);
    const std::string top = WriteText(dir, "top.yaml", "include: base.yaml\nsolver: {end_time: 0.5}\n");
    const Scene s = LoadScene(top, {"solver.rayleigh_fraction=0.05", "particles.0.scale=1.5"});
    CHECK(s.solver.endTime == 0.5);
    CHECK(s.solver.rayleighFraction == 0.05);
    CHECK(s.particles[0].scale == 1.5);
    CHECK(s.materials.size() == 2); // from the included file

    WriteText(dir, "a.yaml", "include: b.yaml\n");
    WriteText(dir, "b.yaml", "include: a.yaml\n");
    CHECK_THROWS_WITH(LoadScene((dir / "a.yaml").string()), Catch::Contains("include cycle"));
}

TEST_CASE("Values of the right form but unlike any physical one are accepted with a warning naming them",
          "[scene][plausible]")
{
    const auto dir = ScratchDir("plausible");
    const std::string file = WriteText(dir, "scene.yaml", kMinimalScene);
    CHECK(LoadScene(file).warnings.empty());
    // A radius and a modulus in the wrong unit, friction and gravity mistyped: each named by line.
    const Scene s =
        LoadScene(file, {"templates.ball.spheres=[[0, 0, 0, 12.5]]", "materials.sand.youngs_modulus=25",
                         "pairs.1.static_friction=50", "gravity=[0, 0, -9.81e5]"});
    REQUIRE(s.warnings.size() == 4);
    auto warned = [&](const std::string& what)
    {
        for (const std::string& w : s.warnings)
            if (w.find(what) != std::string::npos) return true;
        return false;
    };
    CHECK(warned(
        "--set templates.ball.spheres:1:12: templates.ball.spheres.0.3 = 12.5 m lies outside [1e-07, 1] m"));
    CHECK(warned("materials.sand.youngs_modulus = 25 Pa lies outside [1000, 1e+13] Pa"));
    CHECK(warned("pairs.1.static_friction = 50 lies outside [0, 10]"));
    CHECK(warned("|gravity| = 981000 m/s^2 lies outside [0, 10000] m/s^2"));
    // A restitution below what the damping law reaches (a drop rebounds at about 0.001 however
    // small it is set).
    const Scene e = LoadScene(file, {"pairs.1.restitution=1e-300"});
    REQUIRE(e.warnings.size() == 1);
    CHECK_THAT(e.warnings[0], Catch::Contains("--set pairs.1.restitution") &&
                                  Catch::Contains("pairs.1.restitution = 1e-300 lies outside [0.001, 1]"));
    // The same values from a file name the file's line.
    const std::string chain = WriteText(dir, "chain.yaml",
                                        Variant("ball: {spheres: [[0, 0, 0, 0.01]]}",
                                                "ball: {chain: {count: 2, radius: 1.0e-9, overlap: 0.5}}"));
    const Scene c = LoadScene(chain);
    REQUIRE(c.warnings.size() == 1);
    CHECK_THAT(c.warnings[0],
               Catch::StartsWith(chain + ":") && Catch::Contains("templates.ball.chain.radius = 1e-09 m"));
}

TEST_CASE("No scene of the project has an implausible value", "[scene][plausible]")
{
    std::size_t read = 0;
    for (const char* folder : {"/scenes", "/scenes/paper", "/scenes/reduced", "/scenes/vehicle",
                               "/scenes/checks", "/tests/scenes", "/tests/data"})
        for (const auto& e : std::filesystem::directory_iterator(std::string(GRIT_SOURCE_DIR) + folder))
        {
            if (e.path().extension() != ".yaml") continue;
            INFO(e.path().string());
            Scene s;
            try
            {
                s = LoadScene(e.path().string());
            }
            catch (const GritError&)
            {
                continue; // a fragment meant for include (it fails on its own), not a scene
            }
            CHECK(s.warnings.empty());
            ++read;
        }
    CHECK(read >= 17); // 19 files at the time of writing, two of them include fragments
}

TEST_CASE("A plane's normal too large to take the norm of is read by its direction", "[scene]")
{
    const auto dir = ScratchDir("huge-normal");
    const std::string file = WriteText(dir, "scene.yaml", kMinimalScene);
    const Scene s = LoadScene(file, {"walls.0.normal=[0, 1e300, 1e300]"});
    REQUIRE(s.walls.size() == 1);
    CHECK(s.walls[0].normal.allFinite());
    CHECK(s.walls[0].normal.normalized().isApprox(Vec3(0, 1, 1).normalized(), 1e-15));
    CHECK_THAT(ErrorOf(kMinimalScene, {"walls.0.normal=[0, 0, 1e-300]"}),
               Catch::Contains("a non-zero normal vector"));
}

TEST_CASE("Every pair of materials that can meet needs its entry under pairs", "[scene]")
{
    // The minimal scene without its sand-steel pair: the sphere rests on a steel floor.
    const std::string noWall =
        Variant("  - {materials: [sand, steel], restitution: 0.5, static_friction: 0.5, "
                "rolling_friction: 0.0}\n",
                "");
    CHECK_THAT(ErrorOf(noWall), Catch::Contains("scene.yaml: pairs: no entry for materials 'sand' "
                                                "(particles.0.material) and 'steel' (walls.0.material)") &&
                                    Catch::Contains("add {materials: [sand, steel]"));
    // Materials nothing uses need no pairs: a third one, defined and unused, changes nothing.
    const auto dir = ScratchDir("pairs-unused");
    CHECK_NOTHROW(
        LoadScene(WriteText(dir, "scene.yaml", kMinimalScene), {"materials.clay={youngs_modulus: 1e7, "
                                                                "poisson_ratio: 0.3, density: 2000}"}));
}

TEST_CASE("The reader refuses what it cannot read in bounded time and memory", "[scene][hostile]")
{
    // A "billion laughs": nine levels of aliases, each repeating the last nine times, 9^9 nodes.
    std::string bomb = "lol0: &a0 [x, x, x, x, x, x, x, x, x]\n";
    for (int k = 1; k <= 9; ++k)
    {
        bomb += "lol" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
        for (int j = 0; j < 9; ++j)
            bomb += (j ? ", *a" : "*a") + std::to_string(k - 1);
        bomb += "]\n";
    }
    CHECK_THAT(ErrorOf(std::string(kMinimalScene) + bomb),
               Catch::Contains("scene.yaml") && Catch::Contains("aliases"));
    std::string nested = "variables:\n  " + bomb;
    for (std::size_t at = nested.find("\nlol"); at != std::string::npos; at = nested.find("\nlol", at + 1))
        nested.insert(at + 1, "  ");
    std::string scene = kMinimalScene;
    CHECK_THAT(ErrorOf(scene + nested), Catch::Contains("aliases"));
    // Includes of what is not a regular file, and of nothing.
    const auto dir = ScratchDir("hostile-include");
    std::filesystem::create_directories(dir / "adir");
    const std::string fifo = (dir / "fifo").string();
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    for (const std::string& target :
         {(dir / "adir").string(), std::string("/dev/zero"), std::string("/dev/urandom"), fifo})
    {
        const std::string file =
            WriteText(dir, "s.yaml", std::string(kMinimalScene) + "include: " + target + "\n");
        INFO(target);
        CHECK_THROWS_WITH(LoadScene(file, {}), Catch::Contains("s.yaml:") && Catch::Contains("include") &&
                                                   Catch::Contains("is not a regular file"));
    }
    const std::string empty = WriteText(dir, "e.yaml", std::string(kMinimalScene) + "include: ''\n");
    CHECK_THROWS_WITH(LoadScene(empty, {}),
                      Catch::Contains("e.yaml:") && Catch::Contains("include: an empty file name"));
    // A directory given as the scene itself.
    CHECK_THROWS_WITH(LoadScene((dir / "adir").string(), {}),
                      Catch::Contains("is not a regular file (a directory)"));
}

TEST_CASE("Checking a scene runs no code of a plugin library it names, unless asked",
          "[scene][hostile][plugins]")
{
    const auto dir = ScratchDir("check-plugin");
    const std::string marker = (dir / "loaded.txt").string();
    setenv("GRIT_TEST_SIDE_EFFECT", marker.c_str(), 1);
    const std::string file = WriteText(dir, "s.yaml",
                                       Variant("contact_model: {name: hertz_mindlin}",
                                               std::string("contact_model: {name: hertz_mindlin, library: ") +
                                                   GRIT_TEST_SIDE_EFFECT_PLUGIN_PATH + "}"));
    const Scene s = LoadScene(file, {}, false);
    CHECK(s.pluginLibrary == GRIT_TEST_SIDE_EFFECT_PLUGIN_PATH);
    CHECK_FALSE(std::filesystem::exists(marker));
    LoadScene(file, {}); // a run loads it (and so runs its code)
    CHECK(std::filesystem::exists(marker));
    unsetenv("GRIT_TEST_SIDE_EFFECT");
}

TEST_CASE("A surface energy that Hertz-Mindlin would ignore is refused where it was given", "[scene]")
{
    // The sand-sand pair is the second under pairs; the minimal scene names hertz_mindlin.
    const std::string cohesive = Variant(
        "  - {materials: [sand, sand], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0}",
        "  - {materials: [sand, sand], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0,\n"
        "     surface_energy: 2.5}");
    CHECK_THAT(ErrorOf(cohesive), Catch::Contains("scene.yaml:9:22: pairs.1.surface_energy = 2.5") &&
                                      Catch::Contains("would be ignored") &&
                                      Catch::Contains("hertz_mindlin_jkr"));
    // The same with JKR or auto is what the user meant; on a pair nothing uses it is harmless.
    const auto dir = ScratchDir("surface-energy");
    const std::string file = WriteText(dir, "scene.yaml", cohesive);
    CHECK_NOTHROW(LoadScene(file, {"contact_model={name: auto}"}));
    CHECK_NOTHROW(LoadScene(file, {"contact_model={name: hertz_mindlin_jkr}"}));
    CHECK_NOTHROW(
        LoadScene(WriteText(dir, "unused.yaml", kMinimalScene),
                  {"materials.clay={youngs_modulus: 1e7, poisson_ratio: 0.3, density: 2000}",
                   "pairs=[{materials: [sand, steel], restitution: 0.5, static_friction: 0.5, "
                   "rolling_friction: 0.0}, {materials: [sand, sand], restitution: 0.5, static_friction: "
                   "0.5, rolling_friction: 0.0}, {materials: [clay, clay], restitution: 0.5, "
                   "static_friction: 0.5, rolling_friction: 0.0, surface_energy: 3}]"}));
}

TEST_CASE("solver.soil_substeps needs output intervals that are multiples of it", "[scene]")
{
    // The minimal scene records every 5 steps.
    CHECK_THAT(
        ErrorOf(kMinimalScene, {"solver.soil_substeps=3"}),
        Catch::Contains("solver.soil_substeps = 3: output.timeseries_every = 5 steps is not a multiple"));
    const auto dir = ScratchDir("substeps");
    CHECK_NOTHROW(LoadScene(WriteText(dir, "scene.yaml", kMinimalScene), {"solver.soil_substeps=5"}));
}
