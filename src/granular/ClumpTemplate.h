// Clump templates: rigid multi-sphere particle shapes and their mass properties.
#pragma once

#include "core/Types.h"

#include <string>
#include <vector>

namespace grit
{

/// One sphere of a clump template, in the template's own frame.
struct TemplateSphere
{
    Vec3 center = Vec3::Zero(); ///< m
    Real radius = 0;            ///< m
};

/// Mass properties of a template at unit density and unit scale.
struct MassProperties
{
    Real volume = 0;                       ///< m^3 (union of the spheres, overlaps counted once)
    Vec3 centerOfMass = Vec3::Zero();      ///< m, in the template frame
    Mat3 inertiaAtCom = Mat3::Zero();      ///< m^5 (inertia per unit density) about the COM, template axes
    Vec3 principalMoments = Vec3::Zero();  ///< m^5, eigenvalues of inertiaAtCom, ascending
    Mat3 principalAxes = Mat3::Identity(); ///< columns: principal axes in the template frame (det +1)
};

/// Computes the mass properties of the union of `spheres` at density 1. A single sphere is exact;
/// several spheres are integrated exactly along x and by the midpoint rule over a `resolution` x
/// `resolution` grid in (y, z), so overlaps count once.
MassProperties ComputeMassProperties(const std::vector<TemplateSphere>& spheres, int resolution = 400);

/// A named particle shape. Once built, sphere centres are stored in the principal frame with the
/// COM at the origin, which is the body frame grit integrates in.
class ClumpTemplate
{
public:
    /// Validates the spheres (finite, positive radii, at least one) and computes mass properties.
    ClumpTemplate(std::string name, const std::vector<TemplateSphere>& spheres, int resolution = 400);

    const std::string& Name() const { return mName; }
    /// Spheres in the body (principal, COM-centred) frame, unit scale, m.
    const std::vector<TemplateSphere>& BodySpheres() const { return mBodySpheres; }
    /// Mass properties in the template's input frame, unit density and scale.
    const MassProperties& Mass() const { return mMass; }
    /// Rotation taking body-frame vectors to the template input frame.
    Quat BodyToTemplate() const { return mBodyToTemplate; }
    /// Largest distance from the COM to any sphere surface, m (unit scale).
    Real BoundingRadius() const { return mBoundingRadius; }
    /// Smallest sphere radius, m (unit scale).
    Real MinSphereRadius() const;
    /// Volume-equivalent sphere radius, m (unit scale).
    Real EquivalentRadius() const;

private:
    std::string mName;
    std::vector<TemplateSphere> mBodySpheres;
    MassProperties mMass;
    Quat mBodyToTemplate = Quat::Identity();
    Real mBoundingRadius = 0;
};

/// The paper's multi-sphere particle: `count` spheres of radius `radius` in a row along x, centres
/// 2r - overlap*r apart (the paper: r = 9.5 mm, overlap 37.47 % of r). Count 1 gives a sphere.
ClumpTemplate MakeSphereChainTemplate(const std::string& name, int count, Real radius, Real overlapFraction);

} // namespace grit
