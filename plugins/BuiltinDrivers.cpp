#include "BuiltinDrivers.h"

#include "driver/ConstantSlip.h"
#include "driver/JointDrivers.h"

namespace grit
{

namespace
{
// The checked-in table of built-in drivers.
const BuiltinEntry<WheelDriver> kBuiltinDrivers[] = {
    {"constant_slip", "constant omega, carriage at omega r (1 - i) (Eq. 14), free or prescribed sinkage",
     [](const PluginSettings& s) -> std::unique_ptr<WheelDriver>
     { return std::make_unique<ConstantSlipDriver>(ConstantSlipSettings::Parse(s)); }},
};

// The checked-in table of built-in joint drivers (vehicles).
const BuiltinEntry<JointDriver> kBuiltinJointDrivers[] = {
    {"constant_speed", "velocity motor at a constant speed (optionally ramped)",
     [](const PluginSettings& s) -> std::unique_ptr<JointDriver>
     { return std::make_unique<ConstantSpeedDriver>(s); }},
    {"constant_torque", "a constant torque on the joint",
     [](const PluginSettings& s) -> std::unique_ptr<JointDriver>
     { return std::make_unique<ConstantTorqueDriver>(s); }},
    {"speed_profile", "velocity motor following a piecewise-linear speed over time",
     [](const PluginSettings& s) -> std::unique_ptr<JointDriver>
     { return std::make_unique<SpeedProfileDriver>(s); }},
};
} // namespace

void RegisterBuiltinJointDrivers(JointDriverRegistry& registry)
{
    RegisterTable(registry, kBuiltinJointDrivers);
}

JointDriverRegistry MakeBuiltinJointDriverRegistry()
{
    JointDriverRegistry r;
    RegisterBuiltinJointDrivers(r);
    return r;
}

void RegisterBuiltinDrivers(DriverRegistry& registry)
{
    RegisterTable(registry, kBuiltinDrivers);
}

DriverRegistry MakeBuiltinDriverRegistry()
{
    DriverRegistry r;
    RegisterBuiltinDrivers(r);
    return r;
}

} // namespace grit
