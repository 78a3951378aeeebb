#include "granular/World.h"

#include "core/Error.h"
#include "core/Hash.h"
#include "core/Log.h"
#include "core/Parallel.h"
#include "granular/Integrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <omp.h>
#include <sstream>

namespace grit
{

namespace
{
constexpr std::size_t kChunk = 256;  // contacts per model call
constexpr Real kFar = -1e300;        // overlap reported for pairs far out of range
constexpr int kMaxHistory = 8;       // history Reals per contact a model may keep
constexpr std::size_t kPrefetch = 8; // how far ahead scattered records are prefetched

// Asks for every 64-byte cache line a record of type T spans (records need not be line-aligned);
// kWrite = 1 fetches them for a write that follows.
template <int kWrite = 0, class T> inline void PrefetchRecord(const T* p)
{
    const char* c = reinterpret_cast<const char*>(p);
    for (std::size_t off = 0; off < sizeof(T); off += 64)
        __builtin_prefetch(c + off, kWrite);
    __builtin_prefetch(c + sizeof(T) - 1, kWrite); // the last line of a record that starts mid-line
}
} // namespace

GranularWorld::GranularWorld(const WorldSettings& settings) : mSettings(settings)
{
    Require(settings.gravity.allFinite(), "world: gravity must be three finite numbers (m/s^2)");
    Require(std::isfinite(settings.skin) && settings.skin >= 0,
            "world: skin must be a non-negative number (m)");
    for (int k = 0; k < 3; ++k)
        if (settings.domain.periodic[k])
            Require(settings.domain.Length(k) > 0, "world: periodic axis ", k, " needs hi > lo");
}

TemplateId GranularWorld::AddTemplate(const ClumpTemplate& t)
{
    mTemplates.push_back(t);
    return TemplateId(mTemplates.size() - 1);
}

std::uint32_t GranularWorld::AddClump(TemplateId tpl, const Vec3& x, const Quat& q, Real scale,
                                      MaterialId mat, const Vec3& v, const Vec3& w)
{
    Require(tpl < mTemplates.size(), "clump: unknown template id ", tpl);
    Require(mat < mMaterials.Count(), "clump: unknown material id ", mat);
    const MaterialProps& m = mMaterials.Material(mat);
    Require(!m.rigid, "clump: material '", m.name, "' is rigid; particles need a deformable material");
    mDirty = true;
    return mParticles.AddClump(mTemplates[tpl], tpl, x, q, scale, mat, m.density, v, w);
}

std::size_t GranularWorld::AddWall(std::unique_ptr<Wall> wall)
{
    Require(wall != nullptr, "wall: null");
    Require(wall->material < mMaterials.Count(), "wall: unknown material id ", wall->material);
    mWalls.push_back(std::move(wall));
    mDirty = true;
    return mWalls.size() - 1;
}

void GranularWorld::RemoveWall(std::size_t k)
{
    Require(k < mWalls.size(), "world: no wall ", k);
    // From the next force evaluation on it touches nothing; its contacts end (history dropped at the
    // next rebuild, forced now so no stale candidate lingers).
    mWalls[k]->removed = true;
    mForceRebuild = true;
}

void GranularWorld::SetContactModel(std::unique_ptr<ContactModel> model)
{
    Require(model != nullptr, "world: contact model is null");
    Require(model->HistorySize() >= 0 && model->HistorySize() <= kMaxHistory, "contact model '",
            model->Name(), "': history size ", model->HistorySize(), " outside [0, ", kMaxHistory, "]");
    mModel = std::move(model);
    mPairs = ContactList();
    mWallContacts = ContactList();
    mPairs.historySize = mWallContacts.historySize = mModel->HistorySize();
    mWallContacts.keepGeometry = true;
    mDirty = true;
}

Real GranularWorld::RayleighTimeStep() const
{
    Require(mParticles.SphereCount() > 0, "Rayleigh time step: no particles");
    Real best = 1e300;
    for (std::size_t s = 0; s < mParticles.SphereCount(); ++s)
    {
        const MaterialProps& m = mMaterials.Material(mParticles.material[mParticles.sphereOwner[s]]);
        const Real t = kPi * mParticles.sphereRadius[s] * std::sqrt(m.density / m.ShearModulus()) /
                       (0.1631 * m.poissonRatio + 0.8766);
        best = std::min(best, t);
    }
    return best;
}

void GranularWorld::SetTimeStep(Real dt)
{
    Require(std::isfinite(dt) && dt > 0, "time step must be a positive number of seconds, got ", dt);
    mDt = dt;
}

void GranularWorld::SetTimeStepFraction(Real fraction)
{
    Require(std::isfinite(fraction) && fraction > 0 && fraction <= 1,
            "time step fraction of the Rayleigh step must be in (0, 1], got ", fraction);
    SetTimeStep(fraction * RayleighTimeStep());
}

void GranularWorld::SetupRange()
{
    Require(mModel != nullptr, "world: no contact model set");
    Require(mDt > 0, "world: no time step set");
    Real rmin = 1e300, rmax = 0;
    for (Real r : mParticles.sphereRadius)
    {
        rmin = std::min(rmin, r);
        rmax = std::max(rmax, r);
    }
    // Every material pair that can meet must be defined, and the search must reach as far as the
    // model acts (JKR pulls beyond touch; the range grows with R*, so r_max bounds it).
    std::vector<char> used(mMaterials.Count(), 0);
    for (MaterialId m : mParticles.material)
        used[m] = 1;
    mRange = 0;
    for (MaterialId a = 0; a < mMaterials.Count(); ++a)
    {
        if (!used[a]) continue;
        for (MaterialId b = 0; b < mMaterials.Count(); ++b)
        {
            bool needed = used[b] != 0;
            for (const auto& w : mWalls)
                needed |= w->material == b;
            if (!needed) continue;
            mRange = std::max(mRange, mModel->InteractionRange(mMaterials.Pair(a, b), rmax));
        }
    }
    mSkin = mSettings.skin > 0 ? mSettings.skin : (rmin < 1e300 ? 0.25 * rmin : 0.0);
    // A skin far beyond the spheres' size lists pairs out to that distance at every rebuild: the
    // lists' memory and build time grow with its cube (a skin of 1e6 m took 687 MB for ten steps).
    if (mSettings.skin > 4 * rmax && rmax > 0 && !mSkinWarned)
    {
        mSkinWarned = true;
        Log(LogLevel::Warning, "solver.skin = ", mSettings.skin, " m is ", mSettings.skin / rmax,
            " x the largest sphere radius (", rmax,
            " m): every neighbour rebuild lists the pairs within it, so memory and time grow with its cube; "
            "0.25-0.5 x the smallest radius is usual");
    }
}

void GranularWorld::Prepare()
{
    // What the caller changed is no state the watches' references hold: they are set again below.
    mWatching = false;
    SetupRange();
    for (std::size_t c = 0; c < mParticles.ClumpCount(); ++c)
        mParticles.angularVelocity[c] =
            AngularVelocity(mParticles, c, mParticles.angularMomentum[c], mParticles.orientation[c]);
    ResetContactVelocities(mParticles);
    mParticles.UpdateSpherePositions();
    // The caller may have changed any particle: every one starts awake.
    mActive.Configure(mSettings.activeRegion, mDt);
    mActive.Resize(mParticles.ClumpCount(), mParticles.SphereCount());
    mActive.WakeAll();
    Rebuild();
    // The forces of the state as it is: no time has passed, so the tangential springs do not advance.
    mSpringDt = 0;
    ComputeForces();
    if (mStep == 0)
    {
        RequireModestOverlaps();
        SetSpeedBound();
    }
    else // particles added or changed part way (a bed built in layers): energy from here on
        SetEnergyReference();
    mDirty = false;
}

void GranularWorld::SetSpeedBound()
{
    SetEnergyReference();
    mMaxSpeed = mSettings.maxSpeed;
    if (mMaxSpeed >= 0) return;
    // Nothing in a granular scene outruns its fastest particle and free fall over its height by a
    // factor of ten; a step too large for the contacts does, without ever making a NaN.
    const ParticleStore& P = mParticles;
    const Vec3 g = mSettings.gravity;
    const Vec3 down = g.norm() > 0 ? Vec3(g.normalized()) : Vec3::Zero();
    Real v = 0, lo = 1e300, hi = -1e300;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
    {
        v = std::max(v, P.velocity[c].norm());
        lo = std::min(lo, P.position[c].dot(down));
        hi = std::max(hi, P.position[c].dot(down));
    }
    const Real fall = hi > lo ? std::sqrt(2.0 * g.norm() * (hi - lo)) : 0.0;
    mMaxSpeed = 10.0 + 10.0 * (v + fall);
}

void GranularWorld::SetEnergyReference()
{
    const ParticleStore& P = mParticles;
    const Vec3 g = mSettings.gravity;
    const Vec3 down = g.norm() > 0 ? Vec3(g.normalized()) : Vec3::Zero();
    Real hi = -1e300;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        hi = std::max(hi, P.position[c].dot(down));
    // The energy the start state has to give: its kinetic energy, its weight over its height above
    // the lowest particle, and the elastic energy of its contacts (at most F delta / 2 each).
    Real scale = 0;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        scale += 0.5 * P.mass[c] * P.velocity[c].squaredNorm() +
                 0.5 * P.angularVelocity[c].dot(P.angularMomentum[c]) +
                 P.mass[c] * g.norm() * (hi - P.position[c].dot(down));
    const Domain::Image image = mSettings.domain.MakeImage();
    for (std::size_t k = 0; k < mPairs.Size(); ++k)
    {
        const Real delta = PairOverlap(k, image);
        if (delta > 0 && k < mPairSlot.size()) scale += 0.5 * mPairResult[mPairSlot[k]].force.norm() * delta;
    }
    for (std::size_t k = 0; k < mWallContacts.Size(); ++k)
        if (mWallContacts.present[k] && mWallContacts.geometry[k].overlap > 0)
            scale += 0.5 * mWallContacts.result[k].force.norm() * mWallContacts.geometry[k].overlap;
    mEnergyStart = MechanicalEnergy();
    mEnergyScale = scale;
    mWatching = true;
}

Real GranularWorld::PairOverlap(std::size_t k, const Domain::Image& image) const
{
    const std::vector<SphereKinematics>& K = mParticles.sphereKinematics;
    const SphereKinematics& A = K[KeyFirst(mPairs.key[k])];
    const SphereKinematics& B = K[KeySecond(mPairs.key[k])];
    const Vec3 d = mSettings.domain.AnyPeriodic() ? Vec3(image(A.x - B.x)) : Vec3(A.x - B.x);
    return A.r + B.r - d.norm();
}

Real GranularWorld::MechanicalEnergy() const
{
    const ParticleStore& P = mParticles;
    Real e = 0;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        e += 0.5 * P.mass[c] * P.velocity[c].squaredNorm() +
             0.5 * P.angularVelocity[c].dot(P.angularMomentum[c]) -
             P.mass[c] * mSettings.gravity.dot(P.position[c]);
    return e;
}

bool GranularWorld::WorkDone() const
{
    // Gravity along a periodic axis is an endless slope: its work has no bound to compare with.
    for (int k = 0; k < 3; ++k)
        if (mSettings.domain.periodic[k] && mSettings.gravity[k] != 0) return true;
    for (const auto& w : mWalls)
        if (!w->removed && w->DoesWork()) return true;
    for (const Vec3& f : mParticles.externalForce)
        if (f.squaredNorm() > 0) return true;
    return false;
}

namespace
{
std::string When(bool midStep, std::uint64_t step, Real time)
{
    std::ostringstream s;
    s << (midStep ? "during step " : "by the end of step ") << (midStep ? step + 1 : step)
      << (midStep ? " (from t = " : " (t = ") << time << " s)";
    return s.str();
}
} // namespace

void GranularWorld::RequireBoundedOverlaps(bool midStep) const
{
    const Real f = mSettings.maxOverlap;
    if (!(f > 0)) return;
    const ParticleStore& P = mParticles;
    const std::vector<SphereKinematics>& K = P.sphereKinematics;
    const Domain::Image image = mSettings.domain.MakeImage();
    Real worst = 0, depth = 0, radius = 0;
    std::string what;
    for (std::size_t k = 0; k < mPairs.Size(); ++k)
    {
        const SphereKinematics& A = K[KeyFirst(mPairs.key[k])];
        const SphereKinematics& B = K[KeySecond(mPairs.key[k])];
        const Real r = std::min(A.r, B.r), delta = PairOverlap(k, image);
        if (delta > f * r && delta / r > worst)
        {
            worst = delta / r;
            depth = delta;
            radius = r;
            what = "particle " + std::to_string(P.id[A.owner]) + " and particle " +
                   std::to_string(P.id[B.owner]);
        }
    }
    for (std::size_t k = 0; k < mWallContacts.Size(); ++k)
    {
        if (!mWallContacts.present[k]) continue;
        const std::size_t wall = KeyWall(mWallContacts.key[k]);
        if (!dynamic_cast<const PlaneWall*>(mWalls[wall].get())) continue;
        const SphereKinematics& A = K[KeyFirst(mWallContacts.key[k])];
        const Real delta = mWallContacts.geometry[k].overlap;
        if (delta > f * A.r && delta / A.r > worst)
        {
            worst = delta / A.r;
            depth = delta;
            radius = A.r;
            what = "particle " + std::to_string(P.id[A.owner]) + " and wall " + std::to_string(wall);
        }
    }
    if (worst == 0) return;
    std::ostringstream s;
    s << "contacts failed " << When(midStep, mStep, mTime) << ": " << what << " overlap by " << depth
      << " m, " << worst << " of the smaller radius " << radius << " m, beyond solver.max_overlap = " << f
      << ". The time step is " << mDt << " s";
    const Real rayleigh = RayleighTimeStep();
    if (rayleigh > 0 && std::isfinite(rayleigh)) s << " (" << mDt / rayleigh << " x the Rayleigh step)";
    s << "; a step too large for the contacts, or a load far beyond what the particles' stiffness carries, "
         "does this";
    throw NumericalFailure(s.str());
}

void GranularWorld::RequireNoEnergyGain(bool midStep) const
{
    const Real gain = mSettings.maxEnergyGain;
    if (!(gain > 0) || WorkDone()) return;
    const Real e = MechanicalEnergy();
    // Round-off: the energy is a sum of terms (kinetic, and gravitational from an arbitrary
    // origin) far larger than what a world at rest has to give; 1e-9 of their size is allowed on top.
    const ParticleStore& P = mParticles;
    Real size = 0;
    for (std::size_t c = 0; c < P.ClumpCount(); ++c)
        size += 0.5 * P.mass[c] * P.velocity[c].squaredNorm() +
                P.mass[c] * std::abs(mSettings.gravity.dot(P.position[c]));
    const Real allowed = gain * mEnergyScale + 1e-9 * size;
    // Energies beyond double range (a scene far out of range) leave the finite-state check to it.
    if (!std::isfinite(allowed) || !std::isfinite(e - mEnergyStart) || e - mEnergyStart <= allowed) return;
    std::ostringstream s;
    s << "the energy grew " << When(midStep, mStep, mTime) << " with nothing doing work on the particles: "
      << "kinetic + gravitational energy " << e << " J against " << mEnergyStart
      << " J at the start, a rise of " << (e - mEnergyStart) / mEnergyScale
      << " x the energy the start state had to give (" << mEnergyScale
      << " J; solver.max_energy_gain = " << gain << "). The time step is " << mDt << " s";
    const Real rayleigh = RayleighTimeStep();
    if (rayleigh > 0 && std::isfinite(rayleigh)) s << " (" << mDt / rayleigh << " x the Rayleigh step)";
    s << "; a step too large for the stiffest contact makes energy like this";
    throw NumericalFailure(s.str());
}

void GranularWorld::RequireModestOverlaps() const
{
    const Real f = mSettings.maxInitialOverlap;
    if (!(f > 0)) return;
    const ParticleStore& P = mParticles;
    const std::vector<SphereKinematics>& K = P.sphereKinematics;
    const Domain::Image image = mSettings.domain.MakeImage();
    auto fail = [&](const std::string& what, Real delta, Real r)
    {
        std::ostringstream s;
        s << "particles start overlapping: " << what << " by " << delta << " m, " << delta / r
          << " of the smaller radius " << r << " m (more than solver.max_initial_overlap = " << f
          << "); they would leave at hundreds of m/s. Place them apart (or raise the bound)";
        Fail(s.str());
    };
    for (std::size_t k = 0; k < mPairs.Size(); ++k)
    {
        const SphereKinematics& A = K[KeyFirst(mPairs.key[k])];
        const SphereKinematics& B = K[KeySecond(mPairs.key[k])];
        const Real delta = PairOverlap(k, image), r = std::min(A.r, B.r);
        if (delta > f * r)
            fail("particle " + std::to_string(P.id[A.owner]) + " and particle " +
                     std::to_string(P.id[B.owner]),
                 delta, r);
    }
    // Planes are the bin's: a particle deep in one is misplaced. A rigid body's mesh (a wheel set at a
    // clearance above the bed's mean surface) can start in grains standing above that surface: a
    // warning with the deepest, since the scenes place bodies so on purpose.
    Real deepest = 0;
    std::size_t deep = 0, which = 0;
    for (std::size_t k = 0; k < mWallContacts.Size(); ++k)
    {
        if (!mWallContacts.present[k]) continue;
        const SphereKinematics& A = K[KeyFirst(mWallContacts.key[k])];
        const Real delta = mWallContacts.geometry[k].overlap;
        if (!(delta > f * A.r)) continue;
        const std::size_t wall = KeyWall(mWallContacts.key[k]);
        if (dynamic_cast<const PlaneWall*>(mWalls[wall].get()))
            fail("particle " + std::to_string(P.id[A.owner]) + " and wall " + std::to_string(wall), delta,
                 A.r);
        ++deep;
        if (delta / A.r > deepest)
        {
            deepest = delta / A.r;
            which = wall;
        }
    }
    if (deep > 0)
        Log(LogLevel::Warning, deep, " particles start overlapping a body's mesh (wall ", which,
            ") by more than solver.max_initial_overlap = ", f, " of their radius, the deepest by ", deepest,
            ": they will be pushed out at the start");
}

void GranularWorld::RequireFiniteState(bool midStep) const
{
    const ParticleStore& P = mParticles;
    std::size_t c = P.FirstNonFinite();
    // A blow-up without NaN: a particle faster than any the scene can give it.
    bool fast = false;
    if (c == P.ClumpCount() && mMaxSpeed > 0)
    {
        const Real limit2 = mMaxSpeed * mMaxSpeed;
        for (std::size_t k = 0; k < P.ClumpCount() && !fast; ++k)
            if (P.velocity[k].squaredNorm() > limit2)
            {
                c = k;
                fast = true;
            }
    }
    if (c == P.ClumpCount())
    {
        // Before the first step's references are set (its first rebuild) only finiteness is checked;
        // the start's overlaps have their own check (RequireModestOverlaps, an input error).
        if (!mWatching) return;
        RequireBoundedOverlaps(midStep);
        RequireNoEnergyGain(midStep);
        return;
    }
    auto v = [](const Vec3& a)
    {
        std::ostringstream s;
        s << "(" << a.x() << ", " << a.y() << ", " << a.z() << ")";
        return s.str();
    };
    const Real rayleigh = RayleighTimeStep();
    std::ostringstream s;
    s << (fast ? "a particle moves faster than solver.max_speed = " + std::to_string(mMaxSpeed) +
                     " m/s (a bound of the scene's speeds; set it for a faster scene) "
               : std::string("the state became non-finite "))
      << (midStep ? "during step " : "by the end of step ") << (midStep ? mStep + 1 : mStep)
      << (midStep ? " (from t = " : " (t = ") << mTime << " s): particle " << c << " (id " << P.id[c]
      << ") has position " << v(P.position[c]) << " m, velocity " << v(P.velocity[c])
      << " m/s, angular momentum " << v(P.angularMomentum[c]) << " kg m^2/s. The time step is " << mDt
      << " s";
    if (rayleigh > 0 && std::isfinite(rayleigh)) s << " (" << mDt / rayleigh << " x the Rayleigh step)";
    s << "; a step too large for the stiffest contact, or a material or particle value far out of "
         "range (stiffness, density, radius, gravity), blows a run up like this";
    throw NumericalFailure(s.str());
}

void GranularWorld::Rebuild()
{
    ParticleStore& P = mParticles;
    RequireFiniteState(true);
    if (mSettings.domain.AnyPeriodic())
    {
        for (std::size_t c = 0; c < P.ClumpCount(); ++c)
            P.position[c] = mSettings.domain.Wrap(P.position[c]);
        P.UpdateSpherePositions();
    }
    const Real margin = mRange + mSkin;
    std::vector<std::uint64_t> keys;
    mGrid.BuildPairs(P.spherePosition, P.sphereRadius, P.sphereOwner, mSettings.domain, margin, keys);
    mPairs.Rebuild(keys);

    // Wall candidates: per-thread contiguous sphere blocks joined in order keep the list sorted. A
    // sphere gets as many slots with a wall as it has distinct contacts there, and never fewer than
    // the slots that carried force so far (a slot's history follows its contact direction).
    const std::size_t ns = P.SphereCount();
    std::vector<std::vector<std::uint64_t>> blocks(omp_get_max_threads());
    const ContactList& old = mWallContacts;
#pragma omp parallel if (ns >= kParallelMin)
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        WallContactGeometry g[kMaxWallSlots];
        for (std::size_t s = ns * t / nt; s < ns * (t + 1) / nt; ++s)
            for (std::size_t w = 0; w < mWalls.size(); ++w)
            {
                int slots = mWalls[w]->removed
                                ? 0
                                : std::min(mWalls[w]->Query(P.spherePosition[s], P.sphereRadius[s], margin, g,
                                                            kMaxWallSlots),
                                           kMaxWallSlots);
                const std::uint64_t first = WallKey(std::uint32_t(s), std::uint32_t(w), 0);
                for (auto it = std::lower_bound(old.key.begin(), old.key.end(), first);
                     it != old.key.end() && (*it >> 8) == (first >> 8); ++it)
                    if (old.touching[std::size_t(it - old.key.begin())])
                        slots = std::max(slots, int(KeySlot(*it)) + 1);
                for (int q = 0; q < slots; ++q)
                    blocks[t].push_back(WallKey(std::uint32_t(s), std::uint32_t(w), std::uint32_t(q)));
            }
    }
    keys.clear();
    for (const auto& b : blocks)
        keys.insert(keys.end(), b.begin(), b.end());
    mWallContacts.Rebuild(keys);
    for (auto& w : mWalls)
        w->ResetMotion();
    mWallOverflow = false;
    BuildIndex();
    mReference = P.spherePosition;
    mStepsSinceRebuild = 0;
    mForceRebuild = false;
    // The new lists start with zero results: frozen pairs are evaluated once more (to the same
    // forces: nothing of them moved) so frozen clumps keep their net forces.
    mFullEvaluation = true;
    ++mRebuilds;
}

