// A vehicle body's local sinkage: the bed's surface height, plus how far the upper envelope about the
// body's lowest vertex (over a grain's diameter each way) stands above the envelope's mean over the
// bed, minus that vertex's height. Checked at t = 0 against the envelope computed here by brute
// force from every sphere of the bed.
#include "SceneFiles.h"
#include "scene/BedFactory.h"
#include "scene/Results.h"
#include "scene/Simulation.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace grit;
using namespace grit::test;

namespace
{
// The rover of tests/scenes/rover_rest_patch.yaml on the bed its scene test builds.
std::vector<std::string> Overrides(const std::string& x0)
{
    return {std::string("variables.bed_dir=") + GRIT_TEST_BED_DIR, "variables.x0=" + x0,
            "variables.x_front=" + std::to_string(std::stod(x0) + 0.25),
            "variables.x_rear=" + std::to_string(std::stod(x0) - 0.15)};
}

int Column(const Simulation& sim, const std::string& name)
{
    const auto& c = sim.Columns();
    const auto it = std::find(c.begin(), c.end(), name);
    return it == c.end() ? -1 : int(it - c.begin());
}

// Brute force: the highest sphere point above each grid point of [lo, hi) (points h apart, the first
// h/2 in from lo) within `radius` of (x, y), averaged.
Real EnvelopeAround(const ParticleStore& p, const Vec3& lo, const Vec3& hi, Real h, Real x, Real y,
                    Real radius)
{
    Real sum = 0;
    int n = 0;
    for (int j = 0; lo.y() + (j + 0.5) * h < hi.y(); ++j)
        for (int i = 0; lo.x() + (i + 0.5) * h < hi.x(); ++i)
        {
            const Real px = lo.x() + (i + 0.5) * h, py = lo.y() + (j + 0.5) * h;
            if ((px - x) * (px - x) + (py - y) * (py - y) > radius * radius) continue;
            Real top = lo.z();
            for (std::size_t s = 0; s < p.SphereCount(); ++s)
            {
                const Vec3& c = p.spherePosition[s];
                const Real d2 = p.sphereRadius[s] * p.sphereRadius[s] - (px - c.x()) * (px - c.x()) -
                                (py - c.y()) * (py - c.y());
                if (d2 > 0) top = std::max(top, c.z() + std::sqrt(d2));
            }
            sum += top;
            ++n;
        }
    return sum / n;
}
} // namespace

TEST_CASE("A vehicle body's local sinkage reads the bed's own surface under its lowest vertex",
          "[scene][vehicle][surface]")
{
    const std::string scene = GRIT_SOURCE_DIR "/tests/scenes/rover_rest_patch.yaml";
    Simulation sim(LoadScene(scene, Overrides("0.0")));
    std::vector<Real> row;
    sim.Sample(row);
    const ParticleStore& P = sim.Soil().Particles();
    Real rmax = 0;
    for (Real r : P.sphereRadius)
        rmax = std::max(rmax, r);
    const BedSpec& bed = *sim.GetScene().bed;
    const Vec3 margin = BedSurfaceMargin(bed);
    const Vec3 lo = bed.lo + margin;
    // The envelope's mean over the whole map: every point of it, the same brute force.
    const Vec3 hi = bed.hi - margin;
    const Real mapMean = EnvelopeAround(P, lo, hi, kTrackGridSpacing, 0.5 * (lo.x() + hi.x()),
                                        0.5 * (lo.y() + hi.y()), (hi - lo).head<2>().norm());
    int checked = 0;
    for (const PlacedMesh& m : sim.Meshes())
    {
        const int local = Column(sim, "body_" + m.name + "_local_sinkage");
        if (m.name.rfind("wheel_", 0) != 0) continue;
        INFO(m.name);
        REQUIRE(local >= 0);
        // The lowest vertex, found here from the placed mesh.
        Vec3 low = Vec3::Constant(1e300);
        for (const Vec3& v : m.mesh->vertices)
        {
            const Vec3 x = m.position + m.orientation * v;
            if (x.z() < low.z()) low = x;
        }
        const Real expected = sim.BedSurfaceHeight() +
                              EnvelopeAround(P, lo, hi, kTrackGridSpacing, low.x(), low.y(), 2 * rmax) -
                              mapMean - low.z();
        CHECK(row[std::size_t(local)] == Approx(expected).margin(1e-12));
        // Read against the mean surface instead, the same vertex gives the older sinkage column.
        const int mean = Column(sim, "body_" + m.name + "_sinkage");
        CHECK(row[std::size_t(mean)] == Approx(sim.BedSurfaceHeight() - low.z()).margin(1e-12));
        ++checked;
    }
    CHECK(checked == 4);

    // Moved 2 m along x, beyond the patch: the map says nothing there.
    Simulation off(LoadScene(scene, Overrides("2.0")));
    off.Sample(row);
    const int fl = Column(off, "body_wheel_fl_local_sinkage");
    REQUIRE(fl >= 0);
    CHECK(std::isnan(row[std::size_t(fl)]));
}

