// The tangential contact law in the engine (paper Eqs. 8-10 and the Coulomb limit): oblique impacts
// of a sphere on a plane across stick, micro-slip and gross sliding against a fine-step solution of
// the same Hertz-Mindlin equations written here, and against rigid-body theory in gross sliding; the
// impulse ratio and direction of friction of contacts that form while sliding; and the sticking
// oscillation, which the scheme must carry without numerical damping, with errors falling as dt^2.
#include "Helpers.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
// A sphere of radius R on the rigid plane z = 0, moving in the x-z plane.
struct Impact
{
    Real R, E, nu, rho, e, mu;
    Real Mass() const { return rho * 4.0 / 3.0 * kPi * R * R * R; }
    Real Inertia() const { return 0.4 * Mass() * R * R; }
    Real Estar() const { return E / (1 - nu * nu); }             // rigid plane: 1/E* = (1-nu^2)/E
    Real Gstar() const { return E / (2 * (1 + nu)) / (2 - nu); } // 1/G* = (2-nu)/G
    Real Beta() const { return -std::log(e) / std::hypot(std::log(e), kPi); } // Eq. 6
};

struct Rebound
{
    Real vx = 0, vz = 0, wy = 0;
};

// The Hertz-Mindlin (no slip) equations of one sphere on a plane, written out for this test alone:
// overlap delta = R - z, Hertz radius a = sqrt(R delta), F_el = 4/3 E* a delta (Eq. 1); normal damping
// -2 sqrt(5/6) beta sqrt(2 E* a m) v_z (Eqs. 4-7); spring xi with S_t = 8 G* a (Eqs. 8-9) advanced by
// the contact point's slip u = v_x - l w_y (lever l = R - delta/2, the engine's contact point halfway
// through the overlap), tangential damping -2 sqrt(5/6) beta sqrt(8 G* a m) u (Eq. 10); Coulomb limit
// mu F_el: beyond it the force is the limit along the trial force, and the spring is set to the
// limit less the damper's force, or to zero where the damper alone exceeds the limit.
// Integrated by classical RK4 over steps of h with the spring in the state (its force clamped at the
// limit within a step) and the spring reset after each sliding step; it converges at first
// order in h through the stick-slip switches, so h is made small and its convergence is checked by
// the caller.
Rebound ReferenceImpact(const Impact& p, Real vx0, Real vz0, Real h)
{
    const Real m = p.Mass(), I = p.Inertia(), Es = p.Estar(), Gs = p.Gstar(), b = p.Beta();
    const Real cn = 2 * std::sqrt(5.0 / 6.0) * b * std::sqrt(2 * Es * m);
    const Real ct = 2 * std::sqrt(5.0 / 6.0) * b * std::sqrt(8 * Gs * m);
    // State y = (z, vz, vx, wy, xi); xi' = u, its force clamped at the limit within a step.
    using State = Eigen::Matrix<Real, 5, 1>;
    auto forces = [&](const State& y, Real& Fz, Real& Fx, Real& Fel, Real& St)
    {
        const Real delta = p.R - y[0];
        Fz = Fx = Fel = St = 0;
        if (delta <= 0) return;
        const Real a = std::sqrt(p.R * delta);
        const Real u = y[2] - (p.R - 0.5 * delta) * y[3];
        Fel = 4.0 / 3.0 * Es * a * delta;
        Fz = Fel - cn * std::sqrt(a) * y[1];
        St = 8 * Gs * a;
        Fx = -St * y[4] - ct * std::sqrt(a) * u;
        if (std::abs(Fx) > p.mu * Fel) Fx = std::copysign(p.mu * Fel, Fx);
    };
    auto deriv = [&](const State& y)
    {
        Real Fz, Fx, Fel, St;
        forces(y, Fz, Fx, Fel, St);
        const Real l = p.R - 0.5 * (p.R - y[0]);
        State d;
        d << y[1], Fz / m, Fx / m, -l * Fx / I, y[2] - l * y[3];
        return d;
    };
    State y;
    y << p.R * 1.000001, -vz0, vx0, 0, 0;
    bool touched = false;
    for (long k = 0; k < 100000000; ++k)
    {
        const bool touching = y[0] < p.R;
        if (touching) touched = true;
        if (touched && !touching) break;
        const State k1 = deriv(y);
        const State k2 = deriv(y + 0.5 * h * k1);
        const State k3 = deriv(y + 0.5 * h * k2);
        const State k4 = deriv(y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        if (y[0] >= p.R)
        {
            y[4] = 0; // out of touch: the spring is released
            continue;
        }
        Real Fz, Fx, Fel, St;
        forces(y, Fz, Fx, Fel, St);
        const Real trial = -St * y[4] - ct * std::sqrt(std::sqrt(p.R * (p.R - y[0]))) *
                                            (y[2] - (p.R - 0.5 * (p.R - y[0])) * y[3]);
        if (std::abs(trial) > p.mu * Fel)
        {
            // Sliding: the force is the limit; the spring keeps what the damper leaves of it, and
            // nothing where the damper alone exceeds it (never pointing along the slip).
            const Real damp = trial + St * y[4];
            const Real spring = Fx - damp;
            y[4] = spring * Fx > 0 ? -spring / St : 0.0;
        }
    }
    return {y[2], y[1], y[3]};
}

// The same impact in the engine at time step dt (s). Records, per step in touch, the contact force
// on the sphere and the contact point's slip, for the impulse and direction checks.
struct EngineImpact
{
    Rebound out;
    Real Jx = 0, Jz = 0;        // impulses over the contact, N s
    int steps = 0, against = 0; // steps in touch; of those, steps where friction opposed a nonzero slip
    int slipping = 0;           // steps with a slip above 1e-9 of the incoming speed
};

EngineImpact RunImpact(const Impact& p, Real vx0, Real vz0, Real dt)
{
    Scene s = MakeScene(p.R);
    auto& w = *s.world;
    const MaterialId m = w.Materials().Add(Elastic("m", p.E, p.nu, p.rho));
    const MaterialId wall = w.Materials().Add(Rigid("wall"));
    w.Materials().SetPair(m, m, Pair(p.e, p.mu));
    w.Materials().SetPair(m, wall, Pair(p.e, p.mu));
    w.SetContactModel(HertzMindlin());
    w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
    w.AddClump(s.sphere, Vec3(0, 0, p.R * 1.000001), Quat::Identity(), 1, m, Vec3(vx0, 0, -vz0));
    w.SetTimeStep(dt);
    EngineImpact r;
    bool touched = false;
    const auto& P = w.Particles();
    for (int k = 0; k < 10000000; ++k)
    {
        w.Step();
        if (w.TouchingWallCount() == 0)
        {
            if (touched) break;
            continue;
        }
        touched = true;
        ++r.steps;
        const Vec3 F = P.force[0];
        r.Jx += F.x() * dt;
        r.Jz += F.z() * dt;
        // The slip the contact law saw this step: the predicted contact-point velocity.
        const Real l = p.R - 0.5 * (p.R - P.position[0].z());
        const Real u = P.contactVelocity[0].x() - l * P.contactAngularVelocity[0].y();
        if (std::abs(u) > 1e-9 * std::hypot(vx0, vz0))
        {
            ++r.slipping;
            if (F.x() * u < 0) ++r.against;
        }
    }
    REQUIRE(touched);
    r.out = {P.velocity[0].x(), P.velocity[0].z(), P.angularVelocity[0].y()};
    return r;
}

Real RayleighStep(const Impact& p)
{
    const Real G = p.E / (2 * (1 + p.nu));
    return kPi * p.R * std::sqrt(p.rho / G) / (0.1631 * p.nu + 0.8766);
}
} // namespace

