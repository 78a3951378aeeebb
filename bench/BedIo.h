// Benchmark beds: build a settled periodic bed, and save/load its clump state (raw binary, bench only).
#pragma once

#include "granular/World.h"

#include <string>

namespace grit::bench
{

/// A bed of `n` clumps of `spheres` spheres each (r = 9.5 mm, 37.47 % overlap, scale N(1, 0.1)
/// truncated to [0.7, 1.3]), GEMM 1311, periodic in x and y over a square chosen for about
/// `layers` particle layers, on a floor plane z = 0.
struct BedSpec
{
    std::size_t n = 10000;
    int spheres = 1;
    Real layers = 15;
};

/// Makes the world for a spec (materials, template, walls, model, dt = 2.07e-5 s), without particles.
std::unique_ptr<GranularWorld> MakeBedWorld(const BedSpec& spec, Vec3& boxHi);
/// Fills and settles (at 20 % of the Rayleigh step) until the kinetic energy per clump is below
/// 1e-6 J or 1 s of simulated time has passed.
void SettleBed(GranularWorld& w, const BedSpec& spec, const Vec3& boxHi);
void SaveBed(const GranularWorld& w, const std::string& path);
/// Adds the saved clumps to an empty world made by MakeBedWorld with the same spec.
void LoadBed(GranularWorld& w, const std::string& path);

} // namespace grit::bench
