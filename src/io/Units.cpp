#include "io/Units.h"

#include "core/Error.h"

#include <array>
#include <map>
#include <utility>

namespace grit
{
namespace
{

bool EndsWith(const std::string& s, const std::string& tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Whole names first, then name endings (longest first where one ends another).
const std::map<std::string, std::string> kColumns = {
    {"time", "s"},         {"kinetic_energy", "J"}, {"contacts", "1"},       {"frozen_fraction", "1"},
    {"net_traction", "N"}, {"gross_traction", "N"}, {"vertical_force", "N"}, {"sinkage", "m"},
    {"slip", "1"},         {"motor_torque", "N m"}, {"axle_height", "m"},    {"soil_fz_total", "N"}};

const std::array<std::pair<const char*, const char*>, 24> kEndings = {{
    {"_local_sinkage", "m"},
    {"_sinkage", "m"},
    {"_translation", "m"},
    {"_torque", "N m"},
    {"_slip", "1"},
    {"_qw", "1"},
    {"_qx", "1"},
    {"_qy", "1"},
    {"_qz", "1"},
    {"_vx", "m/s"},
    {"_vy", "m/s"},
    {"_vz", "m/s"},
    {"_wx", "rad/s"},
    {"_wy", "rad/s"},
    {"_wz", "rad/s"},
    {"_fx", "N"},
    {"_fy", "N"},
    {"_fz", "N"},
    {"_tx", "N m"},
    {"_ty", "N m"},
    {"_tz", "N m"},
    {"_x", "m"},
    {"_y", "m"},
    {"_z", "m"},
}};

const std::map<std::string, std::string> kDescriptions = {
    {"net_traction", "sum of the forward (x) components of the soil's forces on the wheel (Eq. 15); "
                     "positive drives the wheel forward"},
    {"gross_traction", "the soil's torque about the axle over the wheel radius (Eq. 16); positive when "
                       "it resists the driven sense of rotation"},
    {"vertical_force", "z component of the soil's force on the wheel; positive upwards"},
    {"sinkage", "the bed's settled mean surface height minus the wheel's lowest point; positive below it"},
    {"slip", "1 - v_x / (omega_y r) from the wheel's own motion (Eq. 14)"},
    {"motor_torque", "torque the axle motor applied, about +y"},
};

const std::map<std::string, std::string> kDatasets = {
    {"position", "m"},        {"velocity", "m/s"},    {"angular_velocity", "rad/s"},
    {"orientation", "1"},     {"template", "1"},      {"id", "1"},
    {"sphere_position", "m"}, {"sphere_radius", "m"}, {"sphere_owner", "1"},
    {"vertices", "m"},        {"triangles", "1"},
};

} // namespace

std::string ColumnUnit(const std::string& column)
{
    if (auto it = kColumns.find(column); it != kColumns.end()) return it->second;
    for (const auto& [tail, unit] : kEndings)
        if (EndsWith(column, tail)) return unit;
    Fail("timeseries column '", column, "' has no unit in src/io/Units.cpp");
}

std::string ColumnDescription(const std::string& column)
{
    const auto it = kDescriptions.find(column);
    return it == kDescriptions.end() ? std::string() : it->second;
}

std::string DatasetUnit(const std::string& dataset)
{
    const auto it = kDatasets.find(dataset);
    Require(it != kDatasets.end(), "dataset '", dataset, "' has no unit in src/io/Units.cpp");
    return it->second;
}

} // namespace grit
