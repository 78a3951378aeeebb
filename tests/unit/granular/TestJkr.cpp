// JKR cohesion (paper Eqs. 12-13) as EDEM documents it: one force curve on approach and retreat from
// EDEM's delta_c, pull-off under force control, no energy lost over a cycle, and gamma = 0 being
// hertz_mindlin bit for bit.
#include "Helpers.h"
#include "contact/HertzMindlinJkr.h"
#include "core/Random.h"
#include "granular/ContactParts.h"

#include <catch2/catch.hpp>

#include <cstring>

using namespace grit;
using namespace grit::test;

namespace
{
constexpr Real kE = 2.5e7, kNu = 0.25, kGamma = 9.0, kR = 0.0095; // GEMM-like, 1308's gamma

// Evaluates the model on one contact with the given overlap and history; returns the normal force.
Real ModelForce(const ContactModel& model, const PairCoeffs& c, Real delta, Real Rstar,
                std::vector<Real>& hist, bool& touching)
{
    const OneContact r =
        ComputeOne(model, c, delta, Vec3::UnitZ(), Vec3::Zero(), Rstar, 1.0, 1e-5, hist.data());
    touching = r.touching;
    return r.force.z();
}

PairCoeffs Coeffs(Real gamma = kGamma)
{
    MaterialTable t;
    const MaterialId m = t.Add(Elastic("m", kE, kNu, 3300));
    t.SetPair(m, m, Pair(0.35, 0.68, 0.0, gamma));
    return t.Pair(m, m);
}

// Independent a(delta): bisection on Eq. 13 over the stable branch, right of the fold
// a_f = (pi gamma R*^2 / (4 E*))^(1/3).
Real ContactRadiusBisect(Real delta, Real Estar, Real Rstar)
{
    const Real c = std::sqrt(kPi * kGamma / Estar);
    auto d = [&](Real a) { return a * a / Rstar - 2 * c * std::sqrt(a); };
    Real lo = std::cbrt(kPi * kGamma * Rstar * Rstar / (4 * Estar)), hi = 1.0;
    for (int k = 0; k < 200; ++k)
    {
        const Real mid = 0.5 * (lo + hi);
        (d(mid) < delta ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Eq. 12 at contact radius a.
Real JkrForce(Real a, Real Estar, Real Rstar)
{
    return -4 * std::sqrt(kPi * kGamma * Estar) * std::pow(a, 1.5) + 4 * Estar * a * a * a / (3 * Rstar);
}

// EDEM's documented range: delta_c = a_c^2 / R* - sqrt(4 pi gamma a_c / E*),
// a_c = [9 pi gamma R*^2 / (2 E*) (3/4 - 1/sqrt(2))]^(1/3).
Real EdemDeltaC(Real Estar, Real Rstar)
{
    const Real ac = std::cbrt(9 * kPi * kGamma * Rstar * Rstar / (2 * Estar) * (0.75 - 1 / std::sqrt(2.0)));
    return ac * ac / Rstar - std::sqrt(4 * kPi * kGamma * ac / Estar);
}
} // namespace

TEST_CASE("JKR: EDEM's delta_c, 0.35 % short of the fold of Eq. 13, is the model's range", "[jkr]")
{
    const PairCoeffs c = Coeffs();
    const Real Rstar = kR / 2;
    const parts::Jkr jkr(kGamma, c.Estar, Rstar);
    const Real dc = EdemDeltaC(c.Estar, Rstar);
    CHECK(jkr.deltaCut == Approx(dc).epsilon(1e-12));
    HertzMindlinJkrModel model;
    CHECK(model.InteractionRange(c, Rstar) == Approx(-dc).epsilon(1e-12));
    // The fold (end of the stable branch) lies 0.35 % beyond it.
    const Real af = std::cbrt(kPi * kGamma * Rstar * Rstar / (4 * c.Estar));
    const Real dFold = af * af / Rstar - 2 * std::sqrt(kPi * kGamma * af / c.Estar);
    CHECK(dc / dFold == Approx(0.99655).epsilon(2e-5));
}

TEST_CASE("JKR force-overlap curve matches Eqs. 12-13 in overlap and across the gap, from no history",
          "[jkr]")
{
    const PairCoeffs c = Coeffs();
    HertzMindlinJkrModel model;
    const Real Rstar = kR / 2;
    const Real dc = EdemDeltaC(c.Estar, Rstar);
    for (Real delta : {1e-4, 3e-5, 1e-5, 1e-6, 0.0, 0.3 * dc, 0.9 * dc, 0.999999 * dc})
    {
        std::vector<Real> hist(4, 0.0); // no history: the curve is the same on approach
        bool touching = false;
        const Real f = ModelForce(model, c, delta, Rstar, hist, touching);
        INFO("delta = " << delta);
        CHECK(touching);
        CHECK(f ==
              Approx(JkrForce(ContactRadiusBisect(delta, c.Estar, Rstar), c.Estar, Rstar)).epsilon(1e-9));
    }
    // Beyond delta_c: nothing, and the history is released.
    std::vector<Real> hist = {1e-6, 2e-6, 0, 0.01};
    bool touching = true;
    CHECK(ModelForce(model, c, 1.000001 * dc, Rstar, hist, touching) == 0.0);
    CHECK_FALSE(touching);
    CHECK(hist == std::vector<Real>(4, 0.0));
}

TEST_CASE("JKR contact radius: Newton from the last step's root finds the cold start's root", "[jkr]")
{
    // The model starts each step's solve of Eq. 13 from the contact's root of the step before. Any
    // start, near or far, either side of the root, at the fold or implausible, must give the same
    // root as the cold start (to round-off) and as bisection.
    const PairCoeffs c = Coeffs();
    const Real Rstar = kR / 2;
    const parts::Jkr jkr(kGamma, c.Estar, Rstar);
    const Real sFold = std::sqrt(jkr.aFold);
    for (Real delta : {3e-4, 1e-4, 1e-5, 1e-7, 0.0, 0.5 * jkr.deltaCut, jkr.deltaCut})
    {
        const Real cold = std::max(parts::Jkr::RootOfA(delta, jkr.c, Rstar, 0.0), sFold);
        const Real sBisect = std::sqrt(ContactRadiusBisect(delta, c.Estar, Rstar));
        CHECK(cold == Approx(sBisect).epsilon(1e-12));
        for (Real guess : {cold * (1 + 1e-9), cold * (1 - 1e-9), cold * 1.01, cold * 0.99, cold * 1.2,
                           cold * 0.8, cold * 3.0, sFold, 1.001 * sFold, 1.0, -1.0})
        {
            INFO("delta = " << delta << ", guess = " << guess << ", root = " << cold);
            const Real warm = std::max(parts::Jkr::RootOfA(delta, jkr.c, Rstar, guess), sFold);
            CHECK(warm == Approx(cold).epsilon(1e-14));
        }
    }
}

TEST_CASE("JKR: one curve on approach and retreat, attraction from delta_c, no energy lost over a cycle",
          "[jkr]")
{
    // A slow (quasi-static, so undamped) cycle from outside the range, through touch into compression
    // and back out, with the history the model keeps. EDEM's JKR follows one curve both ways: the
    // force at equal overlap is equal, attraction starts on approach at delta_c, and the work over
    // the closed cycle is zero. A bond that forms only at touch would lose its hysteresis loop.
    const PairCoeffs c = Coeffs();
    HertzMindlinJkrModel model;
    const Real Rstar = kR / 2;
    const Real dc = EdemDeltaC(c.Estar, Rstar);
    const int n = 2000;
    const Real lo = 1.5 * dc, hi = 5e-5;
    std::vector<Real> deltas(n + 1), up(n + 1), down(n + 1);
    for (int k = 0; k <= n; ++k)
        deltas[k] = lo + (hi - lo) * k / n;
    std::vector<Real> hist(4, 0.0);
    bool touching = false;
    for (int k = 0; k <= n; ++k)
    {
        up[k] = ModelForce(model, c, deltas[k], Rstar, hist, touching);
        INFO("approach, delta = " << deltas[k]);
        CHECK(touching == (deltas[k] >= dc));
        if (deltas[k] < dc) CHECK(up[k] == 0.0);
        if (deltas[k] >= dc && deltas[k] < 0) CHECK(up[k] < 0.0);
    }
    for (int k = n; k >= 0; --k)
        down[k] = ModelForce(model, c, deltas[k], Rstar, hist, touching);
    Real work = 0, scale = 0, attract = 0;
    for (int k = 0; k <= n; ++k)
    {
        INFO("delta = " << deltas[k]);
        CHECK(down[k] == Approx(up[k]).epsilon(1e-9).margin(1e-15));
        if (k < n)
        {
            // Trapezoidal work in (approach) and out (retreat) over the same points.
            const Real dd = deltas[k + 1] - deltas[k];
            work += 0.5 * (up[k] + up[k + 1]) * dd - 0.5 * (down[k] + down[k + 1]) * dd;
            scale += 0.5 * std::abs(up[k] + up[k + 1]) * dd;
            attract = std::min(attract, up[k]);
        }
    }
    // Attraction reaches (within the grid) the force-controlled pull-off -3 pi gamma R* in the gap.
    CHECK(attract == Approx(-3 * kPi * kGamma * Rstar).epsilon(1e-3));
    INFO("work over the cycle " << work << " J of " << scale << " J");
    CHECK(std::abs(work) <= 1e-12 * scale);
}

TEST_CASE("JKR pull-off under force control: -3 pi gamma R* within 0.5 %", "[jkr]")
{
    // A sphere bonded to a rigid plane, pulled by an external force ramped slowly until it leaves.
    // Two ramp times (s) at two step sizes, 5 % and 10 % of the Rayleigh step.
    const auto [ramp, fraction] = GENERATE(std::make_pair(8.0, 0.05), std::make_pair(16.0, 0.1));
    Scene s = MakeScene(kR);
    auto& w = *s.world;
    const MaterialId m = w.Materials().Add(Elastic("m", kE, kNu, 3300));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(m, m, Pair(0.35, 0.68, 0, kGamma));
    w.Materials().SetPair(m, wall, Pair(0.1, 0.68, 0, kGamma));
    w.SetContactModel(std::make_unique<HertzMindlinJkrModel>());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    w.AddClump(s.sphere, Vec3(0, 0, kR - 1e-7), Quat::Identity(), 1, m);
    w.SetTimeStepFraction(fraction);
    const Real Fpull = 3 * kPi * kGamma * kR; // R* = R against a flat wall
    Real maxTension = 0;
    for (std::size_t k = 0; w.Time() < 2 * ramp && k < 100000000; ++k)
    {
        w.Particles().externalForce[0] = Vec3(0, 0, 1.5 * Fpull * w.Time() / ramp);
        w.Step();
        if (w.TouchingWallCount() == 0 && w.Time() > 0.1) break;
        maxTension = std::max(maxTension, w.WallForce(0).z());
    }
    INFO("ramp " << ramp << " s, dt " << fraction << " of the Rayleigh step");
    CHECK(w.TouchingWallCount() == 0);
    CHECK(maxTension == Approx(Fpull).epsilon(0.005));
}

TEST_CASE("hertz_mindlin_jkr at gamma = 0 gives hertz_mindlin's forces bit for bit", "[jkr][hertz]")
{
    // Random contact sequences (loading, sliding, sticking, unloading, out of touch) through both
    // models, each with its own history: forces, rolling loads and tangential histories identical.
    const PairCoeffs c = Coeffs(0.0);
    HertzMindlinJkrModel jkr;
    auto hm = HertzMindlin();
    Random rng(42);
    auto uniform = [&](Real a, Real b) { return a + (b - a) * rng.Uniform(); };
    int touches = 0, slides = 0;
    for (int seq = 0; seq < 200; ++seq)
    {
        std::vector<Real> hj(4, 0.0), hh(3, 0.0);
        Vec3 n = Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized();
        for (int k = 0; k < 50; ++k)
        {
            n = (n + 0.01 * Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))).normalized();
            const Real delta = uniform(-1e-5, 2e-4);
            const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const Vec3 vs = v + Vec3(uniform(-0.01, 0.01), uniform(-0.01, 0.01), uniform(-0.01, 0.01));
            const Real Rstar = uniform(0.003, 0.01), mstar = uniform(1e-3, 1e-2);
            const OneContact a = ComputeOne(jkr, c, delta, n, v, Rstar, mstar, 2e-5, hj.data(), &vs);
            const OneContact b = ComputeOne(*hm, c, delta, n, v, Rstar, mstar, 2e-5, hh.data(), &vs);
            REQUIRE(a.touching == b.touching);
            REQUIRE(std::memcmp(a.force.data(), b.force.data(), sizeof(Vec3)) == 0);
            REQUIRE(std::memcmp(&a.rollingLoad, &b.rollingLoad, sizeof(Real)) == 0);
            REQUIRE(std::memcmp(hj.data(), hh.data(), 3 * sizeof(Real)) == 0);
            touches += a.touching;
            const Vec3 ft = a.force - n * n.dot(a.force);
            const Real Fel = delta > 0 ? 4.0 / 3.0 * c.Estar * std::sqrt(Rstar * delta) * delta : 0.0;
            slides += a.touching && ft.norm() >= 0.999999 * c.mus * Fel;
        }
    }
    // Both regimes were exercised.
    CHECK(touches > 1000);
    CHECK(slides > 100);
}
