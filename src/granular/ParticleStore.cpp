#include "granular/ParticleStore.h"
#include "core/Parallel.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>

namespace grit
{

std::uint32_t ParticleStore::AddClump(const ClumpTemplate& tpl, TemplateId tid, const Vec3& x, const Quat& q,
                                      Real s, MaterialId mat, Real rho, const Vec3& v, const Vec3& w)
{
    Require(std::isfinite(s) && s > 0, "clump: scale must be a positive number, got ", s);
    Require(std::isfinite(rho) && rho > 0, "clump: density must be a positive number (kg/m^3), got ", rho);
    Require(x.allFinite() && v.allFinite() && w.allFinite(), "clump: position and velocities must be finite");
    const std::uint32_t c = static_cast<std::uint32_t>(ClumpCount());
    const Real m = rho * tpl.Mass().volume * s * s * s;
    Vec3 I = rho * tpl.Mass().principalMoments * std::pow(s, 5);
    // Moments equal but for the round-off of the template's integration and eigen-solve are made
    // equal (a change below 1e-9 of them), so symmetric clumps are recognised as such.
    auto close = [](Real a, Real b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
    if (Isotropic(I))
        ; // isotropic already (a lone sphere)
    else if (close(I[0], I[1]) && close(I[1], I[2]))
        I.setConstant(I.sum() / 3.0);
    else
        for (int k = 0; k < 3; ++k)
        {
            const int a1 = (k + 1) % 3, b1 = (k + 2) % 3;
            if (close(I[a1], I[b1]))
            {
                I[a1] = I[b1] = 0.5 * (I[a1] + I[b1]);
                break;
            }
        }
    const int axis = Isotropic(I) ? -1 : SymmetryAxis(I);
    const Quat qn = q.normalized();
    position.push_back(x);
    orientation.push_back(qn);
    velocity.push_back(v);
    const Mat3 R = qn.toRotationMatrix();
    angularMomentum.push_back(R * I.cwiseProduct(R.transpose() * w));
    angularVelocity.push_back(w);
    contactVelocity.push_back(v);
    contactAngularVelocity.push_back(w);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    rollingMoment.push_back(0);
    externalForce.push_back(Vec3::Zero());
    invMass.push_back(1.0 / m);
    invInertia.push_back(I.cwiseInverse());
    mass.push_back(m);
    inertia.push_back(I);
    scale.push_back(s);
    templateId.push_back(tid);
    material.push_back(mat);
    firstSphere.push_back(static_cast<std::uint32_t>(SphereCount()));
    sphereCount.push_back(static_cast<std::uint32_t>(tpl.BodySpheres().size()));
    centred.push_back(tpl.BodySpheres().size() == 1 && tpl.BodySpheres()[0].center.isZero(0));
    simple.push_back(centred.back() && Isotropic(I));
    symmetryAxis.push_back(std::int8_t(axis));
    id.push_back(c);
    std::uint32_t slot = 0;
    for (const auto& bs : tpl.BodySpheres())
    {
        sphereOffset.push_back(bs.center * s);
        sphereRadius.push_back(bs.radius * s);
        spherePosition.push_back(x + R * (bs.center * s));
        sphereOwner.push_back(c);
        sphereSlot.push_back(slot++);
        sphereKinematics.push_back({});
    }
    UpdateClumpSpheres(c, {});
    for (std::uint32_t k = firstSphere[c]; k < firstSphere[c] + sphereCount[c]; ++k)
    {
        sphereKinematics[k].vm = sphereKinematics[k].v;
        sphereKinematics[k].wm = sphereKinematics[k].w;
    }
    return c;
}

Real ParticleStore::UpdateClumpSpheres(std::size_t c, const std::vector<Vec3>& reference)
{
    return UpdateClumpSpheres(c, reference,
                              centred[c] ? Mat3::Identity() : orientation[c].toRotationMatrix());
}

Real ParticleStore::UpdateClumpSpheres(std::size_t c, const std::vector<Vec3>& reference, const Mat3& R)
{
    return RefreshSpheres(c, reference, R, nullptr, 0.0);
}

Real ParticleStore::RefreshSpheres(std::size_t c, const std::vector<Vec3>& reference, const Mat3& R,
                                   const Vec3* wMid, Real invDt)
{
    const std::uint32_t first = firstSphere[c], count = sphereCount[c];
    Real worst = 0;
    for (std::uint32_t k = first; k < first + count; ++k)
    {
        const Vec3 arm = centred[c] ? Vec3::Zero() : Vec3(R * sphereOffset[k]);
        const Vec3 x = position[c] + arm;
        spherePosition[k] = x;
        SphereKinematics& s = sphereKinematics[k];
        if (wMid)
        {
            // After a drift: the record still holds the arm the drift started from (the last
            // refresh was at the same orientation; a periodic wrap moves no arm). The chord over dt,
            // not w x arm, is the displacement the position made: exact for any turn.
            s.vm = velocity[c] + (arm - s.arm) * invDt;
            s.wm = *wMid;
        }
        s.x = x;
        s.r = sphereRadius[k];
        s.arm = arm;
        s.invMass = invMass[c];
        s.v = contactVelocity[c] + contactAngularVelocity[c].cross(arm);
        s.w = contactAngularVelocity[c];
        s.material = material[c];
        s.owner = std::uint32_t(c);
        s.centred = centred[c] != 0;
        if (!reference.empty()) worst = std::max(worst, (x - reference[k]).squaredNorm());
    }
    return worst;
}

Real ParticleStore::DriftClumpSpheres(std::size_t c, const std::vector<Vec3>& reference, const Mat3& R,
                                      const Vec3& wMid, Real dt)
{
    return RefreshSpheres(c, reference, R, &wMid, 1.0 / dt);
}

std::size_t ParticleStore::FirstNonFinite() const
{
    for (std::size_t c = 0; c < ClumpCount(); ++c)
    {
        if (!position[c].allFinite() || !orientation[c].coeffs().allFinite() || !velocity[c].allFinite() ||
            !angularMomentum[c].allFinite())
            return c;
        // Finite but absurd (a speed beyond about 1.3e154 m/s): its kinetic energy overflows.
        if (!std::isfinite(mass[c] * velocity[c].squaredNorm() + angularVelocity[c].dot(angularMomentum[c])))
            return c;
    }
    return ClumpCount();
}

void ParticleStore::UpdateSpherePositions()
{
    const std::size_t n = ClumpCount();
    const std::vector<Vec3> none;
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
        UpdateClumpSpheres(c, none);
}

} // namespace grit
