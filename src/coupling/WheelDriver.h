// Wheel drivers: what the rig's carriage, axle motor and slider are told to do each step. Drivers are
// plugins (plugins/driver), built by name from plain settings through a DriverRegistry.
#pragma once

#include "core/Types.h"
#include "granular/PluginSettings.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace grit
{

/// What a driver sees of the rig.
struct WheelState
{
    Real time = 0;       ///< s since the start
    Real axleHeight = 0; ///< m
    Real radius = 0;     ///< wheel radius, m
};

/// What a driver asks for.
struct WheelCommand
{
    Real carriageSpeed = 0;    ///< forward speed of the carriage, m/s
    Real omega = 0;            ///< axle speed about +y, rad/s
    bool sliderDriven = false; ///< false: the slider is free (free sinkage)
    Real sliderVelocity = 0;   ///< wheel velocity along the slider when driven, m/s (negative lowers)
    Real maxSliderForce = 0;   ///< N
};

class WheelDriver
{
public:
    virtual ~WheelDriver() = default;
    virtual std::string Name() const = 0;
    /// The command for the step that starts at `state.time` (drivers may keep state, e.g. holding).
    virtual WheelCommand Command(const WheelState& state) = 0;
};

using WheelDriverFactory = std::function<std::unique_ptr<WheelDriver>(const PluginSettings&)>;

/// Drivers by name; built-ins come from the table in plugins/BuiltinPlugins.cpp.
class DriverRegistry
{
public:
    void Register(const std::string& name, const std::string& description, WheelDriverFactory factory);
    std::unique_ptr<WheelDriver> Create(const std::string& name, const PluginSettings& settings) const;
    bool Has(const std::string& name) const;
    std::vector<std::string> Names() const;

private:
    struct Entry
    {
        std::string name, description;
        WheelDriverFactory factory;
    };
    std::vector<Entry> mEntries;
};

} // namespace grit
