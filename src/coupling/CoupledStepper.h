// The one coupled step of soil and rigid bodies, for the wheel rig, vehicles, soil-only scenes and
// hosts of the public API alike (docs/design.md, "One coupled step").
#pragma once

#include "coupling/BodyCoupling.h"
#include "coupling/RigidBodies.h"
#include "granular/World.h"

#include <vector>

namespace grit
{

/// Told of each coupled step on the stepper's one clock (t: the step's start, dt: its length, s),
/// as Jolt's PhysicsStepListener. Listeners run in the order they were added.
class StepListener
{
public:
    virtual ~StepListener() = default;
    /// Before anything of the step [t, t + dt] runs: timed events (a wall taken away).
    virtual void OnStepBegin(Real /*t*/, Real /*dt*/) {}
    /// After the soil's substeps and before the rigid step over [t, t + dt]: drivers command it
    /// (motors, kinematic bodies, joint torques).
    virtual void OnRigidStep(Real /*t*/, Real /*dt*/) {}
    /// Once the step [t, t + dt] is done: measurements.
    virtual void OnStepEnd(Real /*t*/, Real /*dt*/) {}
};

/// One coupled step, in this order:
///  1. listeners' OnStepBegin;
///  2. N soil steps of dt_soil each; before soil step k, each coupled body's mesh is placed where
///     its rigid pose and velocity carry it in k dt_soil (k = 0: the rigid pose itself);
///  3. each body's soil wrench, averaged over the N soil steps, is held on it over the rigid step;
///  4. listeners' OnRigidStep; the rigid bodies advance by N dt_soil;
///  5. listeners' OnStepEnd.
/// Without a coupling (no bodies) a step is the listeners and N soil steps. N = 1 is the wheel
/// rig's and the vehicles' step (docs/coupling.md).
class CoupledStepper
{
public:
    /// `rigid` and `coupling` may be null together (soil alone).
    CoupledStepper(GranularWorld& soil, RigidBodies* rigid, BodyCoupling* coupling);
    void AddListener(StepListener* listener) { mListeners.push_back(listener); }
    /// Soil steps per rigid step (>= 1).
    void SetSubsteps(std::size_t n);
    std::size_t Substeps() const { return mSubsteps; }
    void Step();
    /// The one clock: the soil's time, s.
    Real Time() const { return mSoil.Time(); }

private:
    GranularWorld& mSoil;
    RigidBodies* mRigid;
    BodyCoupling* mCoupling;
    std::vector<StepListener*> mListeners;
    std::size_t mSubsteps = 1;
};

} // namespace grit
