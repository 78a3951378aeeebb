// grit core types: the scalar and small fixed-size linear-algebra aliases used everywhere.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace grit
{

/// Scalar type of all physics in grit (SI units throughout).
using Real = double;

/// 3-vector (position m, velocity m/s, force N, ... depending on use).
using Vec3 = Eigen::Matrix<Real, 3, 1>;
/// 3x3 matrix (inertia kg m^2, rotation, ...).
using Mat3 = Eigen::Matrix<Real, 3, 3>;
/// Unit quaternion for orientations (body frame -> world frame).
using Quat = Eigen::Quaternion<Real>;

/// Index of a material in a MaterialTable.
using MaterialId = std::uint32_t;
/// Index of a clump template in a TemplateLibrary.
using TemplateId = std::uint32_t;

constexpr Real kPi = 3.14159265358979323846;

} // namespace grit
