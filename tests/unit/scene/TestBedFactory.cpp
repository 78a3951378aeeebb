// The bed factory: layered block fill, periodic settling, tiling, the saved bed and its reuse.
#include "SceneFiles.h"
#include "core/Error.h"
#include "scene/BedFactory.h"
#include "scene/SceneBuild.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace grit;
using namespace grit::test;

namespace
{
// `extra` is added to the bed section; `e` is the restitution of every pair.
std::string BedScene(const std::filesystem::path& dir, int blocks, int layers, const std::string& extra = "",
                     const std::string& e = "0.3", const std::string& name = "bed.yaml")
{
    return WriteText(dir, name,
                     std::string(R"(grit: 1
materials:
  sand: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 2600}
  wall: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 2600}
pairs:
  - {materials: [sand, sand], restitution: )" +
                                 e + R"(, static_friction: 0.5, rolling_friction: 0.1}
  - {materials: [sand, wall], restitution: )" +
                                 e + R"(, static_friction: 0.5, rolling_friction: 0.1}
templates:
  grain: {spheres: [[0, 0, 0, 0.008]]}
distributions:
  sizes: {type: normal, sigma: 0.05, min: 0.9, max: 1.1}
contact_model: {name: hertz_mindlin}
bed:
  file: bed.h5
  box: {lo: [0, 0, 0], hi: [0.24, 0.1, 0.3]}
  wall_material: wall
  template: grain
  distribution: sizes
  material: sand
  fill_height: 0.1
  blocks: )") + std::to_string(blocks) +
                         "\n  layers: " + std::to_string(layers) + R"(
  block_settle_time: 0.25
  max_settle_time: 1.2
  kinetic_energy: 1.0e-3
)" + extra + R"(
solver: {rayleigh_fraction: 0.2, end_time: 0.01}
)");
}
std::string ReadText(const std::string& path)
{
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `text` with its first `from` replaced by `to`.
std::string Replaced(const std::string& text, const std::string& from, const std::string& to)
{
    std::string out = text;
    const auto at = out.find(from);
    REQUIRE(at != std::string::npos);
    return out.replace(at, from.size(), to);
}
} // namespace

TEST_CASE("A tiled bed repeats its block, settles, and reports its density and surface", "[scene][bed]")
{
    const auto dir = ScratchDir("bed");
    const Scene one = LoadScene(BedScene(dir, 1, 1));
    const Scene tiled = LoadScene(BedScene(dir, 3, 2));
    const SavedBed b = BuildBed(tiled);
    // Three blocks of two layers each: about six times a one-block, one-layer fill of a third of the
    // length, less the clumps trimmed at the two ends.
    GranularWorld probe(MakeWorldSettings(one));
    ConfigureSoil(one, probe);
    REQUIRE(b.position.size() > 100);
    for (const Vec3& x : b.position)
    {
        CHECK(x.x() > 0.0);
        CHECK(x.x() < 0.24);
        CHECK(x.z() > 0.0);
    }
    // A settled bed of spheres: random packing is 0.55 ... 0.64 solid; measured to the mean column top
    // of a bed only a few spheres deep it reads a little lower.
    const Real solid = b.bulkDensity / 2600;
    CHECK(solid > 0.45);
    CHECK(solid < 0.66);
    CHECK(b.surface > 0.02);
    CHECK(b.flatness < 0.5 * b.surface);
    INFO("kinetic energy " << b.kineticEnergy << " J");
    CHECK(b.settled);
    // The report agrees with the particles: mass over the bin area up to the surface.
    Real mass = 0;
    for (std::size_t c = 0; c < b.position.size(); ++c)
        mass += 2600 * 4.0 / 3.0 * kPi * std::pow(0.008 * b.scale[c], 3);
    CHECK(b.bulkDensity == Approx(mass / (0.24 * 0.1 * b.surface)).epsilon(1e-9));
}