void GranularWorld::BuildIndex()
{
    const ParticleStore& P = mParticles;
    const std::size_t ns = P.SphereCount();
    mWallGroupStart.clear();
    for (std::size_t k = 0; k < mWallContacts.Size(); ++k)
        if (k == 0 || (mWallContacts.key[k] >> 8) != (mWallContacts.key[k - 1] >> 8))
            mWallGroupStart.push_back(std::uint32_t(k));
    mWallGroupStart.push_back(std::uint32_t(mWallContacts.Size()));

    // Reduction index: per sphere, where its side-i contacts start in the sorted lists; per clump,
    // the contacts where it is side j, in contact order.
    const std::size_t nc = P.ClumpCount();
    auto firstBySphere = [ns](const std::vector<std::uint64_t>& sorted, std::vector<std::uint32_t>& start)
    {
        start.assign(ns + 1, 0);
        for (std::uint64_t key : sorted)
            ++start[KeyFirst(key) + 1];
        for (std::size_t s = 0; s < ns; ++s)
            start[s + 1] += start[s];
    };
    firstBySphere(mPairs.key, mSpherePairStart);
    firstBySphere(mWallContacts.key, mSphereWallStart);
    mSideJStart.assign(nc + 1, 0);
    for (std::uint64_t key : mPairs.key)
        ++mSideJStart[P.sphereOwner[KeySecond(key)] + 1];
    for (std::size_t c = 0; c < nc; ++c)
        mSideJStart[c + 1] += mSideJStart[c];
    // Pair k's j-share is stored at its place in side-j order, so Reduce reads the shares of each
    // clump in one sequential run; PairForces fetches the scattered line for writing ahead of time.
    mPairSlot.resize(mPairs.Size());
    {
        std::vector<std::uint32_t> fill(mSideJStart.begin(), mSideJStart.end() - 1);
        for (std::size_t k = 0; k < mPairs.Size(); ++k)
            mPairSlot[k] = fill[P.sphereOwner[KeySecond(mPairs.key[k])]]++;
    }

    // Pair chunks of whole spheres, so each chunk sums its spheres' side-i contacts alone. They
    // depend on the list only, never on the thread count.
    mChunkSphere.assign(1, 0);
    for (std::size_t s = 0; s < ns; ++s)
        if (mSpherePairStart[s + 1] - mSpherePairStart[mChunkSphere.back()] >= kChunk)
            mChunkSphere.push_back(std::uint32_t(s + 1));
    if (mChunkSphere.back() != ns) mChunkSphere.push_back(std::uint32_t(ns));
    mSphereSum.resize(ns);
    // Every pair's result starts at zero (the invariant PairForces keeps for pairs out of touch).
    mPairResult.assign(mPairs.Size(), PairResult());
}

