// JKR cohesion (paper Eqs. 12-13): the force-overlap curve, pull-off force, and the bond's life.
#include "Helpers.h"
#include "contact/HertzMindlinJkr.h"
#include "granular/ContactParts.h"

#include <catch2/catch.hpp>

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

PairCoeffs Coeffs()
{
    MaterialTable t;
    const MaterialId m = t.Add(Elastic("m", kE, kNu, 3300));
    t.SetPair(m, m, Pair(0.35, 0.68, 0.0, kGamma));
    return t.Pair(m, m);
}

// Independent a(delta): bisection on Eq. 13 over the stable branch a >= a_c.
Real ContactRadiusBisect(Real delta, Real Estar, Real Rstar)
{
    const Real c = std::sqrt(kPi * kGamma / Estar);
    auto d = [&](Real a) { return a * a / Rstar - 2 * c * std::sqrt(a); };
    Real lo = std::pow(0.5 * c * Rstar, 2.0 / 3.0), hi = 1.0;
    for (int k = 0; k < 200; ++k)
    {
        const Real mid = 0.5 * (lo + hi);
        (d(mid) < delta ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
} // namespace

TEST_CASE("JKR force-overlap curve matches Eqs. 12-13 at several points", "[jkr]")
{
    const PairCoeffs c = Coeffs();
    HertzMindlinJkrModel model;
    const Real Rstar = kR / 2;
    const Real dc = parts::Jkr(kGamma, c.Estar, Rstar).deltaCrit;
    for (Real delta : {1e-4, 3e-5, 1e-5, 1e-6, 0.0, 0.3 * dc, 0.9 * dc})
    {
        std::vector<Real> hist(4, 0.0);
        hist[3] = 1; // already bonded
        bool touching = false;
        const Real f = ModelForce(model, c, delta, Rstar, hist, touching);
        const Real a = ContactRadiusBisect(delta, c.Estar, Rstar);
        const Real want =
            -4 * std::sqrt(kPi * kGamma * c.Estar) * std::pow(a, 1.5) + 4 * c.Estar * a * a * a / (3 * Rstar);
        INFO("delta = " << delta);
        CHECK(touching);
        CHECK(f == Approx(want).epsilon(1e-9));
    }
}

TEST_CASE("JKR contact radius: Newton from the last step's root finds the cold start's root", "[jkr]")
{
    // The model starts each step's solve of Eq. 13 from the contact's root of the step before. Any
    // start, near or far, either side of the root, at the fold or implausible, must give the same
    // root as the cold start (to round-off) and as bisection.
    const PairCoeffs c = Coeffs();
    const Real Rstar = kR / 2;
    const parts::Jkr jkr(kGamma, c.Estar, Rstar);
    const Real sFold = std::sqrt(jkr.aCrit);
    for (Real delta : {3e-4, 1e-4, 1e-5, 1e-7, 0.0, 0.5 * jkr.deltaCrit, 0.99 * jkr.deltaCrit})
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
    // The model keeps sqrt(a) in its history and reads it back the next step: a slow load cycle
    // through compression and tension gives Eq. 12 at every step.
    HertzMindlinJkrModel model;
    std::vector<Real> hist(4, 0.0);
    bool touching = false;
    const int steps = 400;
    for (int k = 1; k <= steps; ++k)
    {
        // From 1e-4 m of overlap out to 0.9 deltaCrit and back.
        const Real mid = 0.5 * (1e-4 + 0.9 * jkr.deltaCrit), amp = 0.5 * (1e-4 - 0.9 * jkr.deltaCrit);
        const Real delta = mid + amp * std::cos(2 * kPi * k / steps);
        const Real f = ModelForce(model, c, delta, Rstar, hist, touching);
        const Real a = ContactRadiusBisect(delta, c.Estar, Rstar);
        INFO("step " << k << ", delta = " << delta);
        REQUIRE(touching);
        CHECK(hist[3] == Approx(std::sqrt(a)).epsilon(1e-12));
        const Real want =
            -4 * std::sqrt(kPi * kGamma * c.Estar) * std::pow(a, 1.5) + 4 * c.Estar * a * a * a / (3 * Rstar);
        CHECK(f == Approx(want).epsilon(1e-9).margin(1e-12));
    }
}

TEST_CASE("JKR: bond forms at touch, persists past it, breaks at delta_c with -(5/3) pi gamma R*", "[jkr]")
{
    const PairCoeffs c = Coeffs();
    HertzMindlinJkrModel model;
    const Real Rstar = kR / 2;
    const parts::Jkr jkr(kGamma, c.Estar, Rstar);
    // Analytic end of the branch: a_c = (pi gamma R*^2 / (4 E*))^(1/3), delta_c = a_c^2/R* - 2 sqrt(pi gamma
    // a_c / E*).
    const Real ac = std::cbrt(kPi * kGamma * Rstar * Rstar / (4 * c.Estar));
    const Real dcWant = ac * ac / Rstar - 2 * std::sqrt(kPi * kGamma * ac / c.Estar);
    CHECK(jkr.deltaCrit == Approx(dcWant).epsilon(1e-12));
    CHECK(model.InteractionRange(c, Rstar) == Approx(-dcWant).epsilon(1e-12));
    std::vector<Real> hist(4, 0.0);
    bool touching = true;
    // Approaching from a gap: no force until touch.
    CHECK(ModelForce(model, c, 0.5 * dcWant, Rstar, hist, touching) == 0.0);
    CHECK_FALSE(touching);
    ModelForce(model, c, 1e-6, Rstar, hist, touching);
    CHECK(touching);
    // Separating: still bonded just above delta_c, with the displacement-controlled minimum force there.
    const Real fEnd = ModelForce(model, c, dcWant * (1 - 1e-9), Rstar, hist, touching);
    CHECK(touching);
    CHECK(fEnd == Approx(-5.0 / 3.0 * kPi * kGamma * Rstar).epsilon(1e-4));
    ModelForce(model, c, dcWant * (1 + 1e-6), Rstar, hist, touching);
    CHECK_FALSE(touching);
    CHECK(hist[3] == 0.0);
}

TEST_CASE("JKR pull-off under force control: -3 pi gamma R* within 0.5 %", "[jkr]")
{
    // A sphere bonded to a rigid plane, pulled by an external force ramped slowly until it leaves.
    const Real ramp = GENERATE(8.0, 16.0); // ramp time, s
    Scene s = MakeScene(kR);
    auto& w = *s.world;
    const MaterialId m = w.Materials().Add(Elastic("m", kE, kNu, 3300));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(m, m, Pair(0.35, 0.68, 0, kGamma));
    w.Materials().SetPair(m, wall, Pair(0.1, 0.68, 0, kGamma));
    w.SetContactModel(std::make_unique<HertzMindlinJkrModel>());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    w.AddClump(s.sphere, Vec3(0, 0, kR - 1e-7), Quat::Identity(), 1, m);
    w.SetTimeStepFraction(0.2);
    const Real Fpull = 3 * kPi * kGamma * kR; // R* = R against a flat wall
    Real maxTension = 0;
    for (std::size_t k = 0; w.Time() < 2 * ramp && k < 100000000; ++k)
    {
        w.Particles().externalForce[0] = Vec3(0, 0, 1.5 * Fpull * w.Time() / ramp);
        w.Step();
        if (w.TouchingWallCount() == 0 && w.Time() > 0.1) break;
        maxTension = std::max(maxTension, w.WallForce(0).z());
    }
    INFO("ramp " << ramp << " s");
    CHECK(w.TouchingWallCount() == 0);
    CHECK(maxTension == Approx(Fpull).epsilon(0.005));
}
