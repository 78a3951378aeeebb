// A settled bed saved to HDF5 and reused by many runs (one bed per material, shared by all slips).
#pragma once

#include "core/Types.h"

#include <string>
#include <vector>

namespace grit
{

struct SavedBed
{
    std::string section; ///< the scene's bed section (YAML) it was built from
    std::vector<Vec3> position, velocity, angularVelocity; ///< m, m/s, rad/s (world)
    std::vector<Quat> orientation;
    std::vector<std::uint32_t> templateId; ///< index into the scene's templates
    std::vector<Real> scale;
    std::string material;   ///< particle material name
    Real surface = 0;       ///< surface height, m
    Real flatness = 0;      ///< rms of column tops about it, m
    Real bulkDensity = 0;   ///< kg/m^3 over the bin area up to the surface
    Real kineticEnergy = 0; ///< J when saved
    bool settled = false;   ///< kinetic energy fell below the threshold
};

/// Writes atomically (a temporary file renamed into place), so a crash leaves no half bed.
void SaveBed(const std::string& path, const SavedBed& bed);
SavedBed LoadBed(const std::string& path);

} // namespace grit
