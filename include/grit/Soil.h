// The granular soil as a module a multibody program drives, in the shape of Chrono's co-simulation
// terrain node: the host owns its rigid bodies, tells the soil where each one is (SetBodyState),
// advances the soil, and reads the soil's wrench on each body back (BodyWrench).
#pragma once

#include "grit/Mesh.h"
#include "grit/Types.h"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace grit
{

/// How a Soil steps. SI units.
struct SoilSettings
{
    Vector3 gravity{0, 0, -9.81}; ///< m/s^2
    /// Time step, s; 0: rayleighFraction x the Rayleigh step of the particles at the first step.
    double timeStep = 0;
    double rayleighFraction = 0.2;
    /// OpenMP threads this soil steps with (>= 1). Results do not depend on it, bit for bit.
    int threads = 1;
    /// "hertz_mindlin", "hertz_mindlin_jkr" or one a plugin registered (docs/granular.md).
    std::string contactModel = "hertz_mindlin";
    /// A shared library registering more contact models (include/grit/Plugin.h); "" for none.
    std::string pluginLibrary;
    /// The contact model's settings, key and value as a scene file's contact_model.settings.
    std::vector<std::pair<std::string, std::string>> contactSettings;
};

/// A material's bulk properties: density kg/m^3, Young's modulus Pa, Poisson's ratio.
struct MaterialProperties
{
    std::string name;
    double density = 0, youngsModulus = 0, poissonRatio = 0;
    bool rigid = false; ///< walls and bodies that do not deform (moduli ignored)
};

/// A material pair's coefficients (Jelinek et al. 2024, Table 2): restitution, static and rolling
/// friction (dimensionless), surface energy J/m^2 (Hertz-Mindlin+JKR only).
struct PairProperties
{
    double restitution = 0.5, staticFriction = 0.5, rollingFriction = 0, surfaceEnergy = 0;
};

/// The particles' state, clump by clump (positions m, velocities m/s) and sphere by sphere.
struct ParticleState
{
    std::vector<std::uint64_t> id;
    std::vector<Vector3> position, velocity, angularVelocity;
    std::vector<Quaternion> orientation;
    std::vector<Vector3> spherePosition;
    std::vector<double> sphereRadius;
    std::vector<std::uint32_t> sphereOwner; ///< index of the clump each sphere belongs to
};

/// A granular world and the rigid bodies it touches. Not copyable; movable. One Soil is used by
/// one thread at a time; separate Soils are independent.
class GRIT_API Soil
{
public:
    explicit Soil(const SoilSettings& settings = {});
    /// The soil of a scene file (docs/scenes.md) with `overrides` ("path.to.key=value"): its
    /// materials, pairs, contact model, walls, listed particles and bed (loaded, or built and
    /// saved as the scene says), and its solver's time step and threads. The scene's wheel and
    /// bodies are not built: the host adds its own (AddBody).
    static Soil FromScene(const std::string& path, const std::vector<std::string>& overrides = {});
    ~Soil();
    Soil(Soil&&) noexcept;
    Soil& operator=(Soil&&) noexcept;

    MaterialHandle AddMaterial(const MaterialProperties& m);
    MaterialHandle FindMaterial(const std::string& name) const;
    void SetPair(MaterialHandle a, MaterialHandle b, const PairProperties& p);
    TemplateHandle AddSphereTemplate(double radius);
    /// A rigid clump of spheres (centres m in the template frame, radii m).
    TemplateHandle AddClumpTemplate(const std::vector<Vector3>& centres, const std::vector<double>& radii);
    /// Adds a particle; returns its index in ParticleState. Before the first step only.
    std::size_t AddParticle(TemplateHandle t, MaterialHandle m, const Vector3& position,
                            const Quaternion& orientation = {}, const Vector3& velocity = {});
    /// A fixed plane through `point` (m) with `normal` pointing into the soil.
    WallHandle AddPlane(const Vector3& point, const Vector3& normal, MaterialHandle m);
    /// A rigid body's surface, `surface` in its body frame, placed by SetBodyState (at the origin
    /// until then).
    BodyHandle AddBody(const Mesh& surface, MaterialHandle m);
    /// Takes the body out of the soil; its handle (and copies of it) are refused from then on.
    void RemoveBody(BodyHandle b);

    /// Where the body is now and how it moves. Over an Advance it moves on with this velocity.
    void SetBodyState(BodyHandle b, const BodyState& s);
    BodyState GetBodyState(BodyHandle b) const;
    /// The soil's wrench on the body, averaged over the steps of the last Advance (N, N m about
    /// the body's origin).
    Wrench BodyWrench(BodyHandle b) const;
    /// Steps the soil through `duration` s, in whole steps (duration / TimeStep() rounded, at
    /// least one). Bodies move rigidly with their velocities from their states at the call.
    void Advance(double duration);
    void Step(std::size_t steps = 1);

    double Time() const;     ///< s
    double TimeStep() const; ///< s (fixed at the first step; before it, the step it will take)
    /// OpenMP threads the soil steps with from now on (>= 1); results do not depend on it.
    void SetThreads(int threads);
    std::uint64_t StepCount() const;
    std::size_t ParticleCount() const;
    ParticleState Particles() const;
    double KineticEnergy() const; ///< J
    /// FNV-1a hash of the particles' state: equal hashes, equal runs (any thread count).
    std::uint64_t StateHash() const;

    struct Impl;

private:
    std::unique_ptr<Impl> mImpl;
};

} // namespace grit
