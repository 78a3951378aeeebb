#include "granular/Integrator.h"

#include "core/Parallel.h"

#include <algorithm>
#include <cmath>

namespace grit
{

namespace
{
// The per-clump helpers below are [[gnu::always_inline]]: GCC kept BodyRotation and KickedMomentumR
// as calls, which passed the rotation matrix and momenta through memory and serialised clump after
// clump; inlined, the integration phase of the reduced rig runs 18 % faster with the same bits
// (docs/performance.md, "What was changed"). -ffp-contract=off keeps inlining from changing results.

// Series coefficients as products: a division by a constant is not turned into a multiplication
// by the compiler (it is not exact), and it costs as much as a square root.
constexpr Real kSixth = 1.0 / 6.0, k24th = 1.0 / 24.0, k120th = 1.0 / 120.0;

// Quaternion of a rotation by `angle` (rad) about body axis k.
// sin and cos of x; DEM steps turn by tiny angles, where the series equals sin and cos to round-off
// (the first omitted terms are below 1e-20) and costs far less than calling them.
inline void SinCos(Real x, Real& s, Real& c)
{
    if (std::abs(x) < 1e-3)
    {
        const Real x2 = x * x;
        s = x * (1.0 - x2 * kSixth + x2 * x2 * k120th);
        c = 1.0 - x2 / 2.0 + x2 * x2 * k24th;
    }
    else
    {
        s = std::sin(x);
        c = std::cos(x);
    }
}

// 1 / |q| for a quaternion whose squared norm is n2. A step's rotation keeps |q| = 1 to round-off,
// where one Newton step of 1/sqrt from 1, (3 - n2) / 2, is exact to O((n2 - 1)^2) (below 1e-30)
// and needs no square root or division; larger drift takes the exact path.
inline Real InverseNorm(Real n2)
{
    return std::abs(n2 - 1.0) < 1e-8 ? 1.5 - 0.5 * n2 : 1.0 / std::sqrt(n2);
}

// q / |q| by InverseNorm. The squared norm is summed from the scalars, in the order Eigen's
// squaredNorm() sums the coefficients (x, y, z, w) in two-lane packets, (x^2 + z^2) + (y^2 + w^2), so
// the result is bitwise the same: Eigen's packet load of a quaternion just written as four scalars
// cannot be forwarded from those stores and stalled the rotation (a third of its time, perf).
inline Quat Normalised(const Quat& q)
{
    const Real w = q.w(), x = q.x(), y = q.y(), z = q.z();
    const Real inv = InverseNorm((x * x + z * z) + (y * y + w * w));
    return Quat(w * inv, x * inv, y * inv, z * inv);
}

// q <- q (c, s e_K): the product with a rotation about body axis K written out (8 products, not 16).
template <int K> inline Quat TimesAxisRotation(const Quat& q, Real c, Real s)
{
    constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
    Vec3 v = q.vec();
    const Real vk = v[K], va = v[a], vb = v[b];
    v[K] = vk * c + q.w() * s;
    v[a] = va * c + vb * s;
    v[b] = vb * c - va * s;
    return Quat(q.w() * c - vk * s, v.x(), v.y(), v.z());
}

// One exact sub-flow about body axis K over time h: the body turns by theta = h pi_K / I_K, and the
// body-frame momentum pi turns the other way. One half-angle sine and cosine serve both. K is a
// template argument so the axis bookkeeping folds away.
template <int K> inline void SubFlow(Real h, const Vec3& invI, Quat& q, Vec3& pi)
{
    const Real theta = h * pi[K] * invI[K];
    Real sh, ch;
    SinCos(0.5 * theta, sh, ch);
    const Real c = ch * ch - sh * sh, s = 2.0 * sh * ch; // cos(theta), sin(theta)
    constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
    const Real pa = pi[a], pb = pi[b];
    pi[a] = c * pa + s * pb;
    pi[b] = -s * pa + c * pb;
    q = TimesAxisRotation<K>(q, ch, sh);
}

// Angular velocity omega = R diag(1/I) R^T L (rad/s) with the clump's rotation matrix R at hand.
[[gnu::always_inline]] inline Vec3 AngularVelocityR(const ParticleStore& p, std::size_t c, const Vec3& L,
                                                    const Mat3& R)
{
    return R * p.invInertia[c].cwiseProduct(R.transpose() * L);
}

// KickedMomentum with the rotation matrix of q at hand.
[[gnu::always_inline]] inline Vec3 KickedMomentumR(const ParticleStore& p, std::size_t c, const Vec3& L0,
                                                   Real h, const Mat3& R)
{
    Vec3 L = L0 + h * p.torque[c];
    const Real Mr = p.rollingMoment[c];
    if (Mr > 0)
    {
        // Eq. 11 acts against the particle's own angular velocity. Taking at most the momentum
        // along that direction makes it stop a rolling particle, never spin it backwards (and hold
        // it at rest while the other torques are smaller than the rolling moment).
        const Vec3 w = AngularVelocityR(p, c, L, R);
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

inline Quat RotateIsotropic(const Quat& q0, const Vec3& w, Real dt);

// Column k of the rotation matrix of unit quaternion q: body axis k in the world frame.
inline Vec3 BodyAxis(const Quat& q, int k)
{
    const Real w = q.w(), x = q.x(), y = q.y(), z = q.z();
    switch (k)
    {
    case 0:
        return Vec3(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y));
    case 1:
        return Vec3(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x));
    default:
        return Vec3(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
    }
}

// The mean of the angular velocity at body orientations q0 and q1 (rotation matrix R1) for world
// angular momentum L: the lever term of the tangential springs over a drift (trapezoidal, second
// order). A body symmetric about axis k has omega = L / I_p + (1/I_k - 1/I_p) (e_k . L) e_k, so
// only its axis is needed at q0.
[[gnu::always_inline]] inline Vec3 MeanAngularVelocity(const ParticleStore& p, std::size_t c, const Vec3& L,
                                                       const Quat& q0, const Mat3& R1)
{
    const int k = p.symmetryAxis[c];
    if (k < 0)
        return 0.5 * (AngularVelocityR(p, c, L, q0.toRotationMatrix()) + AngularVelocityR(p, c, L, R1));
    const Vec3& invI = p.invInertia[c];
    const Real ip = invI[(k + 1) % 3], dk = invI[k] - ip;
    const Vec3 e0 = BodyAxis(q0, k), e1 = R1.col(k);
    return ip * L + (0.5 * dk) * (e0.dot(L) * e0 + e1.dot(L) * e1);
}

// Exact free rotation over dt of a body symmetric about body axis K (the other two moments equal,
// I_p): R(t) = exp(t [L / I_p]x) R0 exp(t [beta e_K]x) with beta = (1/I_K - 1/I_p) pi_K and
// pi_K = (R0^T L)_K, which is conserved (Landau & Lifshitz, Mechanics, Sec. 33). Both factors are
// rotations about one fixed axis, so it costs less than the splitting and has no splitting error.
template <int K>
[[gnu::always_inline]] inline Quat AxisymmetricRotation(const Quat& q0, const Vec3& L, const Vec3& invI,
                                                        Real dt)
{
    constexpr int a = (K + 1) % 3;
    const Real piK = (q0.conjugate() * L)[K];
    const Quat q1 = RotateIsotropic(q0, L * invI[a], dt); // the precession about L
    // The spin about the body axis.
    Real sh, ch;
    SinCos(0.5 * (invI[K] - invI[a]) * piK * dt, sh, ch);
    return Normalised(TimesAxisRotation<K>(q1, ch, sh));
}

// FreeRotation for a non-isotropic body with 1/I at hand.
[[gnu::always_inline]] inline Quat SplitRotation(const Quat& q0, const Vec3& L, const Vec3& invI, Real dt)
{
    Quat q = q0;
    Vec3 pi = q.conjugate() * L;
    SubFlow<0>(0.5 * dt, invI, q, pi);
    SubFlow<1>(0.5 * dt, invI, q, pi);
    SubFlow<2>(dt, invI, q, pi);
    SubFlow<1>(0.5 * dt, invI, q, pi);
    SubFlow<0>(0.5 * dt, invI, q, pi);
    return Normalised(q);
}

// The rotation step of a non-isotropic body: symmetric about `axis` (0-2) or general (-1).
[[gnu::always_inline]] inline Quat BodyRotation(const Quat& q0, const Vec3& L, const Vec3& invI, int axis,
                                                Real dt)
{
    switch (axis)
    {
    case 0:
        return AxisymmetricRotation<0>(q0, L, invI, dt);
    case 1:
        return AxisymmetricRotation<1>(q0, L, invI, dt);
    case 2:
        return AxisymmetricRotation<2>(q0, L, invI, dt);
    default:
        return SplitRotation(q0, L, invI, dt);
    }
}

// Rolling friction on an isotropic body: L is parallel to omega, so the limiter of KickedMomentum
// reduces |L| by at most the impulse `rollImpulse` (N m s) and never below zero.
inline Vec3 SphereKick(const Vec3& L, Real rollImpulse)
{
    if (rollImpulse <= 0) return L;
    const Real l = L.norm();
    if (l == 0) return L;
    return L * (std::max(l - rollImpulse, 0.0) / l);
}

// Isotropic rotation step, shared with FreeRotation.
[[gnu::always_inline]] inline Quat RotateIsotropic(const Quat& q0, const Vec3& w, Real dt)
{
    const Real w2 = w.squaredNorm();
    if (w2 == 0) return q0;
    // q <- (cos(angle/2), sin(angle/2) axis) q, angle = |w| dt. For the tiny angles of DEM steps the
    // series of cos(x) and sin(x)/x in x^2 (x the half angle) need no root of w2: terms omitted are
    // below 1e-20, as in SinCos.
    const Real x2 = 0.25 * w2 * dt * dt;
    Real c, sOverW;
    if (x2 < 1e-6)
    {
        c = 1.0 - x2 / 2.0 + x2 * x2 * k24th;
        sOverW = 0.5 * dt * (1.0 - x2 * kSixth + x2 * x2 * k120th);
    }
    else
    {
        const Real wn = std::sqrt(w2);
        Real sn;
        SinCos(0.5 * wn * dt, sn, c);
        sOverW = sn / wn;
    }
    // Hamilton product dq * q0 written out, then renormalised.
    const Real dw = c, dx = sOverW * w.x(), dy = sOverW * w.y(), dz = sOverW * w.z();
    const Real qw = q0.w(), qx = q0.x(), qy = q0.y(), qz = q0.z();
    const Real rw = dw * qw - dx * qx - dy * qy - dz * qz;
    const Real rx = dw * qx + dx * qw + dy * qz - dz * qy;
    const Real ry = dw * qy - dx * qz + dy * qw + dz * qx;
    const Real rz = dw * qz + dx * qy - dy * qx + dz * qw;
    return Normalised(Quat(rw, rx, ry, rz));
}

// BeginStep for a lone isotropic sphere at its COM: the same operations as the general path, with
// omega = L / I and no sphere offset.
inline Real BeginStepSphere(ParticleStore& p, std::size_t c, const Vec3& gravity, Real h, Real dt,
                            const std::vector<Vec3>& reference)
{
    const Vec3 a = (p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity;
    const Real invI = p.invInertia[c][0];
    const Real roll = h * p.rollingMoment[c];
    const Vec3 v = p.velocity[c] + h * a;
    const Vec3 L = SphereKick(p.angularMomentum[c] + h * p.torque[c], roll);
    p.velocity[c] = v;
    p.angularMomentum[c] = L;
    const Vec3 x = p.position[c] + dt * v;
    p.position[c] = x;
    p.orientation[c] = RotateIsotropic(p.orientation[c], L * invI, dt);
    const Vec3 vc = v + h * a;
    const Vec3 wc = SphereKick(L + h * p.torque[c], roll) * invI;
    p.contactVelocity[c] = vc;
    p.contactAngularVelocity[c] = wc;
    const std::uint32_t k = p.firstSphere[c];
    SphereKinematics& s = p.sphereKinematics[k];
    s.x = x;
    s.v = vc;
    s.w = wc;
    // The drift's own velocities, exact for a lone sphere: they advance the tangential springs.
    s.vm = v;
    s.wm = L * invI;
    p.spherePosition[k] = x;
    return reference.empty() ? 0.0 : (x - reference[k]).squaredNorm();
}
} // namespace

Vec3 AngularVelocity(const ParticleStore& p, std::size_t c, const Vec3& L, const Quat& q)
{
    if (Isotropic(p.inertia[c])) return L * p.invInertia[c][0];
    return AngularVelocityR(p, c, L, q.toRotationMatrix());
}

Vec3 KickedMomentum(const ParticleStore& p, std::size_t c, const Vec3& L0, Real h, const Quat& q)
{
    return KickedMomentumR(p, c, L0, h, q.toRotationMatrix());
}

Quat FreeRotation(const Quat& q0, const Vec3& L, const Vec3& I, Real dt)
{
    if (Isotropic(I)) return RotateIsotropic(q0, L * (1.0 / I[0]), dt); // omega = L / I is constant
    return BodyRotation(q0, L, I.cwiseInverse(), SymmetryAxis(I), dt);
}

Real BeginStep(ParticleStore& p, const Vec3& gravity, Real h, Real dt, const std::vector<Vec3>& reference,
               const std::uint8_t* frozen)
{
    const std::size_t n = p.ClumpCount();
    Real worst = 0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        if (frozen && frozen[c]) continue;
        if (p.simple[c])
        {
            worst = std::max(worst, BeginStepSphere(p, c, gravity, h, dt, reference));
            continue;
        }
        const Vec3 a = (p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity;
        const bool iso = Isotropic(p.inertia[c]);
        // Kick dt/2 (the rolling limiter needs the orientation the torques were computed with; it
        // only looks when there is a rolling moment, so the matrix is made only then).
        p.velocity[c] += h * a;
        const Vec3 L = p.rollingMoment[c] > 0 ? KickedMomentumR(p, c, p.angularMomentum[c], h,
                                                                p.orientation[c].toRotationMatrix())
                                              : Vec3(p.angularMomentum[c] + h * p.torque[c]);
        p.angularMomentum[c] = L;
        // Drift dt. The angular velocity over the drift (for the tangential springs' lever term):
        // L / I for an isotropic clump, else the mean of its values at the start and end
        // orientations (trapezoidal: second order).
        p.position[c] += dt * p.velocity[c];
        const Quat q0 = p.orientation[c];
        const Vec3 wIso = iso ? Vec3(L * p.invInertia[c][0]) : Vec3::Zero(); // constant over the drift
        const Quat q =
            iso ? RotateIsotropic(q0, wIso, dt) : BodyRotation(q0, L, p.invInertia[c], p.symmetryAxis[c], dt);
        p.orientation[c] = q;
        // One rotation matrix serves the predicted angular velocity and the sphere positions.
        const Mat3 R = q.toRotationMatrix();
        const Vec3 wMid = iso ? wIso : MeanAngularVelocity(p, c, L, q0, R);
        // Contact velocities predicted to the end of the step with the last accelerations.
        p.contactVelocity[c] = p.velocity[c] + h * a;
        const Vec3 Lk = KickedMomentumR(p, c, L, h, R);
        p.contactAngularVelocity[c] = iso ? Vec3(Lk * p.invInertia[c][0]) : AngularVelocityR(p, c, Lk, R);
        worst = std::max(worst, p.DriftClumpSpheres(c, reference, R, wMid, dt));
    }
    return worst;
}

void EndStep(ParticleStore& p, const Vec3& gravity, Real h, const std::uint8_t* frozen)
{
    const std::size_t n = p.ClumpCount();
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (std::size_t c = 0; c < n; ++c)
    {
        if (frozen && frozen[c]) continue;
        if (p.simple[c])
        {
            // Lone isotropic sphere: the same kick with omega = L / I.
            p.velocity[c] += h * ((p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity);
            const Real invI = p.invInertia[c][0];
            p.angularMomentum[c] = SphereKick(p.angularMomentum[c] + h * p.torque[c], h * p.rollingMoment[c]);
            p.angularVelocity[c] = p.angularMomentum[c] * invI;
            continue;
        }
        p.velocity[c] += h * ((p.force[c] + p.externalForce[c]) * p.invMass[c] + gravity);
        const Mat3 R = p.orientation[c].toRotationMatrix();
        p.angularMomentum[c] = KickedMomentumR(p, c, p.angularMomentum[c], h, R);
        p.angularVelocity[c] = Isotropic(p.inertia[c]) ? Vec3(p.angularMomentum[c] * p.invInertia[c][0])
                                                       : AngularVelocityR(p, c, p.angularMomentum[c], R);
    }
}

void ResetContactVelocities(ParticleStore& p)
{
    p.contactVelocity = p.velocity;
    p.contactAngularVelocity = p.angularVelocity;
}

} // namespace grit
