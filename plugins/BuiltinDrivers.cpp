#include "BuiltinDrivers.h"

#include "driver/ConstantSlip.h"
#include "driver/JointDrivers.h"

namespace grit
{

namespace
{
struct BuiltinDriver
{
    const char* name;
    const char* description;
    std::unique_ptr<WheelDriver> (*make)(const PluginSettings&);
};

// The checked-in table of built-in drivers.
const BuiltinDriver kBuiltinDrivers[] = {
    {"constant_slip", "constant omega, carriage at omega r (1 - i) (Eq. 14), free or prescribed sinkage",
     [](const PluginSettings& s) -> std::unique_ptr<WheelDriver>
     { return std::make_unique<ConstantSlipDriver>(ConstantSlipSettings::Parse(s)); }},
};

struct BuiltinJointDriver
{
    const char* name;
    const char* description;
    std::unique_ptr<JointDriver> (*make)(const PluginSettings&);
};

// The checked-in table of built-in joint drivers (vehicles).
const BuiltinJointDriver kBuiltinJointDrivers[] = {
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
    for (const auto& d : kBuiltinJointDrivers)
        registry.Register(d.name, d.description, d.make);
}

JointDriverRegistry MakeBuiltinJointDriverRegistry()
{
    JointDriverRegistry r;
    RegisterBuiltinJointDrivers(r);
    return r;
}

void RegisterBuiltinDrivers(DriverRegistry& registry)
{
    for (const auto& d : kBuiltinDrivers)
        registry.Register(d.name, d.description, d.make);
}

DriverRegistry MakeBuiltinDriverRegistry()
{
    DriverRegistry r;
    RegisterBuiltinDrivers(r);
    return r;
}

} // namespace grit
