#include "driver/ConstantSlip.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>

namespace grit
{

ConstantSlipSettings ConstantSlipSettings::Parse(const PluginSettings& s)
{
    ConstantSlipSettings c;
    // omega and slip are physical inputs with no default: NaN marks "not given".
    c.omega = s.GetReal("omega", std::nan(""));
    c.slip = s.GetReal("slip", std::nan(""));
    Require(std::isfinite(c.omega), "driver constant_slip: key 'omega' (rad/s) is required");
    Require(std::isfinite(c.slip) && c.slip < 1,
            "driver constant_slip: key 'slip' is required, a number below 1");
    c.rampTime = s.GetReal("ramp_time", 0.0);
    c.lowerSpeed = s.GetReal("lower_speed", 0.0);
    c.maxSliderForce = s.GetReal("max_slider_force", 1e5);
    Require(c.rampTime >= 0, "driver constant_slip: 'ramp_time' must be >= 0 (s)");
    Require(c.lowerSpeed >= 0, "driver constant_slip: 'lower_speed' must be >= 0 (m/s)");
    Require(c.maxSliderForce > 0, "driver constant_slip: 'max_slider_force' must be > 0 (N)");
    if (c.lowerSpeed > 0)
    {
        c.holdHeight = s.GetReal("hold_height", std::nan(""));
        Require(std::isfinite(c.holdHeight),
                "driver constant_slip: key 'hold_height' (m) is required when 'lower_speed' > 0");
    }
    s.Finish("constant_slip");
    return c;
}

WheelCommand ConstantSlipDriver::Command(const WheelState& st)
{
    const Real ramp = mS.rampTime > 0 ? std::min(1.0, st.time / mS.rampTime) : 1.0;
    WheelCommand c;
    c.omega = ramp * mS.omega;
    c.carriageSpeed = c.omega * st.radius * (1 - mS.slip); // Eq. 14
    if (mS.lowerSpeed > 0)
    {
        mHolding = mHolding || st.axleHeight <= mS.holdHeight;
        c.sliderDriven = true;
        c.sliderVelocity = mHolding ? 0.0 : -mS.lowerSpeed;
        c.maxSliderForce = mS.maxSliderForce;
    }
    return c;
}

} // namespace grit
