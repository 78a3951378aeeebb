// Mistakes a run finds before it starts or at its end rather than leaving a silent result: an
// `expect` naming no column, a summary window the run never reaches.
#include "../scene/SceneFiles.h"
#include "app/Runner.h"
#include "core/Error.h"
#include "io/H5.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
RunOptions DropRun(const std::string& dir, std::vector<std::string> overrides)
{
    RunOptions o;
    o.scene = GRIT_SOURCE_DIR "/tests/scenes/chung_ooi_2_al_plane.yaml";
    o.overrides = std::move(overrides);
    o.outDir = dir;
    o.progress = false;
    o.force = true;
    return o;
}
} // namespace

TEST_CASE("An expectation naming no column is refused before the run, naming it and the columns",
          "[app][expect]")
{
    const auto dir = ScratchDir("expect-typo");
    const RunOptions o =
        DropRun((dir / "out").string(),
                {"expect=[{name: typo, quantity: wall_flor_fz, stat: min, value: 1, tolerance: 0.1}]"});
    CHECK_THROWS_AS(RunScene(o), GritError);
    CHECK_THROWS_WITH(RunScene(o), Catch::Contains("expect 'typo'") && Catch::Contains("'wall_flor_fz'") &&
                                       Catch::Contains("wall_floor_fz"));
    // Refused before anything was written.
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "result.h5"));
}

TEST_CASE("A summary window the run never reaches fails the run instead of giving NaN means",
          "[app][summary]")
{
    const auto dir = ScratchDir("window-unreached");
    // The drop runs to t = 1 ms; a window from 1 s on holds no record.
    const RunOptions o = DropRun((dir / "out").string(), {"output.summary={time: [1, 2]}", "expect=[]"});
    CHECK_THROWS_WITH(RunScene(o), Catch::Contains("summary window") && Catch::Contains("never reached") &&
                                       Catch::Contains("time in [1, 2] s"));
    h5::File f((dir / "out" / "result.h5").string(), h5::Mode::ReadOnly);
    CHECK_THAT(h5::GetAttrString(f.Id(), "status"), Catch::StartsWith("failed: the summary window"));
    // The same run with a window it reaches finishes.
    CHECK(RunScene(DropRun((dir / "ok").string(), {"output.summary={time: [0, 0.0005]}", "expect=[]"}))
              .exitCode == 0);
}
