#include "core/Parallel.h"
#include "granular/Integrator.h"

#include <algorithm>
#include <cmath>

namespace grit
{

namespace
{
// Quaternion of a rotation by `angle` (rad) about body axis k.
Quat AxisRotation(int k, Real angle)
{
    const Real h = 0.5 * angle;
    Quat q(std::cos(h), 0, 0, 0);
    q.coeffs()[k] = std::sin(h); // coeffs() order is x, y, z, w
    return q;
}

// One exact sub-flow about body axis k over time h: the body turns by theta = h pi_k / I_k, and the
// body-frame momentum pi turns the other way.
void SubFlow(int k, Real h, const Vec3& I, Quat& q, Vec3& pi)
{
    const Real theta = h * pi[k] / I[k];
    const Real c = std::cos(theta), s = std::sin(theta);
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const Real pa = pi[a], pb = pi[b];
    pi[a] = c * pa + s * pb;
    pi[b] = -s * pa + c * pb;
    q = q * AxisRotation(k, theta);
}
// L + h T, then rolling friction (Eq. 11), which acts against the particle's own angular velocity.
// Taking at most the momentum along that direction makes it stop a rolling particle, never spin it
// backwards (and hold it at rest while the other torques are smaller than the rolling moment).
Vec3 KickedMomentum(const ParticleStore& p, std::size_t c, Real h)
{
    Vec3 L = p.angularMomentum[c] + h * p.torque[c];
    const Real Mr = p.rollingMoment[c];
    if (Mr > 0)
    {
        const Vec3& I = p.inertia[c];
        Vec3 w;
        if (I[0] == I[1] && I[1] == I[2])
            w = L;
        else
        {
            const Mat3 R = p.orientation[c].toRotationMatrix();
            w = R * p.invInertia[c].cwiseProduct(R.transpose() * L);
        }
        const Real wn = w.norm();
        if (wn > 0)
        {
            const Vec3 dir = w / wn;
            const Real along = std::max(L.dot(dir), 0.0);
            L -= std::min(h * Mr, along) * dir;
        }
    }
    return L;
}
} // namespace

Quat FreeRotation(const Quat& q0, const Vec3& L, const Vec3& I, Real dt)
{
    if (I[0] == I[1] && I[1] == I[2])
    {
        // Isotropic body: omega = L / I is constant; rotate about it in one exact step.
        const Vec3 w = L / I[0];
        const Real angle = w.norm() * dt;
        if (angle == 0)
            return q0;
        Quat q = Quat(Eigen::AngleAxis<Real>(angle, w.normalized())) * q0;
        return q.normalized();
    }
    Quat q = q0;
    Vec3 pi = q.conjugate() * L;
    SubFlow(0, 0.5 * dt, I, q, pi);
    SubFlow(1, 0.5 * dt, I, q, pi);
    SubFlow(2, dt, I, q, pi);
    SubFlow(1, 0.5 * dt, I, q, pi);
    SubFlow(0, 0.5 * dt, I, q, pi);
    return q.normalized();
}

void Kick(ParticleStore& p, const Vec3& gravity, Real h)
{
    const std::size_t n = p.ClumpCount();
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        p.velocity[c] += h * ((p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity);
        p.angularMomentum[c] = KickedMomentum(p, c, h);
    }
}

void Drift(ParticleStore& p, Real dt)
{
    const std::size_t n = p.ClumpCount();
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        p.position[c] += dt * p.velocity[c];
        p.orientation[c] = FreeRotation(p.orientation[c], p.angularMomentum[c], p.inertia[c], dt);
    }
}

void PredictContactVelocities(ParticleStore& p, const Vec3& gravity, Real h)
{
    const std::size_t n = p.ClumpCount();
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        p.contactVelocity[c] = p.velocity[c] + h * ((p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity);
        const Vec3 L = KickedMomentum(p, c, h);
        const Vec3& I = p.inertia[c];
        if (I[0] == I[1] && I[1] == I[2])
            p.contactAngularVelocity[c] = L * p.invInertia[c][0];
        else
        {
            const Mat3 R = p.orientation[c].toRotationMatrix();
            p.contactAngularVelocity[c] = R * p.invInertia[c].cwiseProduct(R.transpose() * L);
        }
    }
}

void UpdateAngularVelocities(ParticleStore& p)
{
    const std::size_t n = p.ClumpCount();
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        const Vec3& I = p.inertia[c];
        if (I[0] == I[1] && I[1] == I[2])
            p.angularVelocity[c] = p.angularMomentum[c] * p.invInertia[c][0];
        else
            p.angularVelocity[c] = p.AngularVelocityFromMomentum(c);
    }
}

} // namespace grit
