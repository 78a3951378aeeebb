// The public API's plain vectors and quaternions to and from the engine's Eigen types.
#pragma once

#include "core/Types.h"
#include "grit/Types.h"

namespace grit
{

inline Vec3 In(const Vector3& v)
{
    return Vec3(v.x, v.y, v.z);
}
inline Vector3 Out(const Vec3& v)
{
    return {v.x(), v.y(), v.z()};
}
inline Quat In(const Quaternion& q)
{
    return Quat(q.w, q.x, q.y, q.z);
}
inline Quaternion Out(const Quat& q)
{
    return {q.w(), q.x(), q.y(), q.z()};
}

} // namespace grit