TEST_CASE("Oblique impacts on a plane across stick, micro-slip and gross sliding match a fine-step "
          "solution of the Hertz-Mindlin equations",
          "[tangential][friction]")
{
    // A 5 mm sphere (E = 100 MPa, nu = 0.25, 2500 kg/m^3) at 0.1 m/s, mu = 0.3, for e = 1, 0.5, 0.15,
    // at angles from the normal whose tan theta / mu spans sticking (0.1), micro-slip (0.7, 2) and
    // gross sliding (tan theta > 3.5 mu (1 + e)), at 5 % and 2.5 % of the Rayleigh step.
    const Real e = GENERATE(1.0, 0.5, 0.15);
    const Impact p{0.005, 1e8, 0.25, 2500, e, 0.3};
    const Real V = 0.1;
    const Real tc = Hertz(p.Estar(), p.R, p.Mass(), V).duration;
    // The reference at two fine steps: its own convergence bounds its error.
    const Real h = tc / 40000;
    for (Real ratio : {0.1, 0.7, 2.0, 4.0 * (1 + e)})
    {
        const Real th = std::atan(ratio * p.mu);
        const Real vx0 = V * std::sin(th), vz0 = V * std::cos(th);
        const Rebound ref = ReferenceImpact(p, vx0, vz0, h);
        const Rebound ref2 = ReferenceImpact(p, vx0, vz0, 2 * h);
        // Spins are compared relative to their value, with a margin of the rolling spin v_x / R for
        // the sticking impacts at e = 1 that leave with almost none.
        const Real spinScale = vx0 / p.R;
        INFO("e = " << e << ", tan(theta)/mu = " << ratio << ": reference spin " << ref.wy << " (at 2h "
                    << ref2.wy << "), tangential restitution " << ref.vx / vx0 << " (" << ref2.vx / vx0
                    << ")");
        REQUIRE(std::abs(ref.vx - ref2.vx) < 2e-4 * vx0);
        REQUIRE(std::abs(ref.wy - ref2.wy) < 5e-4 * std::abs(ref.wy) + 1e-4 * spinScale);
        for (Real fraction : {0.05, 0.025})
        {
            const EngineImpact g = RunImpact(p, vx0, vz0, fraction * RayleighStep(p));
            INFO("e = " << e << ", tan(theta)/mu = " << ratio << ", dt = " << fraction
                        << " of the Rayleigh step (" << g.steps << " steps in touch)");
            INFO("tangential restitution " << g.out.vx / vx0 << " (reference " << ref.vx / vx0 << "), spin "
                                           << g.out.wy << " rad/s (reference " << ref.wy << ")");
            CHECK(std::abs(g.out.vx - ref.vx) <= 0.005 * vx0);
            CHECK(std::abs(g.out.wy - ref.wy) <= 0.01 * std::abs(ref.wy) + 1e-3 * spinScale);
            // The normal rebound is the normal law's (tested on its own in chung_ooi_3): its damping
            // grows as delta^(1/4) from touch, so its error falls as about dt^(5/4), 0.8 % at e = 0.15
            // and 5 % of the Rayleigh step here.
            CHECK(g.out.vz / vz0 == Approx(ref.vz / vz0).epsilon(0.015));
        }
    }
}

