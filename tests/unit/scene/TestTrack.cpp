// The wheel's track: the strip a wheel runs over, read against the bin as a whole.
#include "../granular/Helpers.h"
#include "scene/Results.h"
#include "scene/Track.h"

#include <catch2/catch.hpp>

using namespace grit;

namespace
{
// A bin of 0.64 x 0.40 m floored with one layer of touching spheres (r = 5 mm, cells 1 cm wide,
// their edges on whole centimetres), and those with |x| and |y| below 0.1 m raised by `lift` (m).
// The bed surface's margin (one 2 cm column) and the envelope's points (5 mm apart, two per cell
// along each axis) then sample every cell at the same places, so each cell's envelope mean is the
// same number, raised cells `lift` more, and the track's heights follow from areas alone.
grit::test::Scene RaisedPatch(Real lift)
{
    const Real r = 0.005;
    auto s = grit::test::MakeScene(r);
    s.world->Materials().Add(grit::test::Elastic("sand", 2.5e7, 0.25, 2600));
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 40; ++j)
        {
            const Real x = -0.32 + 2 * r * (i + 0.5), y = -0.2 + 2 * r * (j + 0.5);
            const bool raised = std::abs(x) < 0.1 && std::abs(y) < 0.1;
            s.world->AddClump(s.sphere, Vec3(x, y, r + (raised ? lift : 0.0)));
        }
    return s;
}

Scene RigScene(const std::string& windowBy, Real lo, Real hi)
{
    Scene s;
    s.file = "track.yaml";
    s.bed = BedSpec();
    s.bed->lo = Vec3(-0.32, -0.2, 0);
    s.bed->hi = Vec3(0.32, 0.2, 0.5);
    s.wheel = WheelSpec();
    s.wheel->width = 0.2;
    s.output.windowBy = windowBy;
    s.output.windowLo = lo;
    s.output.windowHi = hi;
    return s;
}
} // namespace

TEST_CASE("The track's offset is how far the strip under the wheel stands above the bin", "[scene][track]")
{
    const Real lift = 0.003;
    const auto flat = RaisedPatch(0), raised = RaisedPatch(lift);
    // The bin less its 2 cm margin is 0.60 x 0.36 m; the raised patch is 0.2 x 0.2 m.
    const Real binShare = 0.04 / (0.60 * 0.36);

    SECTION("a wheel_x window: the strip is the window times the wheel's width, here the patch")
    {
        const Scene s = RigScene("wheel_x", -0.1, 0.1);
        const TrackSurface f = MeasureTrack(s, flat.world->Particles());
        CHECK(f.stripLo.x() == -0.1);
        CHECK(f.stripHi.x() == 0.1);
        CHECK(f.stripLo.y() == Approx(-0.1).epsilon(1e-15));
        CHECK(f.stripHi.y() == Approx(0.1).epsilon(1e-15));
        CHECK(f.binLo.x() == Approx(-0.3).epsilon(1e-15));
        CHECK(f.binHi.y() == Approx(0.18).epsilon(1e-15));
        CHECK(std::abs(f.Offset()) < 1e-15); // a level bed
        const TrackSurface t = MeasureTrack(s, raised.world->Particles());
        CHECK(t.stripHeight - f.stripHeight == Approx(lift).epsilon(0).margin(1e-13));
        CHECK(t.binHeight - f.binHeight == Approx(lift * binShare).epsilon(0).margin(1e-13));
        CHECK(t.Offset() == Approx(lift * (1 - binShare)).epsilon(0).margin(1e-13));
    }
    SECTION("a time window says nothing of where the wheel is: the strip runs the bin's length")
    {
        const Scene s = RigScene("time", 0.5, 2.0);
        const TrackSurface t = MeasureTrack(s, raised.world->Particles());
        CHECK(t.stripLo.x() == t.binLo.x());
        CHECK(t.stripHi.x() == t.binHi.x());
        CHECK(t.Offset() == Approx(lift * (0.04 / (0.60 * 0.2) - binShare)).epsilon(0).margin(1e-13));
    }
    SECTION("a window reaching past the bin keeps to the bin; one wholly outside it is an error")
    {
        const TrackSurface t = MeasureTrack(RigScene("wheel_x", -1.0, 0.1), raised.world->Particles());
        CHECK(t.stripLo.x() == t.binLo.x());
        Scene wide = RigScene("wheel_x", -0.1, 0.1);
        wide.wheel->width = 1.0; // wider than the bin: the strip keeps to the bin's measured part
        const TrackSurface w = MeasureTrack(wide, raised.world->Particles());
        CHECK(w.stripLo.y() == w.binLo.y());
        CHECK(w.stripHi.y() == w.binHi.y());
        CHECK_THROWS_WITH(MeasureTrack(RigScene("wheel_x", 0.5, 0.9), raised.world->Particles()),
                          Catch::Contains("track.yaml") && Catch::Contains("output.summary") &&
                              Catch::Contains("outside the bin"));
    }
}

TEST_CASE("A wheel run's summary gives the sinkage against the track beside the paper's", "[scene][track]")
{
    // Four records of a wheel run, three of them in the wheel_x window: the summary averages the
    // sinkage over those, and the track sinkage is that mean moved by the track's offset, with the
    // same spread (the offset is one number for the whole run).
    Scene s = RigScene("wheel_x", -0.1, 0.1);
    Table t;
    t.columns = {"wheel_x", "net_traction", "gross_traction", "vertical_force",
                 "sinkage", "slip",         "motor_torque"};
    const Real x[] = {-0.2, -0.1, 0.0, 0.1}, sink[] = {0.05, 0.010, 0.012, 0.014};
    for (int k = 0; k < 4; ++k)
        t.rows.push_back({x[k], 0, 0, 980, sink[k], 0.2, 0});
    TrackSurface track;
    track.stripHeight = 0.262;
    track.binHeight = 0.263;
    std::string window;
    const std::vector<SummaryEntry> with = Summarize(s, t, window, &track);
    auto find = [](const std::vector<SummaryEntry>& e, const std::string& q) -> const SummaryEntry*
    {
        for (const auto& entry : e)
            if (entry.quantity == q) return &entry;
        return nullptr;
    };
    const SummaryEntry* paper = find(with, "sinkage");
    const SummaryEntry* own = find(with, "track_sinkage");
    REQUIRE(paper);
    REQUIRE(own);
    CHECK(paper->mean == Approx(0.012).epsilon(1e-12));
    CHECK(paper->samples == 3);
    CHECK(own->mean == Approx(0.012 - 0.001).epsilon(1e-12));
    CHECK(own->std == paper->std);
    CHECK(own->samples == paper->samples);
    CHECK(find(Summarize(s, t, window), "track_sinkage") == nullptr); // no track measured, no entry
}