GranularWorld::Checkpoint GranularWorld::SaveCheckpoint()
{
    if (mDirty) Prepare();
    const ParticleStore& P = mParticles;
    Checkpoint c;
    c.position = P.position;
    c.orientation = P.orientation;
    c.velocity = P.velocity;
    c.angularMomentum = P.angularMomentum;
    c.angularVelocity = P.angularVelocity;
    c.contactVelocity = P.contactVelocity;
    c.contactAngularVelocity = P.contactAngularVelocity;
    c.force = P.force;
    c.torque = P.torque;
    c.rollingMoment = P.rollingMoment;
    c.externalForce = P.externalForce;
    c.reference = mReference;
    for (const auto& w : mWalls)
    {
        c.wallMotion.push_back(w->Motion());
        c.wallRemoved.push_back(w->removed ? 1 : 0);
    }
    c.forceRebuild = mForceRebuild;
    c.pairs = mPairs;
    c.walls = mWallContacts;
    c.time = mTime;
    c.step = mStep;
    c.rebuilds = mRebuilds;
    c.stepsSinceRebuild = mStepsSinceRebuild;
    c.wallOverflow = mWallOverflow;
    c.active = mActive.Save();
    c.maxSpeed = mMaxSpeed;
    c.energyStart = mEnergyStart;
    c.energyScale = mEnergyScale;
    return c;
}

