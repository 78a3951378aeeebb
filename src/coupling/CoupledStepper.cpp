#include "coupling/CoupledStepper.h"

#include "core/Error.h"

namespace grit
{

CoupledStepper::CoupledStepper(GranularWorld& soil, RigidBodies* rigid, BodyCoupling* coupling)
    : mSoil(soil), mRigid(rigid), mCoupling(coupling)
{
    Require((rigid == nullptr) == (coupling == nullptr),
            "coupled stepper: rigid bodies and coupling go together");
}

void CoupledStepper::SetSubsteps(std::size_t n)
{
    Require(n >= 1, "coupled stepper: at least one soil step per rigid step, got ", n);
    mSubsteps = n;
}

void CoupledStepper::Step()
{
    const Real t = mSoil.Time(), dtSoil = mSoil.TimeStep();
    const Real dt = Real(mSubsteps) * dtSoil;
    for (StepListener* l : mListeners)
        l->OnStepBegin(t, dt);
    for (std::size_t k = 0; k < mSubsteps; ++k)
    {
        if (mCoupling) mCoupling->PlaceMeshes(Real(k) * dtSoil);
        mSoil.Step(1);
        if (mCoupling) mCoupling->AccumulateSoil(k);
    }
    if (mCoupling)
    {
        mCoupling->HoldAverage(mSubsteps);
        for (StepListener* l : mListeners)
            l->OnRigidStep(t, dt);
        mRigid->Advance(dt);
    }
    for (StepListener* l : mListeners)
        l->OnStepEnd(t, dt);
}

} // namespace grit
