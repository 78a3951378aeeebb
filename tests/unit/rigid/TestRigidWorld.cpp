// The Bullet side: free fall, kinematic carriage, and the wheel rig's slider and driven revolute joint.
#include "rigid/RigidWorld.h"

#include <catch2/catch.hpp>

using namespace grit;

namespace
{
// The paper's wheel: 99.93 kg (980.33 N), a solid cylinder's inertia for D = 0.5349 m, W = 0.1699 m.
RigidBodyDesc Wheel(const Vec3& x)
{
    const Real m = 99.93, r = 0.5349 / 2, w = 0.1699;
    RigidBodyDesc d;
    d.mass = m;
    d.inertia = Vec3(m * (3 * r * r + w * w) / 12, m * r * r / 2, m * (3 * r * r + w * w) / 12);
    d.position = x;
    return d;
}
} // namespace

TEST_CASE("A free body falls at g; a wrench accelerates it by F/m", "[rigid]")
{
    const Real dt = GENERATE(1e-4, 1e-3);
    RigidWorld w(Vec3(0, 0, -9.81));
    const RigidBodyId b = w.AddBody(Wheel(Vec3(0, 0, 1)));
    const int n = int(0.5 / dt);
    for (int k = 0; k < n; ++k)
        w.Step(dt);
    const Real t = n * dt;
    CHECK(w.Velocity(b).z() == Approx(-9.81 * t).epsilon(1e-4));
    // Bullet integrates by symplectic Euler: the drop is g t^2 / 2 + g t dt / 2.
    CHECK(1 - w.Position(b).z() == Approx(0.5 * 9.81 * t * (t + dt)).epsilon(1e-4)); // single precision
    w.SetExternalWrench(b, Vec3(99.93 * 2.0, 0, 99.93 * 9.81), Vec3::Zero());
    const Vec3 v0 = w.Velocity(b);
    w.Step(dt);
    CHECK((w.Velocity(b) - v0).x() == Approx(2.0 * dt).epsilon(1e-4));
    CHECK((w.Velocity(b) - v0).z() == Approx(0.0).margin(1e-6));
}

TEST_CASE("Wheel rig: slider free in z, locked in x and y to the moving carriage, axle driven at omega",
          "[rigid]")
{
    const Real dt = 2e-4, omega = 0.36493, v = 0.1;
    RigidWorld w(Vec3(0, 0, -9.81));
    RigidBodyDesc c;
    c.motion = BodyMotion::Kinematic;
    c.position = Vec3(-1.3, 0, 0.5);
    const RigidBodyId carriage = w.AddBody(c);
    const RigidBodyId wheel = w.AddBody(Wheel(Vec3(-1.3, 0, 0.5)));
    const std::size_t j = w.AddWheelJoint(carriage, wheel, omega, 1e5);
    const int n = int(0.4 / dt);
    for (int k = 1; k <= n; ++k)
    {
        const Real t = k * dt;
        w.SetKinematicState(carriage, Vec3(-1.3 + v * t, 0, 0.5), Quat::Identity(), Vec3(v, 0, 0),
                            Vec3::Zero());
        w.Step(dt);
    }
    const Real t = n * dt;
    CHECK(w.Position(wheel).x() == Approx(-1.3 + v * t).epsilon(1e-4));
    CHECK(std::abs(w.Position(wheel).y()) < 1e-5);
    // Free sinkage: it falls at g along the slider.
    CHECK(w.Velocity(wheel).z() == Approx(-9.81 * t).epsilon(1e-3));
    CHECK(w.AngularVelocity(wheel).y() == Approx(omega).epsilon(1e-3));
    CHECK(std::abs(w.AngularVelocity(wheel).x()) < 1e-4);
    // Under a resisting torque the motor holds omega within 1 % and reports the torque it gives.
    for (int k = 0; k < 2000; ++k)
    {
        w.SetExternalWrench(wheel, Vec3(0, 0, 99.93 * 9.81), Vec3(0, -150, 0));
        w.Step(dt);
    }
    CHECK(w.AngularVelocity(wheel).y() == Approx(omega).epsilon(0.01));
    CHECK(w.MotorTorque(j) == Approx(150).epsilon(0.02));
}

