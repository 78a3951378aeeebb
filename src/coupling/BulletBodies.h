// Bullet's RigidWorld as the coupled step's rigid bodies.
#pragma once

#include "coupling/RigidBodies.h"
#include "rigid/RigidWorld.h"

namespace grit
{

class BulletBodies : public RigidBodies
{
public:
    explicit BulletBodies(RigidWorld& world) : mWorld(world) {}
    Vec3 Position(RigidBodyId b) const override { return mWorld.Position(b); }
    Quat Orientation(RigidBodyId b) const override { return mWorld.Orientation(b); }
    Vec3 Velocity(RigidBodyId b) const override { return mWorld.Velocity(b); }
    Vec3 AngularVelocity(RigidBodyId b) const override { return mWorld.AngularVelocity(b); }
    void SetExternalWrench(RigidBodyId b, const Vec3& force, const Vec3& torque) override
    {
        mWorld.SetExternalWrench(b, force, torque);
    }
    void Advance(Real dt) override { mWorld.Step(dt); }
    RigidWorld& World() { return mWorld; }

private:
    RigidWorld& mWorld;
};

} // namespace grit