TEST_CASE("A saved bed is reused, and one built from another bed section is refused", "[scene][bed]")
{
    const auto dir = ScratchDir("bed-reuse");
    const Scene s = LoadScene(BedScene(dir, 1, 1));
    const SavedBed built = ObtainBed(s);
    REQUIRE(std::filesystem::exists(dir / "bed.h5"));
    const SavedBed loaded = ObtainBed(s);
    CHECK(loaded.position == built.position);
    CHECK(loaded.orientation.size() == built.orientation.size());
    CHECK(loaded.surface == built.surface);
    const Scene other = LoadScene(BedScene(dir, 1, 1), {"bed.seed=5"});
    CHECK_THROWS_WITH(ObtainBed(other), Catch::Contains("was built from another bed") &&
                                            Catch::Contains("this scene 'seed: 5'"));
    // What shapes the bed beyond its section is part of what it is: the grains' friction, their
    // stiffness, the contact law. A bed settled under other values is refused, naming the change.
    for (const std::string& change :
         {std::string("pairs.1.static_friction=0.3"), std::string("materials.sand.youngs_modulus=5e7"),
          std::string("contact_model={name: hertz_mindlin, settings: {normal_tension: clip}}")})
    {
        CAPTURE(change);
        CHECK_THROWS_WITH(ObtainBed(LoadScene(BedScene(dir, 1, 1), {change})),
                          Catch::Contains("was built from another bed") &&
                              Catch::Contains("differs at line"));
    }
    // A bed from another version of the builder is refused, by name, even from the same section.
    SavedBed old = built;
    old.builder = kBedBuilder - 1;
    SaveBed((dir / "old.h5").string(), old);
    const Scene fromOld = LoadScene(BedScene(dir, 1, 1), {"bed.file=" + (dir / "old.h5").string()});
    CHECK_THROWS_WITH(ObtainBed(fromOld),
                      Catch::Contains("old.h5") &&
                          Catch::Contains("bed builder " + std::to_string(kBedBuilder - 1)));
    CHECK(loaded.builder == kBedBuilder);
    CHECK(loaded.slopeX == built.slopeX);
    CHECK(loaded.slopeY == built.slopeY);
    CHECK(BedFingerprint(loaded) == BedFingerprint(built));
    CHECK(BedFingerprint(old) != BedFingerprint(built));
    // Where the bed file lives is not part of what the bed is.
    std::filesystem::copy_file(dir / "bed.h5", dir / "moved.h5");
    const Scene moved = LoadScene(BedScene(dir, 1, 1), {"bed.file=" + (dir / "moved.h5").string()});
    CHECK(ObtainBed(moved).position == built.position);
    // A damaged file is refused on loading, naming the file, the dataset and the row.
    SavedBed broken = built;
    broken.velocity[1].y() = std::numeric_limits<Real>::quiet_NaN();
    SaveBed((dir / "broken.h5").string(), broken);
    CHECK_THROWS_WITH(LoadBed((dir / "broken.h5").string()),
                      Catch::Contains("broken.h5") && Catch::Contains("/bed/velocity row 1"));
    broken = built;
    broken.scale[0] = 0;
    SaveBed((dir / "broken.h5").string(), broken);
    CHECK_THROWS_WITH(LoadBed((dir / "broken.h5").string()), Catch::Contains("/bed/scale row 0"));
}

TEST_CASE("A bed whose settling gains more energy than gravity gives is refused as unstable", "[scene][bed]")
{
    // Grains settling from rest can gain no more kinetic energy than their fall releases. 0.7 of the
    // Rayleigh step with restitution 0.1 (strongly damped contacts, whose stable step is shorter in
    // this integrator: docs/granular.md) explodes: the factory must say so, not save the result.
    const auto dir = ScratchDir("bed_unstable");
    const Scene unstable =
        LoadScene(BedScene(dir, 1, 1, "  time_step_fraction: 0.7", "0.1", "unstable.yaml"));
    try
    {
        BuildBed(unstable);
        FAIL("an unstable bed was built");
    }
    catch (const GritError& e)
    {
        const std::string m = e.what();
        INFO(m);
        CHECK(m.find("unstable.yaml") != std::string::npos);
        CHECK(m.find("bed.time_step_fraction") != std::string::npos);
        CHECK(m.find("exceeds") != std::string::npos);
    }
    // The same bed at the default step (0.2) builds and settles.
    CHECK(BuildBed(LoadScene(BedScene(dir, 1, 1, "", "0.1", "stable.yaml"))).settled);
}

TEST_CASE("A periodic bed under tilted gravity is not mistaken for an unstable one", "[scene][bed]")
{
    // Slope beds tilt gravity along the periodic x of their block, and grains crossing its boundary
    // jump by a block length uphill or downhill. Here frictionless grains slide down a 30 degree
    // tilt and cross the 8 cm block many times, gaining kinetic energy from gravity all along: the
    // energy check must count their real displacement, not the jumps.
    const auto dir = ScratchDir("bed_tilted");
    const std::string path = BedScene(dir, 3, 1);
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at;
         (at = text.find("static_friction: 0.5, rolling_friction: 0.1")) != std::string::npos;)
        text.replace(at, 43, "static_friction: 0.0, rolling_friction: 0.0");
    const Scene tilted = LoadScene(WriteText(dir, "tilted.yaml", text + "gravity: [-4.905, 0, -8.49571]\n"));
    CHECK_NOTHROW(BuildBed(tilted));
}