void GranularWorld::RestoreCheckpoint(const Checkpoint& c)
{
    ParticleStore& P = mParticles;
    const std::size_t n = P.ClumpCount();
    Require(c.position.size() == n && c.orientation.size() == n && c.velocity.size() == n &&
                c.angularMomentum.size() == n && c.force.size() == n &&
                c.reference.size() == P.SphereCount() && c.wallMotion.size() == mWalls.size(),
            "checkpoint: it holds ", c.position.size(), " clumps and ", c.wallMotion.size(),
            " walls, this world ", n, " and ", mWalls.size(), " (built from another scene?)");
    Require(c.pairs.historySize == mPairs.historySize, "checkpoint: contact history size ",
            c.pairs.historySize, " differs from the contact model's ", mPairs.historySize);
    SetupRange();
    P.position = c.position;
    P.orientation = c.orientation;
    P.velocity = c.velocity;
    P.angularMomentum = c.angularMomentum;
    P.angularVelocity = c.angularVelocity;
    P.contactVelocity = c.contactVelocity;
    P.contactAngularVelocity = c.contactAngularVelocity;
    P.force = c.force;
    P.torque = c.torque;
    P.rollingMoment = c.rollingMoment;
    P.externalForce = c.externalForce;
    P.UpdateSpherePositions();
    mReference = c.reference;
    for (std::size_t k = 0; k < mWalls.size(); ++k)
    {
        mWalls[k]->RestoreMotion(c.wallMotion[k]);
        mWalls[k]->removed = k < c.wallRemoved.size() && c.wallRemoved[k] != 0;
    }
    mForceRebuild = c.forceRebuild;
    mPairs = c.pairs;
    mWallContacts = c.walls;
    mTime = c.time;
    mStep = c.step;
    mRebuilds = c.rebuilds;
    mStepsSinceRebuild = c.stepsSinceRebuild;
    mWallOverflow = c.wallOverflow;
    mActive.Configure(mSettings.activeRegion, mDt);
    mActive.Restore(c.active, P);
    BuildIndex();
    // The watches go on from the run's own references; a checkpoint without them sets them from
    // the state resumed.
    SetSpeedBound();
    if (c.maxSpeed >= 0)
    {
        if (mSettings.maxSpeed < 0) mMaxSpeed = c.maxSpeed;
        mEnergyStart = c.energyStart;
        mEnergyScale = c.energyScale;
    }
    mDirty = false;
    // A resumed state is held to the run's own bounds: finite, no particle beyond the speed bound,
    // no overlap beyond solver.max_overlap, no energy the run could not have had.
    RequireFiniteState();
}

