#include "granular/World.h"

#include "core/Error.h"
#include "core/Hash.h"
#include "core/Parallel.h"
#include "granular/Integrator.h"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace grit
{

namespace
{
constexpr std::size_t kChunk = 256; // contacts per model call
constexpr Real kFar = -1e300;       // overlap reported for pairs far out of range
} // namespace

GranularWorld::GranularWorld(const WorldSettings& settings) : mSettings(settings)
{
    Require(settings.gravity.allFinite(), "world: gravity must be three finite numbers (m/s^2)");
    Require(std::isfinite(settings.skin) && settings.skin >= 0, "world: skin must be a non-negative number (m)");
    for (int k = 0; k < 3; ++k)
        if (settings.domain.periodic[k])
            Require(settings.domain.Length(k) > 0, "world: periodic axis ", k, " needs hi > lo");
}

TemplateId GranularWorld::AddTemplate(const ClumpTemplate& t)
{
    mTemplates.push_back(t);
    return TemplateId(mTemplates.size() - 1);
}

std::uint32_t GranularWorld::AddClump(TemplateId tpl, const Vec3& x, const Quat& q, Real scale, MaterialId mat,
                                      const Vec3& v, const Vec3& w)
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

void GranularWorld::SetContactModel(std::unique_ptr<ContactModel> model)
{
    Require(model != nullptr, "world: contact model is null");
    mModel = std::move(model);
    mPairs = ContactList();
    mWallContacts = ContactList();
    mPairs.historySize = mWallContacts.historySize = mModel->HistorySize();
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

void GranularWorld::Prepare()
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
        if (!used[a])
            continue;
        for (MaterialId b = 0; b < mMaterials.Count(); ++b)
        {
            bool needed = used[b] != 0;
            for (const auto& w : mWalls)
                needed |= w->material == b;
            if (!needed)
                continue;
            mRange = std::max(mRange, mModel->InteractionRange(mMaterials.Pair(a, b), rmax));
        }
    }
    mSkin = mSettings.skin > 0 ? mSettings.skin : (rmin < 1e300 ? 0.25 * rmin : 0.0);
    mParticles.UpdateSpherePositions();
    UpdateAngularVelocities(mParticles);
    Rebuild();
    mParticles.contactVelocity = mParticles.velocity;
    mParticles.contactAngularVelocity = mParticles.angularVelocity;
    ComputeForces();
    mDirty = false;
}

void GranularWorld::Rebuild()
{
    ParticleStore& P = mParticles;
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

    // Wall candidates: per-thread contiguous sphere blocks joined in order keep the list sorted.
    const std::size_t ns = P.SphereCount();
    std::vector<std::vector<std::uint64_t>> blocks(omp_get_max_threads());
#pragma omp parallel if (ns >= kParallelMin)
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        WallContactGeometry g;
        for (std::size_t s = ns * t / nt; s < ns * (t + 1) / nt; ++s)
            for (std::size_t w = 0; w < mWalls.size(); ++w)
                if (mWalls[w]->Query(P.spherePosition[s], P.sphereRadius[s], margin, g))
                    blocks[t].push_back(PairKey(std::uint32_t(s), std::uint32_t(w)));
    }
    keys.clear();
    for (const auto& b : blocks)
        keys.insert(keys.end(), b.begin(), b.end());
    mWallContacts.Rebuild(keys);

    // Per-clump entry lists in contact order, for the fixed-order reduction.
    const std::size_t nc = P.ClumpCount();
    auto buildCsr = [nc](std::size_t count, auto ownerOf, int sides, std::vector<std::uint32_t>& start,
                         std::vector<std::uint32_t>& entries) {
        start.assign(nc + 1, 0);
        for (std::size_t k = 0; k < count; ++k)
            for (int s = 0; s < sides; ++s)
                ++start[ownerOf(k, s) + 1];
        for (std::size_t c = 0; c < nc; ++c)
            start[c + 1] += start[c];
        entries.resize(start[nc]);
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < count; ++k)
            for (int s = 0; s < sides; ++s)
                entries[fill[ownerOf(k, s)]++] = std::uint32_t(sides == 2 ? (k << 1 | s) : k);
    };
    buildCsr(
        mPairs.Size(),
        [&](std::size_t k, int s) {
            return P.sphereOwner[s ? KeySecond(mPairs.key[k]) : KeyFirst(mPairs.key[k])];
        },
        2, mPairStart, mPairEntries);
    buildCsr(
        mWallContacts.Size(), [&](std::size_t k, int) { return P.sphereOwner[KeyFirst(mWallContacts.key[k])]; }, 1,
        mWallStart, mWallEntries);

    mReference = P.spherePosition;
    mStepsSinceRebuild = 0;
    ++mRebuilds;
}

