// Builds the granular side of a checked scene: world settings, materials, pairs, templates, the
// contact model, walls and listed particles. Template and material ids follow the scene's order.
#pragma once

#include "core/TriangleMesh.h"
#include "coupling/JointDriver.h"
#include "coupling/WheelDriver.h"
#include "granular/World.h"
#include "scene/Scene.h"

#include <memory>
#include <string>
#include <vector>

namespace grit
{

WorldSettings MakeWorldSettings(const Scene& s);
/// The contact model the scene names ("auto": Hertz-Mindlin+JKR when a pair has gamma > 0, else
/// Hertz-Mindlin), built from its settings; a plugin library is loaded first when named.
std::unique_ptr<ContactModel> MakeContactModel(const Scene& s);
/// Materials, pairs and templates, in the scene's order (no contact model: no plugin library loads).
void AddSceneMaterials(const Scene& s, GranularWorld& w);
/// Materials, pairs, templates (AddSceneMaterials) and the contact model.
void ConfigureSoil(const Scene& s, GranularWorld& w);
/// The scene's walls; returns, per scene wall, the world wall indices it became (a box is five or six).
std::vector<std::vector<std::size_t>> AddSceneWalls(const Scene& s, GranularWorld& w);
/// The listed particles, in order (clump index = list index when added first).
void AddSceneParticles(const Scene& s, GranularWorld& w);
/// Builds every plugin the scene names once, so bad plugin settings fail before a run starts.
/// With `loadLibraries` false a contact model from a plugin library is not checked: loading the
/// library would run its code.
void ValidatePlugins(const Scene& s, bool loadLibraries = true);
/// Loads every mesh file the scene names (walls, wheel, ground, bodies), so that `grit check` refuses
/// an unreadable or empty one as a run would, naming the scene file and the key.
void ValidateMeshes(const Scene& s);
/// The wheel drivers a scene's wheel may name: the built-ins, and those of its driver library.
DriverRegistry WheelDrivers(const WheelSpec& w);
/// The joint drivers a joint may name: the built-ins, and those of its driver library.
JointDriverRegistry JointDrivers(const JointSpec& j);
/// The wheel's mesh as the rig uses it (scaled by wheel.mesh_scale), refused when wheel.radius
/// or wheel.width does not match it: the radius must lie between 0.8 and 1.01 of the mesh's
/// largest distance from the axle (lugs may stand above the rim) and the width within 2 % of
/// its extent along the axle. A CAD file in millimetres is off by 1000.
TriangleMesh LoadWheelMesh(const Scene& s);
TemplateId TemplateIndex(const Scene& s, const std::string& name);
const ScaleDistribution* FindDistribution(const Scene& s, const std::string& name);

} // namespace grit
