// A checked scene: everything a run needs, read from a resolved SceneNode tree. SI units throughout;
// docs/scenes.md lists every key, its unit and the few documented defaults.
#pragma once

#include "core/Types.h"
#include "granular/ActiveRegion.h"
#include "granular/BedFill.h"
#include "granular/ClumpTemplate.h"
#include "granular/Material.h"
#include "scene/SceneTree.h"

#include <optional>
#include <string>
#include <vector>

namespace grit
{

constexpr int kSceneFormatVersion = 1;

struct TemplateSpec
{
    std::string name;
    std::vector<TemplateSphere> spheres; ///< m
};

struct DistributionSpec
{
    std::string name;
    ScaleDistribution scale; ///< normal (or fixed: sigma 0) or discrete mix
};

struct PairSpec
{
    std::string a, b;
    PairProps props;
    std::string
        surfaceEnergyWhere; ///< "file:line:col: pairs.N.surface_energy" where it was given ("" if not)
};

struct ParticleSpec
{
    std::string templateName, material;
    Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angularVelocity = Vec3::Zero(); ///< m, m/s, rad/s
    Quat orientation = Quat::Identity();
    Real scale = 1;
    Vec3 externalForce = Vec3::Zero(); ///< N, constant
    bool record = false;               ///< its state and contact force go to the timeseries
};

struct WallSpec
{
    std::string name, type; ///< type: plane, box, mesh
    std::string material;
    Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ(); ///< plane, m
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();         ///< box, m
    bool openTop = false;                              ///< box without its top
    std::string file;                                  ///< mesh file
    Vec3 position = Vec3::Zero();                      ///< mesh placement, m
    Real meshScale = 1;                                ///< mesh units to m
    bool record = false;                               ///< its force goes to the timeseries
    Real until = 0;                                    ///< s: removed at this time (0: never)
};

struct BedSpec
{
    std::string file; ///< saved bed (HDF5): loaded if present, built and saved if not
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); ///< the bin, m (floor at lo.z, sides, open top)
    std::string wallMaterial, templateName, material, distribution;
    Real fillHeight = 0;         ///< lattice fill height above the floor, m
    int blocks = 1;              ///< blocks tiled along x (the paper: 5)
    int layers = 1;              ///< the block is filled and settled this many times, each layer on the last
    Real blockSettleTime = 0;    ///< s of settling of one periodic block
    Real maxSettleTime = 0;      ///< s: limit on the settling of the tiled bed
    Real kineticEnergy = 0;      ///< J: the tiled bed is settled when its kinetic energy is below this
    Real timeStepFraction = 0.2; ///< of the Rayleigh step, while building
    std::uint64_t seed = 1;
    std::string sectionText; ///< the bed section as YAML (a saved bed must match it)
    std::string removeSide;  ///< during a run: bin side taken away (x_lo, x_hi, y_lo, y_hi), or ""
    Real removeAt = 0;       ///< s: when it goes
};

struct WheelSpec
{
    std::string mesh, material;
    Real meshScale = 1;                   ///< factor on the mesh file's coordinates (0.001: a file in mm)
    std::string radiusWhere, widthWhere;  ///< file:line:col of the keys, for the mesh check
    Real radius = 0, width = 0, mass = 0; ///< m, m, kg (mass 0: from density and the mesh volume)
    Real density = 0;                     ///< kg/m^3, when the mass is not given
    Vec3 inertia = Vec3::Zero();          ///< principal moments, kg m^2 (zero: see inertiaFrom)
    std::string inertiaFrom = "cylinder"; ///< "cylinder" (solid, radius x width), "mesh", or "given"
    Real startX = 0;                      ///< wheel centre x at t = 0, m
    Real clearance = 0;                   ///< lowest point above the bed surface at t = 0, m
    bool clearGrains = false;  ///< clearance from the highest grain under the wheel, not the mean surface
    Real maxMotorTorque = 1e5; ///< N m
    std::string driver, driverWhere;
    std::string driverLibrary; ///< a plugin library the driver comes from ("" for the built-ins)
    std::vector<std::pair<std::string, std::string>> driverSettings;
};

/// A rigid ground for Bullet's contacts with shaped bodies (not seen by the particles).
struct GroundSpec
{
    std::string mesh;             ///< file
    Vec3 position = Vec3::Zero(); ///< m
    Real friction = 0;
};

/// A rigid body of a vehicle scene.
struct BodySpec
{
    std::string name, mesh;      ///< mesh: body frame about the COM (optional unless soil or convex)
    Real mass = 0, density = 0;  ///< kg, or kg/m^3 with a mesh
    Vec3 inertia = Vec3::Zero(); ///< principal moments, kg m^2 (zero: from the mesh)
    Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), angularVelocity = Vec3::Zero();
    Quat orientation = Quat::Identity();
    std::string soilMaterial;   ///< coupled to the particles through its mesh when not empty
    std::string shape = "none"; ///< Bullet contact shape: none, box, sphere, cylinder, convex
    Vec3 halfExtents = Vec3::Zero();
    Real radius = 0, halfWidth = 0, friction = 0.8;
    Real wheelRadius = 0; ///< m: a wheel, for its slip column (0: not a wheel)
};

