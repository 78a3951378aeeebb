// Test helpers: write scene text to files in a fresh temporary folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace grit::test
{

/// A folder under the system temp directory, emptied on creation.
inline std::filesystem::path ScratchDir(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("grit-test-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string WriteText(const std::filesystem::path& dir, const std::string& name,
                             const std::string& text)
{
    const auto p = dir / name;
    std::ofstream(p) << text;
    return p.string();
}

/// A small valid scene: one sphere dropped on a plane (line numbers matter to the error tests).
inline const char* kMinimalScene = R"(grit: 1
gravity: [0, 0, -9.81]
materials:
  sand: {youngs_modulus: 2.5e7, poisson_ratio: 0.25, density: 2500}
  steel: {rigid: true}
pairs:
  - {materials: [sand, steel], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0}
  - {materials: [sand, sand], restitution: 0.5, static_friction: 0.5, rolling_friction: 0.0}
templates:
  ball: {spheres: [[0, 0, 0, 0.01]]}
contact_model: {name: hertz_mindlin}
particles:
  - {template: ball, material: sand, position: [0, 0, 0.0102], record: true}
walls:
  - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel, record: true}
solver:
  rayleigh_fraction: 0.1
  end_time: 0.02
output:
  timeseries_every: 5
)";

} // namespace grit::test
