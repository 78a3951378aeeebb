// Chung & Ooi (2011) tests 1-3: normal impacts against the Hertz answer, and the restitution sweep.
#include "Helpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

using namespace grit;
using namespace grit::test;

namespace
{
struct ImpactResult
{
    Real deltaMax = 0, forceMax = 0, duration = 0, reboundRatio = 0;
};

// Runs one impact and measures peak overlap, peak force, contact duration (with the start and end
// interpolated between steps) and the ratio of separation to approach speed.
ImpactResult Run(GranularWorld& w, bool wall, Real vApproach, Real dt, Real r)
{
    w.SetTimeStep(dt);
    auto overlap = [&]
    {
        const auto& P = w.Particles();
        return wall ? r - P.position[0].z() : 2 * r - (P.position[1] - P.position[0]).norm();
    };
    ImpactResult out;
    Real prev = overlap(), tStart = -1, tEnd = -1;
    for (int s = 0; s < 2000000 && tEnd < 0; ++s)
    {
        w.Step();
        const Real d = overlap();
        if (prev <= 0 && d > 0) tStart = w.Time() - dt * d / (d - prev);
        if (prev > 0 && d <= 0) tEnd = w.Time() - dt * d / (d - prev);
        out.deltaMax = std::max(out.deltaMax, d);
        const Real f = wall ? w.WallForce(0).norm() : w.Particles().force[0].norm();
        out.forceMax = std::max(out.forceMax, f);
        prev = d;
    }
    REQUIRE(tStart >= 0);
    REQUIRE(tEnd > tStart);
    out.duration = tEnd - tStart;
    for (int s = 0; s < 20; ++s)
        w.Step();
    const auto& P = w.Particles();
    const Real vOut = wall ? P.velocity[0].z() : (P.velocity[1] - P.velocity[0]).x();
    out.reboundRatio = vOut / vApproach;
    return out;
}

ImpactResult SphereSphere(Real E, Real nu, Real rho, Real r, Real v, Real e, Real dtFraction)
{
    Scene s = MakeScene(r);
    const MaterialId m = s.world->Materials().Add(Elastic("m", E, nu, rho));
    s.world->Materials().SetPair(m, m, Pair(e));
    s.world->SetContactModel(HertzMindlin());
    const Real gap = 0.05 * r;
    s.world->AddClump(s.sphere, Vec3(-r - gap, 0, 0), Quat::Identity(), 1, m, Vec3(v, 0, 0));
    s.world->AddClump(s.sphere, Vec3(r + gap, 0, 0), Quat::Identity(), 1, m, Vec3(-v, 0, 0));
    const Real mass = rho * 4.0 / 3.0 * kPi * r * r * r;
    const Real Estar = 1.0 / (2 * (1 - nu * nu) / E);
    const HertzAnswer h = Hertz(Estar, r / 2, mass / 2, 2 * v);
    return Run(*s.world, false, 2 * v, dtFraction * h.duration, r);
}

ImpactResult SphereWall(Real E, Real nu, Real rho, Real r, Real v, Real e, Real dtFraction,
                        TensionPolicy policy = TensionPolicy::Allow)
{
    Scene s = MakeScene(r);
    const MaterialId m = s.world->Materials().Add(Elastic("m", E, nu, rho));
    const MaterialId wall = s.world->Materials().Add(Rigid("wall"));
    s.world->Materials().SetPair(m, m, Pair(e));
    s.world->Materials().SetPair(m, wall, Pair(e));
    s.world->SetContactModel(HertzMindlin(policy));
    s.world->AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    s.world->AddClump(s.sphere, Vec3(0, 0, 1.02 * r), Quat::Identity(), 1, m, Vec3(0, 0, -v));
    const Real mass = rho * 4.0 / 3.0 * kPi * r * r * r;
    const HertzAnswer h = Hertz(E / (1 - nu * nu), r, mass, v);
    return Run(*s.world, true, v, dtFraction * h.duration, r);
}

void CheckHertz(const ImpactResult& got, const HertzAnswer& want)
{
    CHECK(got.deltaMax == Approx(want.deltaMax).epsilon(0.01));
    CHECK(got.forceMax == Approx(want.forceMax).epsilon(0.01));
    CHECK(got.duration == Approx(want.duration).epsilon(0.01));
    CHECK(got.reboundRatio == Approx(1.0).epsilon(0.01));
}

// Reference rebound ratio of the damped Hertz contact, by RK4 on a dimensionless oscillator:
// x'' = -(x^(3/2) + 2 sqrt(5/6) beta sqrt(3/2) x^(1/4) x'), with the total force clipped at zero
// when `clip`. (S_n = 2 E* sqrt(R* delta) = 3/2 dF/d delta ... written in units where k = m = v0 = 1.)
Real ReboundRk4(Real e, bool clip)
{
    const Real beta = DampingRatioFromRestitution(e);
    auto acc = [&](Real x, Real v)
    {
        if (x <= 0) return 0.0;
        // F = k x^1.5 + c v with k = 1 (units), S_n = 1.5 k x^0.5, c = 2 sqrt(5/6) beta sqrt(S_n m).
        const Real c = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(1.5 * std::sqrt(x));
        Real f = x * std::sqrt(x) + c * v;
        if (clip) f = std::max(f, 0.0);
        return -f;
    };
    Real x = 0, v = 1, h = 1e-4;
    for (int s = 0; s < 10000000; ++s)
    {
        const Real k1x = v, k1v = acc(x, v);
        const Real k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const Real k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const Real k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        if (x <= 0 && s > 10) return -v;
    }
    return -1;
}
} // namespace