bool GranularWorld::NeedRebuild(Real worstDisplacement2) const
{
    if (mForceRebuild) return true;
    if (mSettings.rebuildEvery > 0 && mStepsSinceRebuild >= mSettings.rebuildEvery) return true;
    const Real half = 0.5 * mSkin;
    if (worstDisplacement2 > half * half) return true; // two spheres closing by up to a skin
    // A moving wall (a wheel) and a sphere closing on each other: the wall's largest surface motion
    // since the rebuild plus the sphere's must stay within the skin, or a contact can be missed.
    Real wall = 0;
    for (const auto& w : mWalls)
        wall = std::max(wall, w->Motion());
    return wall > 0 && std::sqrt(worstDisplacement2) + wall > mSkin;
}

namespace
{
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point& t)
{
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
}
} // namespace

void GranularWorld::ComputeForces()
{
    auto t = Clock::now();
    ComputePairForces();
    mTimes.pairs += Since(t);
    ComputeWallForces();
    mTimes.walls += Since(t);
    Reduce();
    mTimes.reduce += Since(t);
    mFullEvaluation = false;
}

namespace
{
// Chunk-local inputs of one model call, plus the arms the engine needs afterwards.
struct Chunk
{
    Real overlap[kChunk], Rs[kChunk], ms[kChunk], roll[kChunk], leverI[kChunk], leverJ[kChunk];
    Vec3 normal[kChunk], vrel[kChunk], vspring[kChunk], force[kChunk];
    std::uint32_t pair[kChunk];

    void SetFar(std::size_t q)
    {
        overlap[q] = kFar;
        normal[q] = Vec3::UnitZ();
        vrel[q].setZero();
        vspring[q].setZero();
        Rs[q] = ms[q] = 1;
        pair[q] = 0;
    }
    ContactBatch Batch(std::size_t count, Real dt, const PairCoeffs* pairs)
    {
        ContactBatch b;
        b.count = count;
        b.dt = dt;
        b.overlap = overlap;
        b.normal = normal;
        b.relativeVelocity = vrel;
        b.springVelocity = vspring;
        b.Rstar = Rs;
        b.mstar = ms;
        b.pair = pair;
        b.pairs = pairs;
        b.force = force;
        b.rollingLoad = roll;
        return b;
    }
};
} // namespace

