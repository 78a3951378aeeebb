// The bed factory: fill one block, settle it with periodic x boundaries, tile it `blocks` times along
// x inside the bin, and settle the whole bed until its kinetic energy is below the set threshold.
#pragma once

#include "granular/World.h"
#include "io/BedFile.h"
#include "scene/Scene.h"

#include <functional>

namespace grit
{

/// Builds the scene's bed (the scene must have a 'bed' section). `progress` gets a line of text
/// now and then. Returns the settled bed with its report (count, bulk density, surface, flatness).
SavedBed BuildBed(const Scene& s, const std::function<void(const std::string&)>& progress = {});

/// The scene's bed: loaded from its file when that exists and was built from the same bed
/// section, built and saved otherwise. A file built from another section is an error.
SavedBed ObtainBed(const Scene& s, const std::function<void(const std::string&)>& progress = {});

/// Adds the bed's clumps to `w` (materials and templates configured from the same scene).
void PlaceBed(const Scene& s, const SavedBed& bed, GranularWorld& w);

/// Surface height and flatness of the particles of `w` over the bin of `bed`, m.
Real BedSurface(const BedSpec& bed, const ParticleStore& p, Real* rms);

/// One line: particle count, bulk density, surface height and flatness.
std::string DescribeBed(const SavedBed& b);

} // namespace grit
