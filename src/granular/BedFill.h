// Fills a box with clumps on a jittered lattice (the first stage of building a bed).
#pragma once

#include <array>

#include "core/Random.h"
#include "granular/World.h"

namespace grit
{

/// Size scaling: normal with mean 1 and standard deviation `sigma`, truncated to [minScale, maxScale];
/// or, when `scales` is not empty, a discrete mix: scales[k] with probability weights[k] / sum.
struct ScaleDistribution
{
    Real sigma = 0;
    Real minScale = 1;
    Real maxScale = 1;
    std::vector<Real> scales, weights;
    Real Sample(Random& rng) const;
    /// Largest scale it can return.
    Real Largest() const;
    /// Normal with standard deviation `s`, truncated to [lo, hi].
    static ScaleDistribution Normal(Real s, Real lo, Real hi)
    {
        ScaleDistribution d;
        d.sigma = s;
        d.minScale = lo;
        d.maxScale = hi;
        return d;
    }
};

struct LatticeFill
{
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); ///< box to fill, m
    std::size_t count = 0;                     ///< clumps to place (fewer if the box is full)
    TemplateId templateId = 0;
    MaterialId material = 0;
    ScaleDistribution scale;
    Real jitter = 0.05;     ///< random offset as a fraction of the lattice spacing
    Real velocity = 0;      ///< random initial speed magnitude, m/s
    std::uint64_t seed = 1; ///< random seed
};

/// Places up to `fill.count` clumps with random orientations and scales on a lattice spanning
/// [lo, hi] evenly, each axis spaced by at least 2 x bounding radius x maxScale / (1 - 2 jitter) (m),
/// filled layer by layer from lo.z (a partial top layer at random sites). Returns the number placed.
std::size_t FillLattice(GranularWorld& world, const LatticeFill& fill);
/// The lattice FillLattice would lay for template `t`: its site counts along x, y and z. Throws
/// what FillLattice would, before anything is placed: a box smaller than one particle, or one
/// holding more than 1e8 sites (so `grit check` finds both without filling).
std::array<int, 3> LatticeShape(const LatticeFill& fill, const ClumpTemplate& t);

/// A bed's surface from the highest sphere top in each column of an nx x ny grid over [lo, hi] in x
/// and y (columns with no sphere count as height lo.z()).
struct SurfaceStats
{
    Real mean = 0;                         ///< mean column top, m
    Real rms = 0;                          ///< rms of the column tops about the mean (flatness), m
    Real slopeX = 0;                       ///< slope of the least-squares plane through the tops along x, m/m
    Real slopeY = 0;                       ///< the same along y, m/m (a level bed has both near 0)
    Real slopeXError = 0, slopeYError = 0; ///< their standard errors from the tops' scatter, m/m
};
SurfaceStats MeasureSurface(const ParticleStore& p, const Vec3& lo, const Vec3& hi, int nx, int ny);

/// Whether a surface is tilted beyond what a bed filled level can show: either slope exceeds both
/// 0.02 m/m and three of its standard errors.
bool Tilted(const SurfaceStats& s);

/// Surface height of a bed (m): the mean over an nx x ny grid of columns covering [lo, hi] in x
/// and y of the highest sphere top in each column; `rms` (m) receives how much the column tops
/// vary (the bed's flatness). Columns with no sphere count as height lo.z().
Real SurfaceHeight(const ParticleStore& p, const Vec3& lo, const Vec3& hi, int nx, int ny,
                   Real* rms = nullptr);

/// Mean height (m) of the spheres' upper envelope over x in [lo.x, hi.x) and y in [lo.y, hi.y), at
/// points `spacing` apart (m): SurfaceMap(p, lo, hi, spacing).Mean(). Unlike the column tops of
/// MeasureSurface it does not depend on where column edges fall, so it can compare a narrow strip
/// with the whole bin.
Real UpperEnvelopeMean(const ParticleStore& p, const Vec3& lo, const Vec3& hi, Real spacing);

} // namespace grit
