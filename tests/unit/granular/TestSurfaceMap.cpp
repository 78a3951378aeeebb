// The surface map against the closed form of one sphere's cap: z0 + sqrt(r^2 - d^2) above each grid
// point within r of its centre, the floor elsewhere, at two grid spacings.
#include "Helpers.h"
#include "granular/BedFill.h"
#include "granular/SurfaceMap.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace grit;
using namespace grit::test;

TEST_CASE("A surface map samples a sphere's cap and averages it about a point", "[granular][surface]")
{
    const Real r = 0.01, z0 = 0.05;
    for (const Real h : {0.004, 0.0025})
    {
        INFO("spacing " << h);
        Scene s = MakeScene(r);
        GranularWorld& w = *s.world;
        const MaterialId m = w.Materials().Add(Elastic("m", 1e7, 0.3, 2500));
        w.AddClump(s.sphere, Vec3(0, 0, z0), Quat::Identity(), 1, m);
        // Point k sits at lo + (k + 1/2) h: with lo = -5.5 h, point 5 of each axis is at 0.
        const Vec3 lo(-5.5 * h, -5.5 * h, 0), hi(5.5 * h, 5.5 * h, 1);
        const SurfaceMap map(w.Particles(), lo, hi, h);
        REQUIRE(map.CountX() == 11);
        REQUIRE(map.CountY() == 11);
        Real sum = 0;
        for (int j = 0; j < 11; ++j)
            for (int i = 0; i < 11; ++i)
            {
                const Real dx = (i - 5) * h, dy = (j - 5) * h, d2 = dx * dx + dy * dy;
                const Real expected = d2 < r * r ? z0 + std::sqrt(r * r - d2) : 0.0;
                CHECK(map.Height(i, j) == Approx(expected).margin(1e-15));
                sum += expected;
            }
        CHECK(map.Mean() == Approx(sum / 121).epsilon(1e-14));
        CHECK(UpperEnvelopeMean(w.Particles(), lo, hi, h) == map.Mean());
        // About the centre: the centre point alone, then it and its four nearest neighbours.
        CHECK(map.MeanAround(0, 0, 0.5 * h) == Approx(z0 + r).epsilon(1e-14));
        const Real ring = z0 + std::sqrt(r * r - h * h);
        CHECK(map.MeanAround(0, 0, 1.01 * h) == Approx((z0 + r + 4 * ring) / 5).epsilon(1e-14));
        // Beyond the sphere's reach the map reads the floor; outside its window, nothing.
        CHECK(map.MeanAround(5 * h, 5 * h, 0.5 * h) == 0.0);
        CHECK(std::isnan(map.MeanAround(6 * h, 0, h)));
        CHECK(std::isnan(map.MeanAround(0, -6 * h, h)));
        CHECK(std::isnan(map.MeanAround(std::nan(""), 0, h)));
        // A radius too small to reach any point inside the window.
        CHECK(std::isnan(map.MeanAround(0.5 * h, 0.5 * h, 0.1 * h)));
    }
}