TEST_CASE("Gross sliding: rigid-body theory, tangential impulse mu times the normal impulse, friction "
          "against the slip at every step",
          "[tangential][friction]")
{
    SECTION("impacts at tan(theta) = 4 mu (1 + e): e_t = 1 - mu (1 + e) / tan(theta), w' = 2.5 mu (1 + e) "
            "v_n / R")
    {
        const Real e = GENERATE(1.0, 0.5, 0.15);
        const Impact p{0.005, 1e8, 0.25, 2500, e, 0.3};
        const Real th = std::atan(4 * p.mu * (1 + e));
        const Real vx0 = 0.1 * std::sin(th), vz0 = 0.1 * std::cos(th);
        for (Real fraction : {0.05, 0.025})
        {
            const EngineImpact g = RunImpact(p, vx0, vz0, fraction * RayleighStep(p));
            INFO("e = " << e << ", dt = " << fraction << " of the Rayleigh step");
            // The rebound's normal speed is e v_n (Eq. 6), so the theory's impulse is the engine's.
            CHECK(g.out.vz / vz0 == Approx(e).epsilon(0.015));
            CHECK(g.out.vx / vx0 == Approx(1 - p.mu * (1 + e) / std::tan(th)).epsilon(0.005));
            CHECK(g.out.wy == Approx(2.5 * p.mu * (1 + e) * vz0 / p.R).epsilon(0.01));
            CHECK(std::abs(g.Jx) == Approx(p.mu * g.Jz).epsilon(0.005));
            CHECK(g.against == g.slipping);
            CHECK(g.slipping == g.steps);
        }
    }
    SECTION("a GEMM-size sphere landing at 1 cm/s while sliding at 5 cm/s (mu = 0.45, the paper's step)")
    {
        // The contact forms while sliding: its first steps have almost no tangential stiffness, and a
        // spring reset that keeps the damper would point the spring along the slip and push the
        // sphere forward. The friction must oppose the slip from the first step.
        const Real e = GENERATE(0.5, 0.15, 0.9);
        const Impact p{0.0095, 2.5e7, 0.25, 3300, e, 0.45};
        for (Real dt : {2.07e-5, 1.035e-5})
        {
            const EngineImpact g = RunImpact(p, 0.05, 0.01, dt);
            INFO("e = " << e << ", dt = " << dt << " s (" << g.steps << " steps in touch)");
            CHECK(g.steps > 20);
            CHECK(g.against == g.slipping);
            CHECK(g.slipping == g.steps);
            CHECK(std::abs(g.Jx) == Approx(p.mu * g.Jz).epsilon(0.005));
            CHECK(g.out.vx / 0.05 == Approx(1 - p.mu * (1 + e) * 0.01 / 0.05).epsilon(0.005));
        }
    }
}