void GranularWorld::ComputePairForces()
{
    // The history length is a compile-time constant for the common models, so its copies unroll.
    switch (mModel->HistorySize())
    {
    case 3:
        return PairForces<3>();
    case 4:
        return PairForces<4>();
    default:
        return PairForces<0>();
    }
}

template <int kHistory> void GranularWorld::PairForces()
{
    const std::vector<SphereKinematics>& K = mParticles.sphereKinematics;
    const std::size_t n = mPairs.Size();
    const std::size_t H = kHistory > 0 ? std::size_t(kHistory) : std::size_t(mModel->HistorySize());
    const std::size_t chunks = mChunkSphere.empty() ? 0 : mChunkSphere.size() - 1;
    const std::size_t nmat = mMaterials.Count();
    const Real far = mRange;
    const bool periodic = mSettings.domain.AnyPeriodic();
    const Domain::Image image = mSettings.domain.MakeImage();
    // Active region: a pair of two frozen spheres is skipped (both still: its force, history and
    // shares stay as they were); a touching pair of a frozen and a moving sphere wakes the frozen.
    const std::uint8_t* frozen = mFullEvaluation ? nullptr : mActive.SphereFrozen();
    const Real wake2 = mActive.Settings().restSpeed * mActive.Settings().restSpeed;
#pragma omp parallel if (chunks > 1)
    {
        Chunk ch;
        std::uint32_t index[kChunk];
        std::uint8_t side[kChunk]; // 1: sphere i frozen, 2: j frozen, 0: neither
        Real history[kChunk * kMaxHistory];
        std::uint8_t touching[kChunk];
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < chunks; ++c)
        {
            const std::uint32_t sphere0 = mChunkSphere[c], sphere1 = mChunkSphere[c + 1];
            for (std::uint32_t sp = sphere0; sp < sphere1; ++sp)
                mSphereSum[sp] = SideSum();
            const std::size_t chunkEnd = mSpherePairStart[sphere1];
            // A chunk holds about kChunk pairs (more when one sphere has many): model calls take at
            // most kChunk at a time, and each sphere's sum runs on across them in contact order.
            for (std::size_t b = mSpherePairStart[sphere0]; b < chunkEnd; b += kChunk)
            {
                const std::size_t e = std::min(chunkEnd, b + kChunk);
                // Listed pairs out of range are settled here (no force, history released) so the
                // model only sees pairs that can interact, packed densely.
                std::size_t m = 0;
                for (std::size_t k = b; k < e; ++k)
                {
                    // Partner records are scattered: ask for them a few pairs ahead, both cache
                    // lines of the 128-byte record (the second holds v and w).
                    if (k + kPrefetch < n) PrefetchRecord(&K[KeySecond(mPairs.key[k + kPrefetch])]);
                    std::uint8_t sides = 0;
                    if (frozen)
                    {
                        sides = std::uint8_t(frozen[KeyFirst(mPairs.key[k])] |
                                             (frozen[KeySecond(mPairs.key[k])] << 1));
                        if (sides == 3)
                        {
                            // Its force stands as it was; i's net force (the wake rule's) includes it.
                            mSphereSum[KeyFirst(mPairs.key[k])].force += mPairResult[mPairSlot[k]].force;
                            continue;
                        }
                    }
                    const SphereKinematics& A = K[KeyFirst(mPairs.key[k])];
                    const SphereKinematics& B = K[KeySecond(mPairs.key[k])];
                    Vec3 d = A.x - B.x;
                    if (periodic) d = image(d);
                    const Real reach = A.r + B.r, d2 = d.squaredNorm();
                    if (d2 >= (reach + far) * (reach + far) || d2 == 0)
                    {
                        // Most such pairs were out of touch last step too: their result is already
                        // zero (a pair out of touch always holds a zero result), so only a contact
                        // that just ended is written. Reading before writing spares clean lines.
                        Real* hist = mPairs.history.data() + k * H;
                        for (std::size_t h = 0; h < H; ++h)
                            if (hist[h] != 0) hist[h] = 0.0;
                        if (mPairs.touching[k])
                        {
                            mPairs.touching[k] = 0;
                            mPairResult[mPairSlot[k]] = PairResult();
                        }
                        continue;
                    }
                    const Real dist = std::sqrt(d2);
                    const Vec3 nrm = d * (1.0 / dist); // one division, not three
                    const Real delta = reach - dist;
                    // Contact point halfway through the overlap, at levers li, lj along the normal
                    // from the sphere centres. With sphere-centre velocities, v_rel = v_i - v_j
                    // - (li w_i + lj w_j) x n: one cross product.
                    const Real li = A.r - 0.5 * delta, lj = B.r - 0.5 * delta;
                    ch.leverI[m] = li;
                    ch.leverJ[m] = lj;
                    ch.vrel[m] = (A.v - B.v) - (li * A.w + lj * B.w).cross(nrm);
                    ch.vspring[m] = (A.vm - B.vm) - (li * A.wm + lj * B.wm).cross(nrm);
                    ch.overlap[m] = delta;
                    ch.normal[m] = nrm;
                    ch.Rs[m] = A.r * B.r / reach;
                    ch.ms[m] = 1.0 / (A.invMass + B.invMass);
                    ch.pair[m] = std::uint32_t(A.material * nmat + B.material);
                    const Real* from = mPairs.history.data() + k * H;
                    for (std::size_t h = 0; h < H; ++h)
                        history[m * H + h] = from[h];
                    // Its j-share is written after the model call, to a scattered place: fetch
                    // that line for writing now, so the store does not wait for it then.
                    PrefetchRecord<1>(&mPairResult[mPairSlot[k]]);
                    side[m] = sides;
                    index[m++] = std::uint32_t(k);
                }
                ContactBatch batch = ch.Batch(m, mSpringDt, mMaterials.AllPairs().data());
                batch.history = history;
                batch.touching = touching;
                mModel->Compute(batch);
                // Scatter back while the batch is in cache: j's share per pair, i's share summed
                // into its sphere (the list is sorted by i, so the sum runs in contact order).
                for (std::size_t q = 0; q < m; ++q)
                {
                    const std::size_t k = index[q];
                    Real* to = mPairs.history.data() + k * H;
                    for (std::size_t h = 0; h < H; ++h)
                        to[h] = history[q * H + h];
                    mPairs.touching[k] = touching[q];
                    PairResult& r = mPairResult[mPairSlot[k]];
                    if (!touching[q])
                    {
                        r = PairResult();
                        continue;
                    }
                    const Vec3& f = ch.force[q];
                    const std::uint32_t i = KeyFirst(mPairs.key[k]);
                    const SphereKinematics& A = K[i];
                    const SphereKinematics& B = K[KeySecond(mPairs.key[k])];
                    if (side[q] != 0 && ch.vrel[q].squaredNorm() > wake2)
                        mActive.MarkWake(side[q] == 1 ? A.owner : B.owner);
                    // Torque about each COM: (a - l n) x F on i and (a + l n) x (-F) on j, a the
                    // sphere's offset from its COM (zero for lone spheres).
                    const Vec3 nxf = ch.normal[q].cross(f);
                    Vec3 torqueI = -ch.leverI[q] * nxf;
                    r.force = f;
                    r.torqueJ = -ch.leverJ[q] * nxf;
                    if (!A.centred) torqueI += A.arm.cross(f);
                    if (!B.centred) r.torqueJ -= B.arm.cross(f);
                    Real rollI = 0;
                    if (ch.roll[q] == 0) // mu_r = 0 for most materials: skip the roots
                        r.rollJ = 0;
                    else
                    {
                        rollI = ch.roll[q] * (A.arm - ch.leverI[q] * ch.normal[q]).norm();
                        r.rollJ = ch.roll[q] * (B.arm + ch.leverJ[q] * ch.normal[q]).norm();
                    }
                    SideSum& sum = mSphereSum[i];
                    sum.force += f;
                    sum.torque += torqueI;
                    sum.roll += rollI;
                }
            }
        }
    }
}

