// Simulation domain: which axes are periodic and over what interval.
#pragma once

#include "core/Types.h"

#include <cmath>

namespace grit
{

/// Periodic boundaries along any of x, y, z. On a periodic axis k positions are wrapped into
/// [lo[k], hi[k]) and distances use the minimum image; other axes are open.
struct Domain
{
    bool periodic[3] = {false, false, false};
    Vec3 lo = Vec3::Zero(); ///< m
    Vec3 hi = Vec3::Zero(); ///< m

    bool AnyPeriodic() const { return periodic[0] || periodic[1] || periodic[2]; }
    Real Length(int k) const { return hi[k] - lo[k]; }

    /// Minimum-image form of a separation vector d (m) whose components are below 1.5 L (true for
    /// positions wrapped at the last rebuild, which is how the engine uses it).
    Vec3 MinImage(Vec3 d) const
    {
        for (int k = 0; k < 3; ++k)
            if (periodic[k])
            {
                const Real L = hi[k] - lo[k];
                if (d[k] > 0.5 * L)
                    d[k] -= L;
                else if (d[k] < -0.5 * L)
                    d[k] += L;
            }
        return d;
    }

    /// Minimum image for the inner loops: the periodic axes and their lengths, unpacked once.
    struct Image
    {
        int count = 0;
        int axis[3] = {0, 0, 0};
        Real length[3] = {0, 0, 0}, half[3] = {0, 0, 0};
        Vec3 operator()(Vec3 d) const
        {
            for (int q = 0; q < count; ++q)
            {
                const int k = axis[q];
                if (d[k] > half[q])
                    d[k] -= length[q];
                else if (d[k] < -half[q])
                    d[k] += length[q];
            }
            return d;
        }
    };
    Image MakeImage() const
    {
        Image im;
        for (int k = 0; k < 3; ++k)
            if (periodic[k])
            {
                im.axis[im.count] = k;
                im.length[im.count] = hi[k] - lo[k];
                im.half[im.count] = 0.5 * (hi[k] - lo[k]);
                ++im.count;
            }
        return im;
    }

    /// Position x wrapped into the periodic interval (m).
    Vec3 Wrap(Vec3 x) const
    {
        for (int k = 0; k < 3; ++k)
            if (periodic[k])
            {
                const Real L = Length(k);
                x[k] -= L * std::floor((x[k] - lo[k]) / L);
                if (x[k] >= hi[k]) // round-off at the upper end
                    x[k] = lo[k];
            }
        return x;
    }
};

} // namespace grit