TEST_CASE("Chung-Ooi test 1: two glass spheres and two limestone spheres head-on", "[hertz][chung-ooi]")
{
    const Real fraction = GENERATE(1.0 / 60, 1.0 / 200);
    struct Case
    {
        Real E, nu, rho;
    };
    for (const Case c : {Case{4.8e10, 0.20, 2800}, Case{2.0e10, 0.25, 2500}})
    {
        const Real r = 0.010, v = 10.0;
        const Real mass = c.rho * 4.0 / 3.0 * kPi * r * r * r;
        const HertzAnswer h = Hertz(c.E / (2 * (1 - c.nu * c.nu)), r / 2, mass / 2, 2 * v);
        CheckHertz(SphereSphere(c.E, c.nu, c.rho, r, v, 1.0, fraction), h);
    }
}

TEST_CASE("Chung-Ooi test 1: the derived glass numbers of the reference table", "[hertz][chung-ooi]")
{
    const Real r = 0.010, mass = 2800 * 4.0 / 3.0 * kPi * r * r * r;
    const HertzAnswer h = Hertz(4.8e10 / (2 * (1 - 0.04)), r / 2, mass / 2, 20.0);
    CHECK(h.deltaMax == Approx(2.7411e-4).epsilon(2e-4));
    CHECK(h.forceMax == Approx(10697).epsilon(2e-4));
    CHECK(h.duration == Approx(4.0339e-5).epsilon(2e-4));
}

// Chung & Ooi tests 2 and 3: spheres of radius r (m) on a rigid plane at speed v (m/s), e = 1.
struct WallCase
{
    Real E, nu, rho;
};
void CheckOnRigidPlane(std::initializer_list<WallCase> cases, Real r, Real v, Real fraction)
{
    for (const WallCase& c : cases)
    {
        const Real mass = c.rho * 4.0 / 3.0 * kPi * r * r * r;
        CheckHertz(SphereWall(c.E, c.nu, c.rho, r, v, 1.0, fraction),
                   Hertz(c.E / (1 - c.nu * c.nu), r, mass, v));
    }
}

TEST_CASE("Chung-Ooi test 2: Al and Mg alloy spheres on a rigid plane", "[hertz][chung-ooi]")
{
    const Real fraction = GENERATE(1.0 / 60, 1.0 / 200);
    CheckOnRigidPlane({{7.0e10, 0.30, 2699}, {4.0e10, 0.35, 1800}}, 0.10, 0.2, fraction);
}

TEST_CASE("Chung-Ooi test 3: Al oxide and cast iron on a rigid plane, e = 1", "[hertz][chung-ooi]")
{
    const Real fraction = GENERATE(1.0 / 60, 1.0 / 200);
    CheckOnRigidPlane({{3.8e11, 0.23, 4000}, {1.0e11, 0.25, 7000}}, 0.0025, 3.9, fraction);
}

TEST_CASE("Chung-Ooi test 3 sweep: rebound equals nominal e when tension is allowed", "[hertz][restitution]")
{
    const Real fraction = GENERATE(1.0 / 60, 1.0 / 200);
    for (Real e : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0})
    {
        INFO("e = " << e << ", dt = tc * " << fraction);
        const ImpactResult r = SphereWall(3.8e11, 0.23, 4000, 0.0025, 3.9, e, fraction);
        CHECK(r.reboundRatio == Approx(e).epsilon(0.01));
    }
}

TEST_CASE("Restitution sweep with the normal force clipped at zero follows the clipped rule",
          "[hertz][restitution]")
{
    const Real fraction = GENERATE(1.0 / 60, 1.0 / 200);
    // The reference table's row, re-derived here by RK4 and checked against the table too.
    const std::vector<std::pair<Real, Real>> table = {{0.1, 0.2527}, {0.3, 0.3971}, {0.5, 0.5503},
                                                      {0.7, 0.7182}, {0.9, 0.9020}, {0.95, 0.9505}};
    for (const auto& [e, tabulated] : table)
    {
        INFO("e = " << e << ", dt = tc * " << fraction);
        const Real reference = ReboundRk4(e, true);
        CHECK(reference == Approx(tabulated).epsilon(0.002));
        const ImpactResult r = SphereWall(3.8e11, 0.23, 4000, 0.0025, 3.9, e, fraction, TensionPolicy::Clip);
        CHECK(r.reboundRatio == Approx(reference).epsilon(0.01));
    }
    // Without clipping the same oscillator gives the nominal e back.
    CHECK(ReboundRk4(0.3, false) == Approx(0.3).epsilon(0.002));
}
