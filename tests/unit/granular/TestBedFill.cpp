// The lattice fill that starts every bed, and the surface measure that reports a bed's level.
#include "Helpers.h"
#include "granular/BedFill.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
struct Centroid
{
    Vec3 mean = Vec3::Zero(), lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    std::size_t n = 0;
};

Centroid Measure(const ParticleStore& p, std::size_t first, std::size_t last)
{
    Centroid c;
    for (std::size_t k = first; k < last; ++k)
    {
        c.mean += p.position[k];
        c.lo = c.lo.cwiseMin(p.position[k]);
        c.hi = c.hi.cwiseMax(p.position[k]);
    }
    c.n = last - first;
    c.mean /= Real(c.n);
    return c;
}

grit::test::Scene SandScene(Real r)
{
    auto s = MakeScene(r);
    s.world->Materials().Add(Elastic("sand", 2.5e7, 0.25, 2600));
    return s;
}
} // namespace

TEST_CASE("A lattice fill spans its box evenly, with no empty band at the far walls", "[granular][bed]")
{
    // 1 cm spheres up to 1.2x with 5 % jitter: sites at least 2.67 cm apart. 0.5 m holds 18 of them
    // with 1.7 cm to spare, which a lattice spaced from lo alone (2.64 cm) left as a 2.5 cm empty band
    // at the +x and +y walls (the reduced rig's beds lost a row in eleven at +y that way and settled
    // tilted).
    auto s = SandScene(0.01);
    LatticeFill f;
    f.lo = Vec3(-0.25, -0.25, 0.0);
    f.hi = Vec3(0.25, 0.25, 0.1);
    f.count = std::size_t(1) << 30;
    f.templateId = s.sphere;
    f.scale = ScaleDistribution::Normal(0.1, 0.8, 1.2);
    const std::size_t n = FillLattice(*s.world, f);
    const ParticleStore& p = s.world->Particles();
    const Real reach = 0.012; // the largest sphere
    const Real spacing = 0.5 / 18;
    CHECK(n == 18u * 18u * 3u);
    const Centroid c = Measure(p, 0, n);
    // Centred to within the jitter's average (5 % of a spacing over 972 sites, well under 1 mm).
    CHECK(std::abs(c.mean.x()) < 5e-4);
    CHECK(std::abs(c.mean.y()) < 5e-4);
    // The outermost sites lie half a spacing (give or take the jitter) from either wall, and every
    // particle is inside the box.
    for (int a = 0; a < 2; ++a)
    {
        CHECK(c.lo[a] - f.lo[a] == Approx(0.5 * spacing).margin(0.05 * spacing));
        CHECK(f.hi[a] - c.hi[a] == Approx(0.5 * spacing).margin(0.05 * spacing));
        CHECK(c.lo[a] - f.lo[a] >= reach);
        CHECK(f.hi[a] - c.hi[a] >= reach);
    }
    // No two particles overlap, jittered towards each other or not.
    Real closest = 1e300;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
        {
            const Real d = (p.position[i] - p.position[j]).norm() - 0.01 * (p.scale[i] + p.scale[j]);
            closest = std::min(closest, d);
        }
    CHECK(closest > 0);
}

TEST_CASE("A partly filled layer takes sites at random, not row by row from one wall", "[granular][bed]")
{
    auto s = SandScene(0.01);
    LatticeFill f;
    f.lo = Vec3(-0.24, -0.24, 0.0);
    f.hi = Vec3(0.24, 0.24, 0.05);
    f.templateId = s.sphere;
    f.count = 21 * 21 + 150; // one full layer and a third of the next
    REQUIRE(FillLattice(*s.world, f) == f.count);
    const ParticleStore& p = s.world->Particles();
    const Centroid top = Measure(p, 21 * 21, f.count);
    // Row by row, 150 sites fill the first seven rows and a bit from -y: mean y -0.20 m. At random
    // the mean's spread is about 0.14 m / sqrt(150) = 1.1 cm.
    CHECK(std::abs(top.mean.y()) < 0.035);
    CHECK(std::abs(top.mean.x()) < 0.035);
    CHECK(top.lo.z() > 0.03); // all in the second layer (sites at z = 0.0375 m)
    CHECK(top.hi.y() > 0.15);
    CHECK(top.lo.y() < -0.15);
}

