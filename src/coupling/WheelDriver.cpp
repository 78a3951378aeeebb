#include "coupling/WheelDriver.h"

#include "core/Error.h"

namespace grit
{

void DriverRegistry::Register(const std::string& name, const std::string& description,
                              WheelDriverFactory factory)
{
    Require(!Has(name), "driver '", name, "' registered twice");
    mEntries.push_back({name, description, std::move(factory)});
}

bool DriverRegistry::Has(const std::string& name) const
{
    for (const auto& e : mEntries)
        if (e.name == name) return true;
    return false;
}

std::vector<std::string> DriverRegistry::Names() const
{
    std::vector<std::string> n;
    for (const auto& e : mEntries)
        n.push_back(e.name);
    return n;
}

std::unique_ptr<WheelDriver> DriverRegistry::Create(const std::string& name,
                                                    const PluginSettings& settings) const
{
    for (const auto& e : mEntries)
        if (e.name == name) return e.factory(settings);
    std::string known;
    for (const auto& e : mEntries)
        known += (known.empty() ? "" : ", ") + e.name;
    Fail("unknown driver '", name, "'; known drivers: ", known);
}

} // namespace grit
