// Joints, motors, springs and Bullet's own contacts against closed-form statics: a motor holding
// its speed under load, a suspension's static deflection, and a vehicle resting on rigid ground.
#include "rigid/RigidWorld.h"

#include <catch2/catch.hpp>

using namespace grit;

namespace
{
RigidBodyDesc StaticBase()
{
    RigidBodyDesc d;
    d.motion = BodyMotion::Static;
    return d;
}

// A flat square of ground, 2 L on a side, at z = 0, facing up.
TriangleMesh Ground(Real L)
{
    TriangleMesh m;
    m.vertices = {Vec3(-L, -L, 0), Vec3(L, -L, 0), Vec3(L, L, 0), Vec3(-L, L, 0)};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}
} // namespace

TEST_CASE("A revolute motor holds its speed under a load torque and reports that torque", "[rigid][joint]")
{
    const Real dt = GENERATE(1e-3, 1e-4);
    const Real omega = 2.0, load = 100.0; // rad/s, N m
    RigidWorld w(Vec3(0, 0, -9.81));
    const RigidBodyId base = w.AddBody(StaticBase());
    RigidBodyDesc fly;
    fly.mass = 20;
    fly.inertia = Vec3(0.5, 1.0, 0.5);
    const RigidBodyId wheel = w.AddBody(fly);
    JointDesc j;
    j.type = JointDesc::Type::Revolute;
    j.a = base;
    j.b = wheel;
    j.axis = Vec3::UnitY();
    j.motor = true;
    j.motorSpeed = omega;
    j.maxMotorTorque = 1000;
    const std::size_t joint = w.AddJoint(j);
    const int n = int(1.0 / dt);
    for (int k = 0; k < n; ++k)
    {
        w.SetExternalWrench(wheel, Vec3::Zero(), Vec3(0, -load, 0)); // resists the drive
        w.Step(dt);
    }
    INFO("dt = " << dt);
    CHECK(w.AngularVelocity(wheel).y() == Approx(omega).epsilon(0.01));
    CHECK(w.JointTorque(joint) == Approx(load).epsilon(0.02));
    CHECK(w.Position(wheel).norm() < 1e-3); // the joint holds the axle in place under gravity
}

TEST_CASE("A sprung prismatic joint deflects by load / stiffness", "[rigid][joint]")
{
    const Real dt = GENERATE(1e-3, 2e-4);
    const Real M = 50, k = 2e4, c = 600, g = 9.81; // kg, N/m, N s/m (about 0.3 of critical)
    RigidWorld w(Vec3(0, 0, -g));
    const RigidBodyId base = w.AddBody(StaticBase());
    RigidBodyDesc body;
    body.mass = M;
    body.inertia = Vec3(1, 1, 1);
    const RigidBodyId b = w.AddBody(body);
    JointDesc j;
    j.type = JointDesc::Type::Prismatic;
    j.a = base;
    j.b = b;
    j.axis = Vec3::UnitZ();
    j.stiffness = k;
    j.damping = c;
    const std::size_t joint = w.AddJoint(j);
    for (int s = 0; s < int(3.0 / dt); ++s)
        w.Step(dt);
    INFO("dt = " << dt);
    CHECK(w.JointTranslation(joint) == Approx(-M * g / k).epsilon(0.02));
    CHECK(w.Position(b).z() == Approx(-M * g / k).epsilon(0.02));
    CHECK(std::abs(w.Position(b).x()) < 1e-6);
}

TEST_CASE("A four-wheel vehicle rests on rigid ground in static equilibrium through Bullet contacts",
          "[rigid][joint][vehicle]")
{
    const Real dt = GENERATE(1e-3, 5e-4);
    const Real g = 9.81, Mc = 40, Mw = 2, Mu = 0.5, r = 0.15, hw = 0.05;
    // Axles at x = +0.4 (front) and -0.2 (rear) of the chassis' centre of mass: the front carries
    // 0.2 / 0.6 of the chassis weight, the rear 0.4 / 0.6.
    const Real xf = 0.4, xr = -0.2, yw = 0.35, z = r;
    RigidWorld w(Vec3(0, 0, -g));
    w.AddStaticMesh(Ground(5), 0.9);
    RigidBodyDesc chassis;
    chassis.mass = Mc;
    chassis.inertia = Vec3(2, 4, 5);
    chassis.position = Vec3(0, 0, z + 0.05);
    chassis.shape.type = CollisionShape::Type::Box;
    chassis.shape.halfExtents = Vec3(0.6, 0.25, 0.03);
    const RigidBodyId c = w.AddBody(chassis);
    std::vector<RigidBodyId> wheels;
    for (const Real x : {xf, xr})
        for (const Real y : {-yw, yw})
        {
            RigidBodyDesc wd;
            wd.mass = Mw;
            wd.inertia = Vec3(Mw * (3 * r * r + 4 * hw * hw) / 12, Mw * r * r / 2,
                              Mw * (3 * r * r + 4 * hw * hw) / 12);
            wd.position = Vec3(x, y, z + 0.002);
            wd.shape.type = CollisionShape::Type::Cylinder;
            wd.shape.radius = r;
            wd.shape.halfWidth = hw;
            wheels.push_back(w.AddBody(wd));
            // Chassis -> upright on a sprung vertical slider (the suspension), upright -> wheel on a
            // braked axle. Without the springs four wheels on rigid ground are statically
            // indeterminate (any split that balances is possible); with equal springs the split is
            // the two-axle statics below.
            RigidBodyDesc ud;
            ud.mass = Mu;
            ud.inertia = Vec3(1e-3, 1e-3, 1e-3);
            ud.position = wd.position;
            const RigidBodyId upright = w.AddBody(ud);
            JointDesc s;
            s.type = JointDesc::Type::Prismatic;
            s.a = c;
            s.b = upright;
            s.anchor = wd.position;
            s.axis = Vec3::UnitZ();
            s.stiffness = 2e4;
            s.damping = 400;
            w.AddJoint(s);
            JointDesc j;
            j.type = JointDesc::Type::Revolute;
            j.a = upright;
            j.b = wheels.back();
            j.anchor = wd.position;
            j.axis = Vec3::UnitY();
            j.motor = true; // a brake: speed 0
            j.maxMotorTorque = 500;
            w.AddJoint(j);
        }
    for (int s = 0; s < int(1.5 / dt); ++s)
        w.Step(dt);
    // Average the contact forces over a few more steps (Bullet's contact impulses fluctuate).
    std::vector<Real> fz(4, 0.0);
    const int m = 200;
    for (int s = 0; s < m; ++s)
    {
        w.Step(dt);
        for (int k = 0; k < 4; ++k)
            fz[k] += w.ContactForce(wheels[k]).z() / m;
    }
    INFO("dt = " << dt << ": front " << fz[0] << ", " << fz[1] << " N; rear " << fz[2] << ", " << fz[3]
                 << " N");
    const Real weight = (Mc + 4 * Mw + 4 * Mu) * g;
    CHECK(fz[0] + fz[1] + fz[2] + fz[3] == Approx(weight).epsilon(0.01));
    const Real front = Mc * g * (-xr) / (xf - xr) / 2 + (Mw + Mu) * g,
               rear = Mc * g * xf / (xf - xr) / 2 + (Mw + Mu) * g;
    CHECK(fz[0] == Approx(front).epsilon(0.05));
    CHECK(fz[1] == Approx(front).epsilon(0.05));
    CHECK(fz[2] == Approx(rear).epsilon(0.05));
    CHECK(fz[3] == Approx(rear).epsilon(0.05));
    CHECK(w.Velocity(c).norm() < 1e-3);
}