TEST_CASE("The driven axle turns through many revolutions without the joint breaking", "[rigid]")
{
    // A 6dof2 joint confines the middle Euler angle to +-pi/2; the axle angle must not be that one.
    const Real dt = GENERATE(2.07e-5, 1e-4);
    const Real omega = 5.0;
    RigidWorld w(Vec3(0, 0, -9.81));
    RigidBodyDesc c;
    c.motion = BodyMotion::Kinematic;
    const RigidBodyId carriage = w.AddBody(c), wheel = w.AddBody(Wheel(Vec3::Zero()));
    const std::size_t j = w.AddWheelJoint(carriage, wheel, omega, 1e5);
    w.SetSliderDrive(j, 0.0, 1e5); // hold the height: only the axle moves
    const int n = int(3.0 / dt);   // 15 rad, more than two revolutions
    Real worst = 0;
    for (int k = 1; k <= n; ++k)
    {
        w.SetKinematicState(carriage, Vec3::Zero(), Quat::Identity(), Vec3::Zero(), Vec3::Zero());
        w.Step(dt);
        const Vec3 av = w.AngularVelocity(wheel);
        // After the spin-up (the motor's torque limit takes a few steps to reach omega).
        if (k * dt > 0.01)
            worst = std::max(worst, std::max(std::abs(av.y() - omega), Vec3(av.x(), 0, av.z()).norm()));
    }
    INFO("dt = " << dt);
    CHECK(worst < 1e-3 * omega);
    // Orientation: a pure turn about y by omega t (mod 2 pi), within float precision.
    const Quat q = w.Orientation(wheel);
    const Quat want(Eigen::AngleAxisd(omega * n * dt, Vec3::UnitY()));
    CHECK(q.angularDistance(want) < 1e-3);
    CHECK(w.Position(wheel).norm() < 1e-4);
}

TEST_CASE(
    "Bullet's single precision loses slow motion far from the rigid origin; an origin near the body keeps it",
    "[rigid]")
{
    // A wheel at the paper rig's axle height (0.54 m) sinking at 1 mm/s with the study's step. Its
    // per-step displacement, 2.07e-8 m, is under half the float spacing at 0.54 m (6e-8 m), so
    // with the origin at the world's zero every step rounds back to where it was.
    const Real dt = 2.07e-5, v = -1e-3;
    const int n = GENERATE(1000, 5000);
    const Vec3 start(0.1, 0, 0.54);
    for (const bool near : {false, true})
    {
        RigidWorld w(Vec3::Zero(), near ? Vec3(0, 0, 0.54) : Vec3::Zero());
        RigidBodyDesc d = Wheel(start);
        d.velocity = Vec3(0, 0, v);
        const RigidBodyId b = w.AddBody(d);
        const Real z0 = w.Position(b).z(); // the start as Bullet holds it (rounded to a float)
        for (int k = 0; k < n; ++k)
            w.Step(dt);
        const Real moved = w.Position(b).z() - z0;
        if (near)
            CHECK(moved == Approx(v * n * dt).epsilon(1e-4)); // float spacing near the origin: 4e-15 m
        else
            CHECK(moved == 0.0);
        // Positions read back are in world coordinates either way.
        CHECK(w.Position(b).x() == Approx(start.x()).epsilon(1e-7));
    }
}

TEST_CASE("A saved rigid state restores bitwise; a wrong length or a value beyond float is refused",
          "[rigid]")
{
    RigidWorld w(Vec3(0, 0, -9.81));
    w.AddBody(Wheel(Vec3(0, 0, 1)));
    for (int k = 0; k < 10; ++k)
        w.Step(1e-3);
    const std::vector<Real> saved = w.SaveState();
    RigidWorld again(Vec3(0, 0, -9.81));
    again.AddBody(Wheel(Vec3(0, 0, 1)));
    again.LoadState(saved);
    CHECK(again.SaveState() == saved);
    std::vector<Real> bad = saved;
    bad.pop_back();
    CHECK_THROWS_WITH(again.LoadState(bad), Catch::Contains("expected " + std::to_string(saved.size())));
    bad = saved;
    bad[2] = 1e300; // finite as a double, infinite as Bullet's float
    CHECK_THROWS_WITH(again.LoadState(bad),
                      Catch::Contains("number 2") && Catch::Contains("single-precision"));
}
