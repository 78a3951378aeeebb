// Plain value types of grit's public API: vectors, quaternions, wrenches, checked handles and the
// one exception the API throws. SI units throughout (m, s, kg, N).
#pragma once

#include "grit/Export.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace grit
{

/// A 3-vector: a position (m), velocity (m/s), angular velocity (rad/s), force (N) or torque (N m).
struct Vector3
{
    double x = 0, y = 0, z = 0;
};

/// A unit quaternion w + xi + yj + zk: a rotation from a body frame to the world frame.
struct Quaternion
{
    double w = 1, x = 0, y = 0, z = 0;
};

/// Force (N) and torque (N m) the soil exerts on a body; the torque is about the body's origin
/// (the point its pose places), so a body frame at its centre of mass gives the torque about it.
struct Wrench
{
    Vector3 force, torque;
};

/// Pose and velocity of a rigid body: origin at `position` (m), orientation `orientation`, moving
/// at `velocity` (m/s, of the origin) and turning at `angularVelocity` (rad/s, world frame).
struct BodyState
{
    Vector3 position;
    Quaternion orientation;
    Vector3 velocity, angularVelocity;
};

/// Bad input, a stale or foreign handle, a run that blew up, a file that cannot be read or
/// written: what() names the cause (and the file and key where there is one).
class GRIT_API Error : public std::runtime_error
{
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A checked reference to something a Soil owns. It names its Soil, an index and a generation: a
/// handle from another Soil, a default-constructed one, or one whose object was removed is refused
/// with an Error naming what is wrong, never used.
template <typename Tag> struct Handle
{
    std::uint32_t soil = 0; ///< the owning Soil's id (0: none)
    std::uint32_t index = 0;
    std::uint32_t generation = 0;
    bool IsNull() const { return soil == 0; }
};

using MaterialHandle = Handle<struct MaterialTag>; ///< a material of a Soil
using TemplateHandle = Handle<struct TemplateTag>; ///< a particle shape (a sphere or a clump of spheres)
using WallHandle = Handle<struct WallTag>;         ///< a plane wall
using BodyHandle = Handle<struct BodyTag>;         ///< a rigid body's surface the soil touches

} // namespace grit