void GranularWorld::UpdateWallGeometry()
{
    const std::vector<SphereKinematics>& K = mParticles.sphereKinematics;
    ContactList& C = mWallContacts;
    const std::size_t groups = mWallGroupStart.empty() ? 0 : mWallGroupStart.size() - 1;
    const std::uint8_t* frozen = mFullEvaluation ? nullptr : mActive.SphereFrozen();
    bool overflow = false;
    // One (sphere, wall) group at a time: ask the wall for its contacts, then give each slot the
    // contact whose direction continues the slot's last one (so history follows a contact sliding
    // onto a neighbouring triangle), and new contacts to free slots.
#pragma omp parallel reduction(|| : overflow) if (groups >= kParallelMin)
    {
        // One buffer per thread: a query fills its first n entries and only those are read, so
        // constructing (zeroing) 8 of them per group, 40 % of this function's own time, bought nothing.
        WallContactGeometry found[kMaxWallSlots];
#pragma omp for schedule(static)
        for (std::size_t g = 0; g < groups; ++g)
        {
            const std::uint32_t k0 = mWallGroupStart[g], k1 = mWallGroupStart[g + 1];
            if (frozen && frozen[KeyFirst(C.key[k0])]) continue; // still: its contacts stay as they are
            const SphereKinematics& A = K[KeyFirst(C.key[k0])];
            const Wall& wall = *mWalls[KeyWall(C.key[k0])];
            const int n = wall.removed
                              ? 0
                              : std::min(wall.Query(A.x, A.r, mRange, found, kMaxWallSlots), kMaxWallSlots);
            bool taken[kMaxWallSlots] = {};
            int assigned[kMaxWallSlots];
            for (std::uint32_t k = k0; k < k1; ++k)
            {
                int best = -1;
                Real bestDot = 0.5; // at most 60 degrees between steps
                if (C.touching[k])
                    for (int j = 0; j < n; ++j)
                        if (!taken[j] && found[j].normal.dot(C.geometry[k].normal) > bestDot)
                        {
                            best = j;
                            bestDot = found[j].normal.dot(C.geometry[k].normal);
                        }
                if (best >= 0) taken[best] = true;
                assigned[k - k0] = best;
            }
            for (int j = 0; j < n; ++j)
            {
                if (taken[j]) continue;
                std::uint32_t k = k0;
                while (k < k1 && (assigned[k - k0] >= 0 || C.touching[k]))
                    ++k;
                if (k == k1)
                {
                    // More contacts than slots: the next step rebuilds with more, up to the cap (a
                    // group already at the cap drops its farthest contacts instead of rebuilding).
                    overflow = overflow || (k1 - k0) < std::uint32_t(kMaxWallSlots);
                    continue;
                }
                assigned[k - k0] = j;
                taken[j] = true;
            }
            for (std::uint32_t k = k0; k < k1; ++k)
            {
                C.present[k] = assigned[k - k0] >= 0;
                if (C.present[k]) C.geometry[k] = found[assigned[k - k0]];
            }
        }
    }
    mWallOverflow = mWallOverflow || overflow;
}

void GranularWorld::ComputeWallForces()
{
    UpdateWallGeometry();
    const std::vector<SphereKinematics>& K = mParticles.sphereKinematics;
    const ParticleStore& P = mParticles;
    const std::size_t n = mWallContacts.Size();
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    const std::size_t nmat = mMaterials.Count();
    const std::uint8_t* frozen = mFullEvaluation ? nullptr : mActive.SphereFrozen();
    const std::size_t H = std::size_t(mWallContacts.historySize);
#pragma omp parallel if (chunks > 1)
    {
        Chunk ch;
        // A frozen sphere's wall contacts are still: the model call must leave them as they are.
        bool still[kChunk];
        Real kept[kChunk * kMaxHistory];
        std::uint8_t keptTouching[kChunk];
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < chunks; ++c)
        {
            const std::size_t b = c * kChunk, e = std::min(n, b + kChunk);
            std::size_t stillCount = 0;
            for (std::size_t k = b; k < e; ++k)
            {
                const std::size_t q = k - b;
                const SphereKinematics& A = K[KeyFirst(mWallContacts.key[k])];
                const Wall& wall = *mWalls[KeyWall(mWallContacts.key[k])];
                still[q] = frozen && frozen[KeyFirst(mWallContacts.key[k])];
                if (still[q])
                {
                    ch.SetFar(q);
                    const Real* h = mWallContacts.history.data() + k * H;
                    std::copy(h, h + H, kept + q * H);
                    keptTouching[q] = mWallContacts.touching[k];
                    ++stillCount;
                    continue;
                }
                if (!mWallContacts.present[k])
                {
                    ch.SetFar(q);
                    continue;
                }
                const WallContactGeometry& g = mWallContacts.geometry[k];
                const Real li = A.r - 0.5 * g.overlap;
                ch.leverI[q] = li;
                mWallContacts.point[k] = A.x - li * g.normal;
                ch.vrel[q] = A.v - (li * A.w).cross(g.normal) - g.velocity;
                ch.vspring[q] = A.vm - (li * A.wm).cross(g.normal) - g.velocity;
                ch.overlap[q] = g.overlap;
                ch.normal[q] = g.normal;
                ch.Rs[q] = A.r; // a flat wall has infinite radius: R* = r
                ch.ms[q] = P.mass[A.owner];
                ch.pair[q] = std::uint32_t(A.material * nmat + wall.material);
            }
            if (stillCount == e - b) continue;
            ContactBatch batch = ch.Batch(e - b, mSpringDt, mMaterials.AllPairs().data());
            batch.history = mWallContacts.history.data() + b * H;
            batch.touching = mWallContacts.touching.data() + b;
            mModel->Compute(batch);
            for (std::size_t k = b; k < e; ++k)
            {
                const std::size_t q = k - b;
                if (still[q])
                {
                    std::copy(kept + q * H, kept + (q + 1) * H, mWallContacts.history.data() + k * H);
                    mWallContacts.touching[k] = keptTouching[q];
                    continue;
                }
                ContactList::Result& r = mWallContacts.result[k];
                if (!mWallContacts.touching[k])
                {
                    r = ContactList::Result();
                    continue;
                }
                const SphereKinematics& A = K[KeyFirst(mWallContacts.key[k])];
                const Vec3 arm = A.arm - ch.leverI[q] * ch.normal[q];
                r.force = ch.force[q];
                r.torqueI = arm.cross(ch.force[q]);
                r.rollI = ch.roll[q] != 0 ? ch.roll[q] * arm.norm() : 0.0;
            }
        }
    }
}

