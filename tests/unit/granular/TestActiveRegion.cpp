// The active region (ActiveRegion.h): frozen soil is exactly still, keeps its forces, wakes as a
// body or moving soil reaches it, and changes the motion it takes part in only by the one step a
// wake waits, an error that shrinks with the step.
#include "Helpers.h"
#include "core/Parallel.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
constexpr Real kR = 0.005, kE = 1e7, kNu = 0.25, kRho = 2500; // m, Pa, -, kg/m^3

/// A body's wall: a ball of radius R (m) at centre c moving at v (m/s), with a bounding sphere.
class BallWall : public Wall
{
public:
    Vec3 c = Vec3::Zero(), v = Vec3::Zero();
    Real R = 0.02, moved = 0;
    int Query(const Vec3& x, Real r, Real margin, WallContactGeometry* out, int capacity) const override
    {
        const Vec3 d = x - c;
        const Real dist = d.norm(), gap = dist - R - r;
        if (gap > margin || capacity < 1 || dist == 0) return 0;
        out[0].overlap = -gap;
        out[0].normal = d / dist;
        out[0].point = c + R * out[0].normal;
        out[0].velocity = v;
        out[0].feature = 0;
        return 1;
    }
    Real Motion() const override { return moved; }
    void ResetMotion() override { moved = 0; }
    void RestoreMotion(Real m) override { moved = m; }
    bool Bounds(Vec3& centre, Real& radius) const override
    {
        centre = c;
        radius = R;
        return true;
    }
    void Advance(Real dt)
    {
        c += dt * v;
        moved += dt * v.norm();
    }
};

ActiveRegionSettings On(Real margin = 0.01, Real restTime = 0, Real restSpeed = 2e-3)
{
    ActiveRegionSettings a;
    a.enabled = true;
    a.margin = margin;
    a.restTime = restTime;
    a.restSpeed = restSpeed;
    return a;
}

/// A row of `n` spheres along x from the origin, `gap` apart (m; no force between them), no gravity, elastic
/// and frictionless, stepped at `fraction` of the Rayleigh step; with `striker`, one more sphere 0.1 mm
/// before the row moving into it at v0 (m/s).
std::unique_ptr<GranularWorld> Row(const ActiveRegionSettings& a, Real fraction, int n, bool striker, Real v0,
                                   Real gap = 1e-6)
{
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.activeRegion = a;
    auto w = std::make_unique<GranularWorld>(ws);
    const TemplateId t = w->AddTemplate(ClumpTemplate("sphere", {{Vec3::Zero(), kR}}));
    const MaterialId m = w->Materials().Add(Elastic("m", kE, kNu, kRho));
    w->Materials().SetPair(m, m, Pair(1.0, 0.0));
    for (int k = 0; k < n; ++k)
        w->AddClump(t, Vec3((2 * kR + gap) * k, 0, 0), Quat::Identity(), 1, m);
    if (striker) w->AddClump(t, Vec3(-2 * kR - 1e-4, 0, 0), Quat::Identity(), 1, m, Vec3(v0, 0, 0));
    w->SetContactModel(HertzMindlin());
    w->SetTimeStepFraction(fraction);
    return w;
}
} // namespace

TEST_CASE("A struck frozen row (Newton's cradle) ends as the row that was never frozen, closer at a "
          "smaller step",
          "[active]")
{
    const Real v0 = 0.1; // m/s
    const int n = 5;
    Real error[2] = {0, 0};
    int run = 0;
    for (const Real fraction : {0.05, 0.025})
    {
        // Freezing zeroes velocities below the rest speed: at 1e-6 v0 that is far below the error
        // of the wake's one-step wait measured here.
        auto on = Row(On(0.01, 0, 1e-6 * v0), fraction, n, true, v0);
        auto off = Row(ActiveRegionSettings(), fraction, n, true, v0);
        // The striker reaches the row after 1 ms; the contact waves take a few Hertz durations.
        const Real tc =
            Hertz(kE / (2 * (1 - kNu * kNu)), kR / 2, kRho * 4.0 / 3.0 * kPi * kR * kR * kR / 2, v0).duration;
        const std::size_t steps = std::size_t((1e-3 + 12 * tc) / on->TimeStep());
        on->Step(3);
        CHECK(on->Activity().FrozenCount() == std::size_t(n)); // the row, not the striker
        on->Step(steps - 3);
        off->Step(steps);
        CHECK(on->Activity().FrozenCount() < std::size_t(n));
        Real worst = 0;
        const Real mv0 = on->Particles().mass[n] * v0;
        for (int k = 0; k <= n; ++k)
            worst = std::max(worst, (on->Particles().velocity[k] - off->Particles().velocity[k]).norm() / v0);
        INFO("step " << fraction << " of Rayleigh: largest velocity difference " << worst << " v0; last ball "
                     << off->Particles().velocity[n - 1].x() / v0 << " v0");
        // The far ball takes most of the momentum: the wave really crossed the row.
        CHECK(off->Particles().velocity[n - 1].x() > 0.5 * v0);
        CHECK(worst < 0.02);
        // A woken sphere waits one step: momentum is lost only while a frozen one is pushed.
        CHECK(std::abs(on->Momentum().x() - mv0) / mv0 < 0.01);
        error[run++] = worst;
    }
    CHECK(error[1] < 0.75 * error[0]);
}

