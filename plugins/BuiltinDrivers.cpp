#include "BuiltinDrivers.h"

#include "driver/ConstantSlip.h"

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
} // namespace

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
