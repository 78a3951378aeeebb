// The wheel's track on a bed: how far the strip a wheel runs over settled above or below the bed as
// a whole, so that its sinkage can be read against the surface it meets as well as the paper's.
#pragma once

#include "granular/ParticleStore.h"
#include "scene/Scene.h"

namespace grit
{

/// Spacing (m) of the points the upper envelope is sampled at: a quarter of a GEMM sphere's radius
/// or less, so that each sphere top is sampled by several points.
constexpr Real kTrackGridSpacing = 0.005;

/// The strip under a wheel and the bin around it, each with the mean height of the spheres' upper
/// envelope over it (UpperEnvelopeMean, points kTrackGridSpacing apart).
struct TrackSurface
{
    Vec3 stripLo = Vec3::Zero(), stripHi = Vec3::Zero(); ///< x: the summary window, y: the wheel's width, m
    Vec3 binLo = Vec3::Zero(), binHi = Vec3::Zero();     ///< the bin less the bed surface's margin, m
    Real stripHeight = 0;                                ///< mean envelope height over the strip, m
    Real binHeight = 0;                                  ///< the same over the bin, m
    /// Added to the paper's sinkage (from the bed's mean surface) it gives the sinkage below the
    /// strip's own settled surface, m.
    Real Offset() const { return stripHeight - binHeight; }
};

/// The track of the scene's wheel (the scene must have a wheel and a bed) on the particles `p` as
/// placed from the bed. The strip spans the wheel's width about the bin's centre line in y and the
/// summary window in x when that is a finite wheel_x window, else the bin's length, both kept to the
/// bin less the margin of the bed's surface measure (BedSurfaceMargin), which keeps clear of walls.
TrackSurface MeasureTrack(const Scene& s, const ParticleStore& p);

} // namespace grit