TEST_CASE("An undamped sticking tangential oscillation keeps its amplitude; its error falls as dt^2",
          "[tangential][friction]")
{
    // A sphere resting on a rigid plane under gravity at its static overlap (e = 1: no damping),
    // given a small slip speed u0 at t = 0 with mu = 1, so it sticks and rocks: the contact point's
    // spring xi obeys xi'' = -S_t (1/m + l^2/I) xi, a harmonic oscillation xi = (u0/omega) sin(omega t)
    // with constant S_t (the normal force stays m g). F_x = -S_t xi is compared with it at every step
    // over 10 periods.
    const Impact p{0.0095, 2.5e7, 0.25, 3300, 1.0, 1.0};
    const Real g0 = 9.81, m = p.Mass(), I = p.Inertia();
    const Real delta = std::pow(m * g0 / (4.0 / 3.0 * p.Estar() * std::sqrt(p.R)), 2.0 / 3.0);
    const Real a = std::sqrt(p.R * delta), l = p.R - 0.5 * delta;
    const Real St = 8 * p.Gstar() * a;
    const Real omega = std::sqrt(St * (1 / m + l * l / I));
    const Real period = 2 * kPi / omega;
    // Amplitude of F_x a third of the friction limit.
    const Real u0 = m * g0 / 3 * omega / St;
    Real errors[2] = {0, 0};
    const Real fractions[2] = {0.05, 0.025};
    for (int run = 0; run < 2; ++run)
    {
        Scene s = MakeScene(p.R, Vec3(0, 0, -g0));
        auto& w = *s.world;
        const MaterialId mat = w.Materials().Add(Elastic("m", p.E, p.nu, p.rho));
        const MaterialId wall = w.Materials().Add(Rigid("wall"));
        w.Materials().SetPair(mat, mat, Pair(1.0, p.mu));
        w.Materials().SetPair(mat, wall, Pair(1.0, p.mu));
        w.SetContactModel(HertzMindlin());
        w.AddWall(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ(), wall));
        // The slip u0 as translation alone: the sphere rocks about a steady roll.
        w.AddClump(s.sphere, Vec3(0, 0, p.R - delta), Quat::Identity(), 1, mat, Vec3(u0, 0, 0));
        w.SetTimeStep(fractions[run] * RayleighStep(p));
        const Real amp = St * u0 / omega;
        Real first = 0, last = 0, worst = 0;
        while (w.Time() < 10 * period)
        {
            w.Step();
            const Real t = w.Time(), F = w.Particles().force[0].x();
            const Real exact = -amp * std::sin(omega * t);
            worst = std::max(worst, std::abs(F - exact));
            if (t < period) first = std::max(first, std::abs(F));
            if (t > 9 * period) last = std::max(last, std::abs(F));
        }
        errors[run] = worst / amp;
        INFO("dt = " << fractions[run] << " of the Rayleigh step, omega dt = " << omega * w.TimeStep()
                     << ": amplitude kept " << last / first << ", largest error " << errors[run]
                     << " of the amplitude");
        CHECK(last / first >= 0.99);
        CHECK(last / first <= 1.01);
        CHECK(errors[run] < 0.05);
    }
    INFO("errors " << errors[0] << " and " << errors[1] << ": ratio " << errors[0] / errors[1]);
    CHECK(errors[0] / errors[1] == Approx(4.0).epsilon(0.15));
}