struct JointSpec
{
    std::string name, type, a, b; ///< a may be "world"
    Vec3 anchor = Vec3::Zero(), axis = Vec3::UnitY();
    Real stiffness = 0, damping = 0;
    std::string driver, driverWhere;
    std::string driverLibrary; ///< a plugin library the driver comes from ("" for the built-ins)
    std::vector<std::pair<std::string, std::string>> driverSettings;
};

struct SolverSpec
{
    Real timeStep = 0;             ///< s (0: use rayleighFraction)
    Real rayleighFraction = 0;     ///< of the Rayleigh time step
    Real endTime = 0;              ///< s (0: not by time)
    std::optional<Real> endWheelX; ///< stop when the wheel centre passes this x, m
    int threads = 0;               ///< 0: all available
    long soilSubsteps = 1;         ///< soil steps per rigid step (CoupledStepper), >= 1
    std::string soilSubstepsWhere; ///< file:line:col of solver.soil_substeps
    Real skin = 0;                 ///< m, 0: the engine's default
    Real maxInitialOverlap = 0.1;  ///< largest overlap at the start / the smaller radius (0: any)
    Real maxSpeed = -1;            ///< m/s: a faster particle means the run blew up (0: unbounded, < 0: auto)
    Real maxOverlap = 1.0;         ///< deepest overlap during the run / the smaller radius (0: any)
    Real maxEnergyGain = 1.0;      ///< energy rise allowed without work done, of the start's (0: any)
    /// `solver.active_region`: soil at rest far from the bodies frozen (on by default for a wheel rig).
    ActiveRegionSettings activeRegion;
    /// m: the point the rigid (Bullet, single-precision) world measures coordinates from; see
    /// RigidWorld. Near the wheel's axle it resolves the wheel's small vertical motions.
    Vec3 rigidOrigin = Vec3::Zero();
    /// `rigid_origin: axle`, the default with a wheel: (0, 0, the wheel's axle height at the start)
    bool rigidOriginAtAxle = false;
};

struct OutputSpec
{
    long timeseriesEvery = 100;    ///< steps between timeseries records
    long flushEvery = 10;          ///< records between flushes to disk
    long snapshotEvery = 0;        ///< steps between particle snapshots (0: first and last only)
    long checkpointEvery = 0;      ///< steps between checkpoints (0: only on SIGINT/SIGTERM)
    std::string windowBy = "time"; ///< summary window over "time" (s) or "wheel_x" (m)
    Real windowLo = -1e300, windowHi = 1e300;
};

struct ExpectSpec
{
    std::string name, quantity, stat; ///< stat: mean, max, min, final, initial, std, duration
    std::string windowBy = "time";
    Real windowLo = -1e300, windowHi = 1e300;
    Real value = 0, tolerance = 0, absoluteTolerance = 0; ///< relative and absolute
    std::string where;                                    ///< file:line of the expectation
};

struct Scene
{
    std::string file;         ///< the scene file as given
    std::string resolvedText; ///< the resolved tree as YAML (includes, overrides, variables applied)
    /// Values accepted but far outside what their quantity takes physically ("file:line:col: key =
    /// value lies outside [lo, hi] ..."); LoadScene logs each as a warning.
    std::vector<std::string> warnings;
    Vec3 gravity = Vec3(0, 0, -9.81);
    std::vector<bool> periodic = {false, false, false};
    Vec3 periodicLo = Vec3::Zero(), periodicHi = Vec3::Zero();
    std::vector<MaterialProps> materials;
    std::vector<PairSpec> pairs;
    std::vector<TemplateSpec> templates;
    std::vector<DistributionSpec> distributions;
    std::string contactModel, contactModelWhere; ///< name, and file:line:col of the name
    std::vector<std::pair<std::string, std::string>> contactSettings;
    std::string pluginLibrary;
    std::vector<ParticleSpec> particles;
    std::vector<WallSpec> walls;
    std::optional<BedSpec> bed;
    std::optional<WheelSpec> wheel;
    std::optional<GroundSpec> ground;
    std::vector<BodySpec> bodies;
    std::vector<JointSpec> joints;
    SolverSpec solver;
    OutputSpec output;
    std::vector<ExpectSpec> expects;
};

/// Loads, resolves (includes, `overrides` as path=value, variables) and checks a scene file. Every
/// problem throws a GritError naming the file, line, column and key path. With `loadPlugins` false
/// a contact-model plugin library is not loaded (its file must exist), so no code of it runs.
Scene LoadScene(const std::string& path, const std::vector<std::string>& overrides = {},
                bool loadPlugins = true);
/// Checks an already resolved tree (`file` names it in messages).
Scene ReadScene(const SceneNode& root, const std::string& file);

} // namespace grit