TEST_CASE("A body approaching frozen spheres wakes them before it touches them: the same bits as with "
          "no freezing",
          "[active]")
{
    auto make = [](const ActiveRegionSettings& a)
    {
        // The second sphere 5 cm on: only the body wakes the first, and it never reaches the second.
        auto w = Row(a, 0.05, 2, false, 0, 0.05);
        auto ball = std::make_unique<BallWall>();
        ball->c = Vec3(-0.028, 0, 0.002); // 3 mm from the first sphere
        ball->v = Vec3(0.05, 0, 0);
        ball->material = 0;
        w->AddWall(std::move(ball));
        return w;
    };
    auto on = make(On(0.001)), off = make(ActiveRegionSettings());
    auto& ballOn = static_cast<BallWall&>(on->GetWall(0));
    auto& ballOff = static_cast<BallWall&>(off->GetWall(0));
    bool frozenSeen = false, touched = false;
    for (int s = 0; s < 5000; ++s)
    {
        on->Step();
        off->Step();
        ballOn.Advance(on->TimeStep());
        ballOff.Advance(off->TimeStep());
        frozenSeen |= on->Activity().FrozenCount() == 2;
        touched |= on->TouchingWallCount() > 0;
        REQUIRE(on->StateHash() == off->StateHash());
    }
    CHECK(frozenSeen);
    CHECK(touched);
    CHECK(on->Activity().FrozenCount() == 1);
    CHECK(on->Particles().velocity[0].x() > 0.01); // pushed along by the ball
}

TEST_CASE("A frozen bed keeps carrying its weight, bit for bit, through neighbour-list rebuilds", "[active]")
{
    WorldSettings ws;
    ws.gravity = Vec3(0, 0, -9.81);
    ws.activeRegion = On(0.01, 0.01);
    ws.rebuildEvery = 20; // rebuilds although nothing moves: the frozen pairs are evaluated again
    GranularWorld w(ws);
    const TemplateId t = w.AddTemplate(ClumpTemplate("sphere", {{Vec3::Zero(), kR}}));
    const MaterialId m = w.Materials().Add(Elastic("m", kE, kNu, kRho));
    w.Materials().SetPair(m, m, Pair(0.3, 0.5));
    const std::size_t floor = w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), m));
    // Two layers: a square of 4 x 4 on the floor and 3 x 3 in its hollows.
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            w.AddClump(t, Vec3(2 * kR * i, 2 * kR * j, kR), Quat::Identity(), 1, m);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            w.AddClump(t, Vec3(2 * kR * i + kR, 2 * kR * j + kR, kR + std::sqrt(2.0) * kR + 1e-4),
                       Quat::Identity(), 1, m);
    w.SetContactModel(HertzMindlin());
    w.SetTimeStepFraction(0.1);
    Real weight = 0;
    for (Real mass : w.Particles().mass)
        weight += 9.81 * mass;
    std::size_t steps = 0;
    while (w.Activity().FrozenCount() < w.Particles().ClumpCount() && steps < 200000)
    {
        w.Step();
        ++steps;
    }
    REQUIRE(w.Activity().FrozenCount() == w.Particles().ClumpCount());
    const Vec3 f0 = w.WallForce(floor);
    const std::uint64_t h0 = w.StateHash();
    const std::size_t rebuilds = w.RebuildCount();
    w.Step(200);
    CHECK(w.RebuildCount() >= rebuilds + 9);
    CHECK(w.StateHash() == h0);
    CHECK(w.WallForce(floor) == f0);
    CHECK(w.Activity().FrozenCount() == w.Particles().ClumpCount()); // no spurious wake
    // At rest by the rule (net force below 5 % of each weight), the floor carries the weight.
    INFO("floor force " << f0.z() << " N, weight " << weight << " N");
    CHECK(std::abs(f0.z() + weight) < 0.05 * weight);
}

TEST_CASE("A run with frozen particles resumes from a checkpoint bit for bit", "[active]")
{
    auto a = Row(On(), 0.05, 5, true, 0.1);
    a->Step(20); // the row frozen, the striker about to hit
    REQUIRE(a->Activity().FrozenCount() == 5);
    const GranularWorld::Checkpoint c = a->SaveCheckpoint();
    auto b = Row(On(), 0.05, 5, true, 0.1);
    b->RestoreCheckpoint(c);
    REQUIRE(b->Activity().FrozenCount() == 5);
    a->Step(300);
    b->Step(300);
    CHECK(a->StateHash() == b->StateHash());
    CHECK(a->Activity().FrozenClumpSteps() == b->Activity().FrozenClumpSteps());
}

TEST_CASE("Active-region settings out of range are refused with their names", "[active]")
{
    ActiveRegionSettings a = On();
    a.restSpeed = 0;
    auto w = Row(a, 0.05, 2, false, 0);
    CHECK_THROWS_WITH(w->Step(), Catch::Contains("rest speed"));
    a = On();
    a.margin = -1;
    w = Row(a, 0.05, 2, false, 0);
    CHECK_THROWS_WITH(w->Step(), Catch::Contains("margin"));
}