TEST_CASE("The surface measure recovers a plane's height and slopes", "[granular][bed]")
{
    // One sphere per 2 cm column, its top on z = 0.1 + 0.05 x - 0.02 y: the fit gives the slopes
    // exactly, and the rms is the plane's own spread about its mean.
    auto s = SandScene(0.005);
    const int nx = 20, ny = 10;
    const Vec3 lo(-0.2, -0.1, 0.0), hi(0.2, 0.1, 1.0);
    std::vector<Real> tops;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const Real x = lo.x() + 0.02 * (i + 0.5), y = lo.y() + 0.02 * (j + 0.5);
            const Real top = 0.1 + 0.05 * x - 0.02 * y;
            tops.push_back(top);
            s.world->AddClump(s.sphere, Vec3(x, y, top - 0.005));
            s.world->AddClump(s.sphere, Vec3(x, y, top - 0.03)); // a lower one in the same column
        }
    const SurfaceStats m = MeasureSurface(s.world->Particles(), lo, hi, nx, ny);
    Real var = 0;
    for (Real t : tops)
        var += (t - 0.1) * (t - 0.1) / Real(tops.size());
    CHECK(m.mean == Approx(0.1).epsilon(1e-12));
    CHECK(m.slopeX == Approx(0.05).epsilon(1e-9));
    CHECK(m.slopeY == Approx(-0.02).epsilon(1e-9));
    CHECK(m.rms == Approx(std::sqrt(var)).epsilon(1e-9));
    CHECK(m.slopeXError < 1e-12); // the tops lie on the plane
    CHECK(m.slopeYError < 1e-12);
    CHECK(Tilted(m)); // 0.05 along x, beyond 0.02 and the (zero) errors
    Real rms = 0;
    CHECK(SurfaceHeight(s.world->Particles(), lo, hi, nx, ny, &rms) == m.mean);
    CHECK(rms == m.rms);
}

TEST_CASE("The slopes' standard errors follow from the tops' scatter about the plane", "[granular][bed]")
{
    // A level surface roughened by a checkerboard of +-2 mm: on an even grid the checkerboard is
    // orthogonal to both linear trends, so the slopes come out 0 and the residuals are +-2 mm
    // exactly, giving se = sqrt(N e^2 / (N - 3) / sum(u^2)).
    auto s = SandScene(0.005);
    const int nx = 20, ny = 10;
    const Real e = 0.002;
    const Vec3 lo(-0.2, -0.1, 0.0), hi(0.2, 0.1, 1.0);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const Real top = 0.1 + ((i + j) % 2 ? e : -e);
            s.world->AddClump(s.sphere,
                              Vec3(lo.x() + 0.02 * (i + 0.5), lo.y() + 0.02 * (j + 0.5), top - 0.005));
        }
    const SurfaceStats m = MeasureSurface(s.world->Particles(), lo, hi, nx, ny);
    Real suu = 0, sww = 0;
    for (int i = 0; i < nx; ++i)
        suu += ny * std::pow((i + 0.5 - 0.5 * nx) * 0.02, 2);
    for (int j = 0; j < ny; ++j)
        sww += nx * std::pow((j + 0.5 - 0.5 * ny) * 0.02, 2);
    const Real n = nx * ny, var = n * e * e / (n - 3);
    CHECK(std::abs(m.slopeX) < 1e-12);
    CHECK(std::abs(m.slopeY) < 1e-12);
    CHECK(m.rms == Approx(e).epsilon(1e-9));
    CHECK(m.slopeXError == Approx(std::sqrt(var / suu)).epsilon(1e-9));
    CHECK(m.slopeYError == Approx(std::sqrt(var / sww)).epsilon(1e-9));
    CHECK_FALSE(Tilted(m));
}

TEST_CASE("A bed is tilted where a slope exceeds both 0.02 and three standard errors", "[granular][bed]")
{
    const auto surface = [](Real sx, Real ex, Real sy, Real ey)
    {
        SurfaceStats s;
        s.slopeX = sx;
        s.slopeXError = ex;
        s.slopeY = sy;
        s.slopeYError = ey;
        return s;
    };
    CHECK_FALSE(Tilted(surface(0.0008, 0.002, -0.0010, 0.003))); // a level bed of builder 2
    CHECK(Tilted(surface(0.002, 0.002, -0.15, 0.004)));          // a builder-1 bed's cross slope
    CHECK(Tilted(surface(0.021, 0.001, 0, 0.001)));              // just past 0.02 along x
    CHECK_FALSE(Tilted(surface(0.019, 0.001, 0, 0.001)));        // a precise but small slope
    CHECK_FALSE(Tilted(surface(0, 0.01, 0.029, 0.01)));          // 0.029 is under three errors of 0.01
    CHECK(Tilted(surface(0, 0.01, -0.031, 0.01)));               // 0.031 is over them
}

