// What a run of a scene will take, worked out without running it (for `grit check`): particles,
// the resolved time step, steps, memory.
#pragma once

#include "scene/Scene.h"

#include <cstddef>
#include <string>

namespace grit
{

struct RunEstimate
{
    std::size_t clumps = 0, spheres = 0; ///< the run's particles
    bool bedFromFile = false;            ///< counted from the saved bed; else the fill's lattice sites
    std::string bedRefused;              ///< why the saved bed cannot serve this scene ("" if it can)
    Real timeStep = 0;                   ///< s, as the run resolves it
    Real rayleighStep = 0;               ///< s, of the smallest sphere (0: no particles)
    Real steps = 0;                      ///< to solver.end_time (0 when the run ends by wheel travel)
    Real memoryBytes = 0;                ///< peak resident memory, about (docs/performance.md)
};

/// Counts the scene's listed particles and its bed (the saved bed's clumps, or the fill lattice's
/// sites over every layer and block when the bed is still to be built, an upper bound), and
/// resolves the time step from the smallest sphere as a run does. Loads no plugin library.
RunEstimate EstimateRun(const Scene& s);

} // namespace grit