void GranularWorld::Reduce()
{
    ParticleStore& P = mParticles;
    const std::size_t nc = P.ClumpCount();
    // Each clump sums its own contacts in a fixed order: first its spheres' side-i sums (made in
    // contact order by PairForces), then the contacts where it is side j, then its wall contacts.
    // No atomics: the same bits for any thread count. Non-touching contacts hold zeros.
    // A frozen clump's force is its net force (the wake rule's); its torque misses the side-i
    // torques of its pairs with frozen ones (not integrated, it needs none).
#pragma omp parallel for schedule(static) if (nc >= kParallelMin)
    for (std::size_t c = 0; c < nc; ++c)
    {
        const std::uint32_t s0 = P.firstSphere[c], s1 = s0 + P.sphereCount[c];
        // A lone sphere starts from its side-i sum itself: the same additions, in the same order,
        // as summing its contacts here.
        Vec3 F = mSphereSum[s0].force, T = mSphereSum[s0].torque;
        Real M = mSphereSum[s0].roll;
        for (std::uint32_t s = s0 + 1; s < s1; ++s)
        {
            F += mSphereSum[s].force;
            T += mSphereSum[s].torque;
            M += mSphereSum[s].roll;
        }
        for (std::uint32_t e = mSideJStart[c]; e < mSideJStart[c + 1]; ++e)
        {
            const PairResult& r = mPairResult[e];
            F -= r.force;
            T += r.torqueJ;
            M += r.rollJ;
        }
        for (std::uint32_t k = mSphereWallStart[s0]; k < mSphereWallStart[s1]; ++k)
        {
            const ContactList::Result& r = mWallContacts.result[k];
            F += r.force;
            T += r.torqueI;
            M += r.rollI;
        }
        P.force[c] = F;
        P.torque[c] = T;
        P.rollingMoment[c] = M;
    }
}

void GranularWorld::Step(std::size_t steps)
{
    if (mDirty) Prepare();
    mSpringDt = mDt;
    const Real h = 0.5 * mDt;
    for (std::size_t s = 0; s < steps; ++s)
    {
        auto t = Clock::now();
        const Real worst =
            BeginStep(mParticles, mSettings.gravity, h, mDt, mReference, mActive.ClumpFrozen());
        mTimes.integrate += Since(t);
        ++mStepsSinceRebuild;
        if (NeedRebuild(worst))
        {
            Rebuild();
            mTimes.rebuild += Since(t);
        }
        // Woken here, a clump's pairs with still frozen ones are evaluated in this step's forces.
        mActive.Wake(mParticles, mWalls, mSettings.domain);
        ComputeForces();
        t = Clock::now();
        EndStep(mParticles, mSettings.gravity, h, mActive.ClumpFrozen());
        mActive.Freeze(mParticles, mWalls, mSettings.domain, mSettings.gravity);
        mTimes.integrate += Since(t);
        mTime += mDt;
        ++mStep;
    }
}

Real GranularWorld::KineticEnergy() const
{
    const ParticleStore& P = mParticles;
    return DeterministicSum(P.ClumpCount(),
                            [&](std::size_t c)
                            {
                                return 0.5 * P.mass[c] * P.velocity[c].squaredNorm() +
                                       0.5 * P.angularVelocity[c].dot(P.angularMomentum[c]);
                            });
}

Vec3 GranularWorld::Momentum() const
{
    Vec3 p = Vec3::Zero();
    for (std::size_t c = 0; c < mParticles.ClumpCount(); ++c)
        p += mParticles.mass[c] * mParticles.velocity[c];
    return p;
}

Vec3 GranularWorld::WallForce(std::size_t w) const
{
    Vec3 f = Vec3::Zero();
    for (std::size_t k = 0; k < mWallContacts.Size(); ++k)
        if (KeyWall(mWallContacts.key[k]) == w) f -= mWallContacts.result[k].force;
    return f;
}

void GranularWorld::WallWrench(std::size_t w, const Vec3& about, Vec3& force, Vec3& torque) const
{
    force.setZero();
    torque.setZero();
    // Contact order is fixed, so the sum is the same for any thread count.
    for (std::size_t k = 0; k < mWallContacts.Size(); ++k)
        if (KeyWall(mWallContacts.key[k]) == w && mWallContacts.touching[k])
        {
            const Vec3 f = -mWallContacts.result[k].force;
            force += f;
            torque += (mWallContacts.point[k] - about).cross(f);
        }
}

std::uint64_t GranularWorld::StateHash() const
{
    Hasher h;
    h.AddVector(mParticles.position);
    h.AddVector(mParticles.orientation);
    h.AddVector(mParticles.velocity);
    h.AddVector(mParticles.angularMomentum);
    return h.Value();
}

} // namespace grit
