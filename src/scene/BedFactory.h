// The bed factory: fill one block, settle it with periodic x boundaries, tile it `blocks` times along
// x inside the bin, and settle the whole bed until its kinetic energy is below the set threshold.
#pragma once

#include "granular/BedFill.h"
#include "granular/World.h"
#include "io/BedFile.h"
#include "scene/Scene.h"

#include <functional>
#include <memory>
#include <string>

namespace grit
{

/// Builds the scene's bed (the scene must have a 'bed' section). `progress` gets a line of text
/// now and then. Returns the settled bed with its report (count, bulk density, surface, flatness).
SavedBed BuildBed(const Scene& s, const std::function<void(const std::string&)>& progress = {});
/// Checks, without filling, that the bed's fill box holds its lattice (LatticeShape): a box
/// smaller than one particle or beyond 1e8 sites is a GritError naming the scene file and the keys.
/// `grit check` calls it; BuildBed meets the same errors.
void CheckBedFill(const Scene& s);
/// The fill of the bed's first layer in one block: the bed's template, size distribution and box
/// from the floor up to fill_height (BuildBed fills each layer so; CheckBedFill and `grit check`'s
/// estimate count its sites). The material and count are the caller's.
LatticeFill FirstLayerFill(const Scene& s);
/// The bin's walls about the bed's box, its sides reaching 10 m above the box so nothing leaves
/// it (x_lo, x_hi, y_lo, y_hi, floor, as MakeBoxWalls orders them).
std::vector<std::unique_ptr<Wall>> BinWalls(const BedSpec& b, MaterialId mat);

/// The scene's bed: loaded from its file when that exists and was built from the same bed
/// section, built and saved otherwise. A file built from another section, or by another version of
/// the builder (kBedBuilder), is an error.
SavedBed ObtainBed(const Scene& s, const std::function<void(const std::string&)>& progress = {});

/// Refuses (InputError naming the scene file, bed.file and `remedy`) a saved bed that another bed
/// section or another version of the builder made.
void RequireSameBed(const Scene& s, const SavedBed& bed, const std::string& remedy);

/// Refuses a loaded bed whose clumps lie outside the scene's bin or move faster than a settled bed
/// can (10 m/s), naming the file, the dataset and the row.
void RequirePlausibleBed(const Scene& s, const SavedBed& bed);

/// The saved bed at bed.file (which must exist), refused by RequireSameBed with `remedy`.
SavedBed LoadSceneBed(const Scene& s, const std::string& remedy);

/// Adds the bed's clumps to `w` (materials and templates configured from the same scene).
void PlaceBed(const Scene& s, const SavedBed& bed, GranularWorld& w);

/// The soil a run starts from, before any wall: the scene's materials, templates and contact model
/// (ConfigureSoil), its listed particles (clump i = particle i), then the clumps of `bed` when given.
/// One function, so `grit run` and `grit track` see the same particles.
std::unique_ptr<GranularWorld> MakeSoil(const Scene& s, const SavedBed* bed);

/// How far (m, in x and y) the bed's surface measure keeps clear of the bin's walls: one of its
/// columns, about 2 cm.
Vec3 BedSurfaceMargin(const BedSpec& bed);

/// Surface of the particles over the bin of `bed` on columns about 2 cm wide, clear of the walls by
/// one column: mean height (m), flatness (m rms) and slopes (m/m).
SurfaceStats BedSurface(const BedSpec& bed, const ParticleStore& p);

/// One line: particle count, bulk density, surface height, flatness, kinetic energy and slopes.
std::string DescribeBed(const SavedBed& b);

} // namespace grit
