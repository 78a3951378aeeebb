// A spinning asymmetric clump in free flight: angular momentum and energy are conserved.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("Free asymmetric clump conserves angular momentum (round-off) and energy", "[clump][integrator]")
{
    const Real dt = GENERATE(1e-4, 4e-4);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    GranularWorld w(ws);
    const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    w.Materials().SetPair(m, m, Pair(0.5, 0.5));
    const TemplateId t = w.AddTemplate(ClumpTemplate(
        "tri",
        {{Vec3(0, 0, 0), 0.01}, {Vec3(0.012, 0.004, -0.002), 0.008}, {Vec3(-0.003, 0.011, 0.006), 0.006}}));
    // Spin about an axis near the intermediate one, the hard case (it tumbles).
    w.AddClump(t, Vec3::Zero(), Quat(Eigen::AngleAxis<Real>(0.3, Vec3(1, 2, 3).normalized())), 1, m,
               Vec3(0.1, 0, 0), Vec3(3, 40, 5));
    w.SetContactModel(HertzMindlin());
    w.SetTimeStep(dt);
    w.Step(1);
    const Vec3 L0 = w.Particles().angularMomentum[0];
    const Real E0 = w.KineticEnergy();
    Real worstE = 0;
    for (int k = 0; k < 10000; ++k)
    {
        w.Step();
        worstE = std::max(worstE, std::abs(w.KineticEnergy() - E0) / E0);
    }
    const Vec3 L1 = w.Particles().angularMomentum[0];
    INFO("dt = " << dt);
    CHECK((L1 - L0).norm() < 1e-12 * L0.norm());
    CHECK(worstE < 1e-3);
    // The body really tumbled: its angular velocity changed direction.
    CHECK(w.Particles().angularVelocity[0].normalized().dot(Vec3(3, 40, 5).normalized()) < 0.999);
    CHECK(w.Particles().position[0].x() == Approx(0.1 * w.Time()).epsilon(1e-12));
}

TEST_CASE("Energy error of the free rotation shrinks as dt^2 (second order)", "[clump][integrator]")
{
    auto run = [](Real dt)
    {
        WorldSettings ws;
        ws.gravity = Vec3::Zero();
        GranularWorld w(ws);
        const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
        w.Materials().SetPair(m, m, Pair(0.5));
        // An asymmetric clump: symmetric ones turn by the exact solution (next test).
        const TemplateId t = w.AddTemplate(ClumpTemplate("tri", {{Vec3(0, 0, 0), 0.01},
                                                                 {Vec3(0.012, 0.004, -0.002), 0.008},
                                                                 {Vec3(-0.003, 0.011, 0.006), 0.006}}));
        w.AddClump(t, Vec3::Zero(), Quat::Identity(), 1, m, Vec3::Zero(), Vec3(20, 5, 1));
        w.SetContactModel(HertzMindlin());
        w.SetTimeStep(dt);
        w.Step(1);
        const Real E0 = w.KineticEnergy();
        Real worst = 0;
        while (w.Time() < 0.5)
        {
            w.Step();
            worst = std::max(worst, std::abs(w.KineticEnergy() - E0) / E0);
        }
        return worst;
    };
    const Real e1 = run(2e-3), e2 = run(1e-3);
    CHECK(e1 > 0);
    CHECK(e1 / e2 == Approx(4.0).epsilon(0.25));
}

namespace
{
// Reference orientation of a torque-free body: classical RK4 on dq/dt = 1/2 (0, omega) q with
// omega = R diag(1/I) R^T L and fixed world L, at a step far below the world's.
Quat ReferenceOrientation(Quat q, const Vec3& L, const Vec3& I, Real T, int steps)
{
    const Real h = T / steps;
    auto rate = [&](const Eigen::Vector4d& y)
    {
        const Quat qq(y[0], y[1], y[2], y[3]);
        const Mat3 R = qq.normalized().toRotationMatrix();
        const Vec3 w = R * I.cwiseInverse().cwiseProduct(R.transpose() * L);
        const Quat d = Quat(0, w.x(), w.y(), w.z()) * qq;
        return Eigen::Vector4d(0.5 * d.w(), 0.5 * d.x(), 0.5 * d.y(), 0.5 * d.z());
    };
    Eigen::Vector4d y(q.w(), q.x(), q.y(), q.z());
    for (int k = 0; k < steps; ++k)
    {
        const Eigen::Vector4d k1 = rate(y), k2 = rate(y + 0.5 * h * k1), k3 = rate(y + 0.5 * h * k2),
                              k4 = rate(y + h * k3);
        y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return Quat(y[0], y[1], y[2], y[3]).normalized();
}
} // namespace

TEST_CASE("A symmetric clump (sphere chain) turns by the exact free-body solution at any step",
          "[clump][integrator]")
{
    const Real dt = GENERATE(1e-3, 5e-3);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    GranularWorld w(ws);
    const MaterialId m = w.Materials().Add(Elastic("m", 1e8, 0.25, 2500));
    w.Materials().SetPair(m, m, Pair(0.5));
    const TemplateId t = w.AddTemplate(MakeSphereChainTemplate("pair", 2, 0.01, 0.3747));
    const Quat q0(Eigen::AngleAxis<Real>(0.7, Vec3(1, -2, 0.5).normalized()));
    w.AddClump(t, Vec3::Zero(), q0, 1, m, Vec3::Zero(), Vec3(20, 5, 1));
    w.SetContactModel(HertzMindlin());
    w.SetTimeStep(dt);
    const ParticleStore& P = w.Particles();
    REQUIRE(P.symmetryAxis[0] >= 0); // the chain's two transverse moments are recognised as equal
    const Vec3 L = P.angularMomentum[0], I = P.inertia[0];
    const Real E0 = 0.5 * L.dot(P.angularVelocity[0]);
    const int steps = int(std::lround(0.5 / dt));
    w.Step(std::size_t(steps));
    const Quat ref = ReferenceOrientation(q0, L, I, steps * dt, 200000);
    INFO("dt = " << dt);
    // The same orientation as the fine reference after 0.5 s (about 1.5 turns), whatever the step:
    // no splitting error. The rotation angle between them is 2 asin |vec(ref^-1 q)|.
    const Real angle = 2.0 * std::asin(std::min(1.0, (ref.conjugate() * P.orientation[0]).vec().norm()));
    INFO("angle = " << angle);
    CHECK(angle < 1e-8);
    CHECK(std::abs(0.5 * L.dot(P.angularVelocity[0]) - E0) < 1e-12 * E0);
    CHECK((P.angularMomentum[0] - L).norm() < 1e-13 * L.norm());
}