bool GranularWorld::NeedRebuild() const
{
    if (mSettings.rebuildEvery > 0 && mStepsSinceRebuild >= mSettings.rebuildEvery)
        return true;
    const auto& x = mParticles.spherePosition;
    const std::size_t n = x.size();
    Real worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (n >= kParallelMin)
    for (std::size_t s = 0; s < n; ++s)
        worst = std::max(worst, (x[s] - mReference[s]).squaredNorm());
    const Real half = 0.5 * mSkin;
    return worst > half * half;
}

void GranularWorld::ComputeForces()
{
    ComputePairForces();
    ComputeWallForces();
    Reduce();
}

void GranularWorld::ComputePairForces()
{
    const ParticleStore& P = mParticles;
    const std::size_t n = mPairs.Size(), H = std::size_t(mModel->HistorySize());
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    const std::size_t nmat = mMaterials.Count();
    const Real far = mRange;
    const bool periodic = mSettings.domain.AnyPeriodic();
#pragma omp parallel if (chunks > 1)
    {
        Real overlap[kChunk], Rs[kChunk], ms[kChunk];
        Vec3 normal[kChunk], vrel[kChunk];
        std::uint32_t pair[kChunk];
#pragma omp for schedule(static)
        for (std::size_t ch = 0; ch < chunks; ++ch)
        {
            const std::size_t b = ch * kChunk, e = std::min(n, b + kChunk);
            for (std::size_t k = b; k < e; ++k)
            {
                const std::size_t q = k - b;
                const std::uint32_t i = KeyFirst(mPairs.key[k]), j = KeySecond(mPairs.key[k]);
                const Vec3 d = periodic ? mSettings.domain.MinImage(P.spherePosition[i] - P.spherePosition[j])
                                        : Vec3(P.spherePosition[i] - P.spherePosition[j]);
                const Real ri = P.sphereRadius[i], rj = P.sphereRadius[j];
                const Real reach = ri + rj, d2 = d.squaredNorm();
                // Most listed pairs are inside the skin but not touching: leave before loading more.
                if (d2 >= (reach + far) * (reach + far) || d2 == 0)
                {
                    overlap[q] = kFar;
                    normal[q] = Vec3::UnitZ();
                    vrel[q].setZero();
                    Rs[q] = ms[q] = 1;
                    pair[q] = 0;
                    continue;
                }
                const std::uint32_t ci = P.sphereOwner[i], cj = P.sphereOwner[j];
                pair[q] = std::uint32_t(P.material[ci] * nmat + P.material[cj]);
                const Real dist = std::sqrt(d2);
                const Vec3 nrm = d / dist;
                const Real delta = reach - dist;
                // Contact point halfway through the overlap; arms from each clump's COM.
                const Vec3 armI = (P.spherePosition[i] - P.position[ci]) - nrm * (ri - 0.5 * delta);
                const Vec3 armJ = (P.spherePosition[j] - P.position[cj]) + nrm * (rj - 0.5 * delta);
                mPairs.armI[k] = armI;
                mPairs.armJ[k] = armJ;
                vrel[q] = (P.contactVelocity[ci] + P.contactAngularVelocity[ci].cross(armI)) -
                          (P.contactVelocity[cj] + P.contactAngularVelocity[cj].cross(armJ));
                overlap[q] = delta;
                normal[q] = nrm;
                Rs[q] = ri * rj / reach;
                ms[q] = 1.0 / (P.invMass[ci] + P.invMass[cj]);
            }
            ContactBatch batch;
            batch.count = e - b;
            batch.dt = mDt;
            batch.overlap = overlap;
            batch.normal = normal;
            batch.relativeVelocity = vrel;
            batch.Rstar = Rs;
            batch.mstar = ms;
            batch.pair = pair;
            batch.pairs = mMaterials.AllPairs().data();
            batch.history = mPairs.history.data() + b * H;
            batch.force = mPairs.force.data() + b;
            batch.rollingLoad = mPairs.rollingLoad.data() + b;
            batch.touching = mPairs.touching.data() + b;
            mModel->Compute(batch);
        }
    }
}

