// The paper's driver: constant axle speed omega and carriage speed v = omega r (1 - i) (Eq. 14), both
// ramped up over ramp_time; the slider free (free sinkage) or lowered at lower_speed to hold_height
// and held there (prescribed sinkage).
#pragma once

#include "coupling/WheelDriver.h"

namespace grit
{

/// Settings of constant_slip. Keys: omega (rad/s, required), slip (required, < 1), ramp_time (s,
/// default 0), lower_speed (m/s, default 0 = free slider), hold_height (m, required when lowering),
/// max_slider_force (N, default 1e5).
struct ConstantSlipSettings
{
    Real omega = 0, slip = 0, rampTime = 0, lowerSpeed = 0, holdHeight = 0, maxSliderForce = 1e5;
    static ConstantSlipSettings Parse(const PluginSettings& s);
};

class ConstantSlipDriver : public WheelDriver
{
public:
    explicit ConstantSlipDriver(const ConstantSlipSettings& s) : mS(s) {}
    std::string Name() const override { return "constant_slip"; }
    WheelCommand Command(const WheelState& state) override;
    const ConstantSlipSettings& Settings() const { return mS; }
    std::vector<Real> SaveState() const override { return {mHolding ? 1.0 : 0.0}; }
    void LoadState(const std::vector<Real>& s) override { mHolding = !s.empty() && s[0] != 0; }

private:
    ConstantSlipSettings mS;
    bool mHolding = false;
};

} // namespace grit