TEST_CASE("A vehicle's summary averages each wheel's soil loads, sinkages and slip over their finite values",
          "[scene][vehicle][surface]")
{
    // Four records, three in the time window; the local sinkage is NaN in the first of those (off
    // the bed), so its mean and spread are over the last two.
    Scene s =
        LoadScene(GRIT_SOURCE_DIR "/tests/scenes/rover_rest_patch.yaml",
                  {std::string("variables.bed_dir=") + GRIT_TEST_BED_DIR, "output.summary={time: [1, 3]}"});
    Table t;
    t.columns = {"time",
                 "kinetic_energy",
                 "contacts",
                 "body_wheel_fl_soil_fz",
                 "body_wheel_fl_sinkage",
                 "body_wheel_fl_local_sinkage",
                 "soil_fz_total"};
    const Real nan = std::nan("");
    t.rows = {{0, 1, 0, 0, 0.05, nan, 0},
              {1, 1, 0, 40, 0.01, nan, 200},
              {2, 1, 0, 50, 0.02, 0.015, 250},
              {3, 1, 0, 60, 0.03, 0.025, 300}};
    std::string window;
    const std::vector<SummaryEntry> e = Summarize(s, t, window);
    auto find = [&](const std::string& q) -> const SummaryEntry*
    {
        for (const auto& entry : e)
            if (entry.quantity == q) return &entry;
        return nullptr;
    };
    CHECK(window == "time in [1, 3] s");
    const SummaryEntry *fz = find("body_wheel_fl_soil_fz"), *sink = find("body_wheel_fl_sinkage"),
                       *local = find("body_wheel_fl_local_sinkage"), *total = find("soil_fz_total");
    REQUIRE(fz);
    REQUIRE(sink);
    REQUIRE(local);
    REQUIRE(total);
    CHECK(fz->mean == Approx(50));
    CHECK(fz->std == Approx(std::sqrt(200.0 / 3)));
    CHECK(fz->samples == 3);
    CHECK(sink->mean == Approx(0.02));
    CHECK(local->mean == Approx(0.02));
    CHECK(local->std == Approx(0.005));
    CHECK(local->samples == 2);
    CHECK(total->mean == Approx(250));
    // Columns this table lacks (another wheel, a slip) are left out, not read.
    CHECK(find("body_wheel_fr_soil_fz") == nullptr);
    CHECK(find("body_wheel_fl_slip") == nullptr);
    CHECK(find("kinetic_energy") != nullptr);

    // An expectation on the mean of nothing but NaN (the wheel off the bed) cannot pass, whatever
    // its tolerance; one on the window's finite part is read like the summary.
    ExpectSpec off;
    off.name = "off the bed";
    off.quantity = "body_wheel_fl_local_sinkage";
    off.stat = "mean";
    off.windowBy = "time";
    off.windowLo = 0;
    off.windowHi = 1;
    off.value = 0;
    off.absoluteTolerance = 1;
    ExpectSpec on = off;
    on.windowLo = 1;
    on.windowHi = 3;
    on.value = 0.02;
    on.absoluteTolerance = 1e-12;
    s.expects = {off, on};
    const std::vector<ExpectResult> r = Evaluate(s, t);
    REQUIRE(r.size() == 2);
    CHECK_FALSE(r[0].pass);
    CHECK(r[0].problem == "no finite values inside the window");
    CHECK(r[1].pass);
}