void GranularWorld::ComputeWallForces()
{
    const ParticleStore& P = mParticles;
    const std::size_t n = mWallContacts.Size(), H = std::size_t(mModel->HistorySize());
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    const std::size_t nmat = mMaterials.Count();
#pragma omp parallel if (chunks > 1)
    {
        Real overlap[kChunk], Rs[kChunk], ms[kChunk];
        Vec3 normal[kChunk], vrel[kChunk];
        std::uint32_t pair[kChunk];
        WallContactGeometry g;
#pragma omp for schedule(static)
        for (std::size_t ch = 0; ch < chunks; ++ch)
        {
            const std::size_t b = ch * kChunk, e = std::min(n, b + kChunk);
            for (std::size_t k = b; k < e; ++k)
            {
                const std::size_t q = k - b;
                const std::uint32_t s = KeyFirst(mWallContacts.key[k]), w = KeySecond(mWallContacts.key[k]);
                const std::uint32_t c = P.sphereOwner[s];
                const Real r = P.sphereRadius[s];
                pair[q] = std::uint32_t(P.material[c] * nmat + mWalls[w]->material);
                Rs[q] = r; // a flat wall has infinite radius: R* = r
                ms[q] = P.mass[c];
                if (!mWalls[w]->Query(P.spherePosition[s], r, mRange, g))
                {
                    overlap[q] = kFar;
                    normal[q] = Vec3::UnitZ();
                    vrel[q].setZero();
                    continue;
                }
                const Vec3 arm = (P.spherePosition[s] - P.position[c]) - g.normal * (r - 0.5 * g.overlap);
                mWallContacts.armI[k] = arm;
                vrel[q] = P.contactVelocity[c] + P.contactAngularVelocity[c].cross(arm) - g.velocity;
                overlap[q] = g.overlap;
                normal[q] = g.normal;
            }
            ContactBatch batch;
            batch.count = e - b;
            batch.dt = mDt;
            batch.overlap = overlap;
            batch.normal = normal;
            batch.relativeVelocity = vrel;
            batch.Rstar = Rs;
            batch.mstar = ms;
            batch.pair = pair;
            batch.pairs = mMaterials.AllPairs().data();
            batch.history = mWallContacts.history.data() + b * H;
            batch.force = mWallContacts.force.data() + b;
            batch.rollingLoad = mWallContacts.rollingLoad.data() + b;
            batch.touching = mWallContacts.touching.data() + b;
            mModel->Compute(batch);
        }
    }
}

void GranularWorld::Reduce()
{
    ParticleStore& P = mParticles;
    const std::size_t nc = P.ClumpCount();
    // Each clump sums its own contacts in list order: no atomics, same bits for any thread count.
#pragma omp parallel for schedule(static) if (nc >= kParallelMin)
    for (std::size_t c = 0; c < nc; ++c)
    {
        Vec3 F = Vec3::Zero(), T = Vec3::Zero();
        Real M = 0;
        for (std::uint32_t e = mPairStart[c]; e < mPairStart[c + 1]; ++e)
        {
            const std::uint32_t entry = mPairEntries[e], k = entry >> 1;
            if (!mPairs.touching[k])
                continue;
            const Vec3& f = mPairs.force[k];
            const Vec3& arm = (entry & 1) ? mPairs.armJ[k] : mPairs.armI[k];
            if (entry & 1)
            {
                F -= f;
                T -= arm.cross(f);
            }
            else
            {
                F += f;
                T += arm.cross(f);
            }
            const Real roll = mPairs.rollingLoad[k];
            if (roll != 0) // mu_r = 0 for most materials: skip the square root
                M += roll * arm.norm();
        }
        for (std::uint32_t e = mWallStart[c]; e < mWallStart[c + 1]; ++e)
        {
            const std::uint32_t k = mWallEntries[e];
            if (!mWallContacts.touching[k])
                continue;
            const Vec3& f = mWallContacts.force[k];
            F += f;
            T += mWallContacts.armI[k].cross(f);
            if (mWallContacts.rollingLoad[k] != 0)
                M += mWallContacts.rollingLoad[k] * mWallContacts.armI[k].norm();
        }
        P.force[c] = F;
        P.torque[c] = T;
        P.rollingMoment[c] = M;
    }
}

void GranularWorld::Step(std::size_t steps)
{
    if (mDirty)
        Prepare();
    const Real h = 0.5 * mDt;
    for (std::size_t s = 0; s < steps; ++s)
    {
        Kick(mParticles, mSettings.gravity, h);
        Drift(mParticles, mDt);
        UpdateAngularVelocities(mParticles);
        mParticles.UpdateSpherePositions();
        ++mStepsSinceRebuild;
        if (NeedRebuild())
            Rebuild();
        PredictContactVelocities(mParticles, mSettings.gravity, h);
        ComputeForces();
        Kick(mParticles, mSettings.gravity, h);
        UpdateAngularVelocities(mParticles);
        mTime += mDt;
        ++mStep;
    }
}

Real GranularWorld::KineticEnergy() const
{
    const ParticleStore& P = mParticles;
    return DeterministicSum(P.ClumpCount(), [&](std::size_t c) {
        return 0.5 * P.mass[c] * P.velocity[c].squaredNorm() + 0.5 * P.angularVelocity[c].dot(P.angularMomentum[c]);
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
        if (KeySecond(mWallContacts.key[k]) == w && mWallContacts.touching[k])
            f -= mWallContacts.force[k];
    return f;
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