TEST_CASE(
    "A bed is settled only once its grains have fallen and come to rest; a fill above its box is refused",
    "[scene][bed]")
{
    // With a threshold any fill at rest is below (1 kJ), a settling that stops at its first check
    // (0.01 s) saves grains in mid-air. It must run at least the fill's free-fall time.
    const auto dir = ScratchDir("bed_fallen");
    std::string text = ReadText(BedScene(dir, 1, 1));
    text = Replaced(text, "kinetic_energy: 1.0e-3", "kinetic_energy: 1000.0");
    const SavedBed bed = BuildBed(LoadScene(WriteText(dir, "loose.yaml", text)));
    // The same fill settled to 1 mJ stands at about 8 cm; a fill stopped in mid-air at 0.01 s would
    // stand near the lattice's 10 cm.
    const SavedBed ref = BuildBed(LoadScene(BedScene(dir, 1, 1, "", "0.3", "ref.yaml")));
    INFO("surface " << bed.surface << " m (settled to 1 mJ: " << ref.surface << " m), kinetic energy "
                    << bed.kineticEnergy << " J");
    CHECK(std::abs(bed.surface - ref.surface) < 0.005);
    CHECK(bed.settled);
    // A fill may stand above the box while it settles, but not the settled bed: four layers of this
    // fill settle to about 0.3 m in a box 0.2 m tall.
    const std::string tall =
        Replaced(Replaced(text, "layers: 1", "layers: 4"), "hi: [0.24, 0.1, 0.3]", "hi: [0.24, 0.1, 0.2]");
    CHECK_THROWS_WITH(BuildBed(LoadScene(WriteText(dir, "tall.yaml", tall))),
                      Catch::Contains("tall.yaml") && Catch::Contains("settled surface stands at") &&
                          Catch::Contains("above the box top"));
}

TEST_CASE("A loaded bed is checked for plausibility: inside its bin and at rest", "[scene][bed]")
{
    const auto dir = ScratchDir("bed_plausible");
    const Scene s = LoadScene(BedScene(dir, 1, 1));
    const SavedBed built = ObtainBed(s);
    CHECK_NOTHROW(LoadSceneBed(s, "rebuild it"));
    SavedBed bad = built;
    bad.position[3].x() = 1e200;
    SaveBed(s.bed->file, bad);
    CHECK_THROWS_WITH(LoadSceneBed(s, "rebuild it"),
                      Catch::Contains("bed.yaml") && Catch::Contains("bed.h5") &&
                          Catch::Contains("/bed/position row 3") && Catch::Contains("outside the bin"));
    bad = built;
    bad.velocity[5] = Vec3(1e6, 0, 0);
    SaveBed(s.bed->file, bad);
    CHECK_THROWS_WITH(LoadSceneBed(s, "rebuild it"),
                      Catch::Contains("/bed/velocity row 5") && Catch::Contains("no settled bed's speed"));
}

TEST_CASE("A bin smaller than one particle is refused naming the scene and the bed keys", "[scene][bed]")
{
    const auto dir = ScratchDir("bed_tiny");
    std::string text = ReadText(BedScene(dir, 1, 1));
    text = Replaced(text, "hi: [0.24, 0.1, 0.3]", "hi: [0.01, 0.1, 0.3]");
    CHECK_THROWS_WITH(BuildBed(LoadScene(WriteText(dir, "tiny.yaml", text))),
                      Catch::Contains("tiny.yaml: bed.box") && Catch::Contains("smaller than one particle"));
}

TEST_CASE("A bed box too small or too large for its fill is found without filling it, naming the keys",
          "[scene][bed]")
{
    const std::string quickstart = GRIT_SOURCE_DIR "/scenes/quickstart.yaml";
    CHECK_NOTHROW(CheckBedFill(LoadScene(quickstart)));
    // A 1 cm bin (passed `grit check` before, refused only once a run began filling it).
    CHECK_THROWS_WITH(
        CheckBedFill(LoadScene(quickstart, {"bed.box={lo: [0, 0, 0], hi: [0.01, 0.01, 0.01]}"})),
        Catch::Contains("quickstart.yaml: bed.box / bed.fill_height / bed.blocks") &&
            Catch::Contains("smaller than one particle"));
    // A bin in kilometres (a unit mistake; ended in std::bad_alloc).
    CHECK_THROWS_WITH(CheckBedFill(LoadScene(quickstart, {"bed.box={lo: [0, 0, 0], hi: [10000, 10000, 1]}"})),
                      Catch::Contains("bed.box") && Catch::Contains("lattice sites") &&
                          Catch::Contains("1e8"));
}
