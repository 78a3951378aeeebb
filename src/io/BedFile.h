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
    Real slopeX = 0;        ///< surface slope along x (least-squares plane of the column tops), m/m
    Real slopeY = 0;        ///< the same across the bin (y), m/m
    int builder = 0;        ///< kBedBuilder of the code that built it (0: before it was recorded)
    Real bulkDensity = 0;   ///< kg/m^3 over the bin area up to the surface
    Real kineticEnergy = 0; ///< J when saved
    bool settled = false;   ///< kinetic energy fell below the threshold
};

/// Version of the bed builder, saved in every bed file. It goes up when a change to the building
/// changes the beds a scene gives, so that beds built before are refused rather than reused.
/// 1 (not recorded): lattice fill from lo; 2: lattice spanning the box (the beds of 1 were tilted
/// across y); 3: the contact laws of docs/decisions/0001-tangential-contact-law.md (every bed settles
/// differently under them).
constexpr int kBedBuilder = 3;

/// Identity of a saved bed (FNV-1a over its builder, particles and surface), as 16 hex digits:
/// checkpoints and results carry it, so that a run is not resumed on a bed rebuilt since.
std::string BedFingerprint(const SavedBed& bed);

/// Writes atomically (a temporary file of this process renamed into place), so a crash leaves no
/// half bed, and two processes saving the same bed at once do not write into one file.
void SaveBed(const std::string& path, const SavedBed& bed);
SavedBed LoadBed(const std::string& path);

} // namespace grit
