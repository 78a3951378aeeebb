// The contact-model interface: a model computes forces for a batch of contacts per call.
#pragma once

#include "core/Types.h"
#include "granular/Material.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace grit
{

/// A batch of contacts in SoA form. The engine fills the inputs; the model writes the outputs and
/// updates the history. Side i is a particle sphere; side j is another sphere or a wall.
struct ContactBatch
{
    std::size_t count = 0;
    Real dt = 0; ///< time the tangential springs advance over, s: the step (0 at a world's first evaluation)
    // --- inputs ---
    const Real* overlap = nullptr;          ///< delta_n, m: > 0 overlapping, < 0 a gap
    const Vec3* normal = nullptr;           ///< unit normal from j towards i
    const Vec3* relativeVelocity = nullptr; ///< velocity of i minus velocity of j at the contact point, m/s,
                                            ///< predicted to the end of the step (the dampers see it)
    /// The same relative velocity at mid-step, the one the positions drifted with over the step
    /// (m/s): the tangential spring advances by its tangential part times dt. Null: relativeVelocity.
    const Vec3* springVelocity = nullptr;
    const Real* Rstar = nullptr;         ///< equivalent radius (Eq. 2), m
    const Real* mstar = nullptr;         ///< equivalent mass (Eq. 5), kg
    const std::uint32_t* pair = nullptr; ///< material pair index (MaterialTable::PairIndex)
    const PairCoeffs* pairs = nullptr;   ///< all pair coefficients, indexed by `pair`
    Real* history = nullptr;             ///< HistorySize() values per contact, contiguous
    // --- outputs ---
    Vec3* force = nullptr;            ///< total contact force on i, N (j receives -force)
    Real* rollingLoad = nullptr;      ///< mu_r * F_load, N: the rolling torque of Eq. 11 per metre of arm
    std::uint8_t* touching = nullptr; ///< 1 if the contact carries force this step, else 0
};

/// A contact law. Built-in laws are plugins (see plugins/contact); each declares the material keys
/// it reads, the history it keeps per contact and how far beyond touch it acts.
class ContactModel
{
public:
    virtual ~ContactModel() = default;
    /// Registered name, e.g. "hertz_mindlin".
    virtual std::string Name() const = 0;
    /// Pair keys the model reads (e.g. restitution, static_friction, ...).
    virtual std::vector<std::string> MaterialKeys() const = 0;
    /// Number of Reals of history per contact.
    virtual int HistorySize() const = 0;
    /// Largest separation (m, >= 0) beyond geometric touch at which the model can still act, for a
    /// pair with coefficients `c` and equivalent radius `Rstar` (m).
    virtual Real InteractionRange(const PairCoeffs& c, Real Rstar) const = 0;
    /// Computes forces for the whole batch.
    virtual void Compute(const ContactBatch& batch) const = 0;
};

} // namespace grit
