#include "scene/Track.h"

#include "core/Error.h"
#include "granular/BedFill.h"
#include "scene/BedFactory.h"

#include <algorithm>
#include <cmath>

namespace grit
{

TrackSurface MeasureTrack(const Scene& s, const ParticleStore& p)
{
    Require(s.bed.has_value() && s.wheel.has_value(),
            "the wheel's track needs a scene with a bed and a wheel");
    const BedSpec& b = *s.bed;
    const Vec3 margin = BedSurfaceMargin(b);
    TrackSurface t;
    t.binLo = b.lo + margin; // the margin is in x and y only
    t.binHi = b.hi - margin;
    // The strip is what the wheel rolls over while it is measured, kept to the bin's measured part: the
    // sinkage averaged over a wheel_x window is that of the wheel over those x. A time window says nothing of
    // where the wheel is, so the whole bin's length stands in.
    const OutputSpec& o = s.output;
    const bool byX = o.windowBy == "wheel_x" && std::isfinite(o.windowLo) && std::isfinite(o.windowHi) &&
                     std::abs(o.windowLo) < 1e299 && std::abs(o.windowHi) < 1e299;
    const Real yc = 0.5 * (b.lo.y() + b.hi.y()), hw = 0.5 * s.wheel->width;
    t.stripLo =
        Vec3(byX ? std::max(o.windowLo, t.binLo.x()) : t.binLo.x(), std::max(yc - hw, t.binLo.y()), b.lo.z());
    t.stripHi =
        Vec3(byX ? std::min(o.windowHi, t.binHi.x()) : t.binHi.x(), std::min(yc + hw, t.binHi.y()), b.hi.z());
    Require(t.stripHi.x() > t.stripLo.x(), s.file, ": output.summary (wheel_x in [", o.windowLo, ", ",
            o.windowHi, "] m) lies outside the bin's x range [", t.binLo.x(), ", ", t.binHi.x(), "] m");
    t.stripHeight = UpperEnvelopeMean(p, t.stripLo, t.stripHi, kTrackGridSpacing);
    t.binHeight = UpperEnvelopeMean(p, t.binLo, t.binHi, kTrackGridSpacing);
    return t;
}

} // namespace grit