TEST_CASE("The upper envelope's mean is the sphere cap's volume over the window's area", "[granular][bed]")
{
    // A sphere of radius R centred on the window's base height: the envelope stands sqrt(R^2 - d^2)
    // above it within the sphere's disc and 0 outside, so its mean over a 2a x 2a window tends to
    // the hemisphere's volume (2/3) pi R^3 over 4 a^2 as the points come closer (the sum's error sits
    // at the disc's edge, where the cap's slope is infinite).
    auto s = SandScene(0.01);
    const Real R = 0.01, a = 0.02, base = 0.05;
    s.world->AddClump(s.sphere, Vec3(0, 0, base));
    // A second sphere wholly below the first changes nothing: the envelope is the highest, not a sum.
    s.world->AddClump(s.sphere, Vec3(0, 0, base - 0.002));
    const Vec3 lo(-a, -a, base), hi(a, a, 1.0);
    const Real exact = base + (2.0 / 3.0) * M_PI * R * R * R / (4 * a * a);
    Real last = 1e300;
    for (const auto& [h, tolerance] : {std::pair{R / 5, 1e-2}, {R / 10, 3e-3}, {R / 20, 1e-3}})
    {
        const Real m = UpperEnvelopeMean(s.world->Particles(), lo, hi, h);
        const Real error = std::abs(m - base) / (exact - base) - 1;
        INFO("spacing " << h << " m: mean " << m << " m");
        CHECK(std::abs(error) < tolerance);
        CHECK(std::abs(error) < last); // it converges
        last = std::abs(error);
    }
    // Away from every sphere the envelope is the window's base height.
    CHECK(UpperEnvelopeMean(s.world->Particles(), Vec3(0.05, 0.05, 0.01), Vec3(0.1, 0.1, 1), 0.005) ==
          Approx(0.01).epsilon(1e-14));
}

TEST_CASE("The upper envelope of a regular layer does not depend on where its points fall", "[granular][bed]")
{
    // One layer of touching spheres on a square lattice of cells 2r wide: over whole cells the
    // envelope's mean is r over each sphere's disc plus its cap, and the base 0 in the corners no
    // sphere covers: (pi r^2 r + (2/3) pi r^3) / (2r)^2 = (5 pi / 12) r, wherever the points fall.
    // Column tops would instead depend on how many sphere tops each column happens to catch.
    const Real r = 0.005;
    auto s = SandScene(r);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            s.world->AddClump(s.sphere, Vec3(-0.1 + 2 * r * (i + 0.5), -0.1 + 2 * r * (j + 0.5), r));
    const ParticleStore& p = s.world->Particles();
    const Real exact = 5 * M_PI / 12 * r;
    for (Real shift : {0.0, 0.0003, 0.0025}) // m: none, a little over half a point, a quarter cell
    {
        const Vec3 lo(-0.05 + shift, -0.05 + shift, 0), hi(0.05 + shift, 0.05 + shift, 1);
        INFO("window shifted by " << shift << " m");
        CHECK(UpperEnvelopeMean(p, lo, hi, r / 10) == Approx(exact).epsilon(6e-3));
        CHECK(UpperEnvelopeMean(p, lo, hi, r / 20) == Approx(exact).epsilon(4e-3));
    }
}

TEST_CASE("A fill box far too large for memory is refused with its estimate, not by bad_alloc",
          "[granular][bed]")
{
    // 1 cm spheres in a 10 km x 10 km x 0.1 m box: about 1.4e10 sites at 2.67 cm.
    auto s = SandScene(0.01);
    LatticeFill f;
    f.lo = Vec3(-5000, -5000, 0.0);
    f.hi = Vec3(5000, 5000, 0.1);
    f.count = std::size_t(1) << 40;
    f.templateId = s.sphere;
    f.scale = ScaleDistribution::Normal(0.1, 0.8, 1.2);
    CHECK_THROWS_WITH(FillLattice(*s.world, f), Catch::Contains("lattice sites") && Catch::Contains("1e8") &&
                                                    Catch::Contains("10000 x 10000 x 0.1 m"));
    CHECK(s.world->Particles().ClumpCount() == 0);
}
