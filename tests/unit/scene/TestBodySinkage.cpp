// A vehicle body's local sinkage: the bed's surface height, plus how far the upper envelope about the
// body's lowest vertex (over a grain's diameter each way) stands above the envelope's mean over the
// bed, minus that vertex's height. Checked at t = 0 against the envelope computed here by brute
// force from every sphere of the bed.
#include "SceneFiles.h"
#include "scene/BedFactory.h"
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
    const Vec3 lo(bed.lo.x() + margin.x(), bed.lo.y() + margin.y(), bed.lo.z());
    // The envelope's mean over the whole map: every point of it, the same brute force.
    const Vec3 hi(bed.hi.x() - margin.x(), bed.hi.y() - margin.y(), bed.hi.z());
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
