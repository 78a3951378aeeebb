// Parts of contact laws (normal, damping, tangential, rolling, cohesion), composed by the models in
// plugins/contact. Each part is a small inline function of the paper's equations.
#pragma once

#include "core/Types.h"
#include "granular/Material.h"

#include <algorithm>
#include <cmath>

namespace grit::parts
{

/// Hertz normal force, Eq. 1, written with the contact radius a = sqrt(R* delta) (m):
/// F = 4/3 E* sqrt(R*) delta^(3/2) = 4/3 E* a delta (N); delta > 0 (m).
inline Real HertzForce(Real Estar, Real a, Real delta)
{
    return 4.0 / 3.0 * Estar * a * delta;
}

/// Hertz contact radius a = sqrt(R* delta), m.
inline Real HertzContactRadius(Real Rstar, Real delta)
{
    return std::sqrt(Rstar * delta);
}

/// Tangential stiffness Eq. 9 written with the contact radius: S_t = 8 G* a (N/m).
inline Real TangentialStiffness(Real Gstar, Real a)
{
    return 8.0 * Gstar * a;
}

/// Mindlin tangential spring with history (Eqs. 8-10) and the Coulomb limit.
/// `xi` is the tangential displacement history (m), updated in place: it is first turned into the
/// current tangent plane (keeping its length), then advanced by the tangential part of `vs` times dt.
/// `vs` (m/s) is the relative velocity the positions drifted with over the step (mid-step), so the
/// spring and the positions move together and the sticking oscillation is integrated to second order
/// without numerical damping; `vt` (m/s, tangential) is the predicted end-of-step velocity the damper
/// (Eq. 10) sees. When the trial force -S_t xi - c_t v_t exceeds mu F_load the contact slides: the
/// force is mu F_load along the trial force, and the spring is set to what the damper leaves of it,
/// xi = -(F_t - F_damp) / S_t, or to zero where the damper alone exceeds the limit. The stored spring
/// so never points along the slip, and the friction opposes the slip from the first step of a contact
/// that forms while sliding (where S_t is near zero and the damper dominates); keeping the damper's
/// share makes the force continuous where sliding stops. Returns the tangential force on i (N).
inline Vec3 MindlinTangential(Vec3& xi, const Vec3& n, const Vec3& vt, const Vec3& vs, Real dt, Real St,
                              Real ct, Real mu, Real load)
{
    const Real before = xi.squaredNorm();
    if (before > 0)
    {
        const Real along = n.dot(xi);
        xi -= n * along;
        // Rescale to the old length: by 1 / sqrt(1 - t), t = along^2 / before. The normal turns by
        // a tiny angle per step, so t is tiny and the series 1 + t/2 + 3t^2/8 (next term below 1e-18)
        // spares the square root; a large turn takes the exact path.
        const Real t = along * along / before;
        if (t < 1e-6)
            xi *= 1.0 + t * (0.5 + 0.375 * t);
        else
        {
            const Real after = xi.squaredNorm();
            if (after > 0) xi *= std::sqrt(before / after);
        }
    }
    xi += (vs - n * n.dot(vs)) * dt;
    const Vec3 damp = -ct * vt;
    Vec3 Ft = -St * xi + damp;
    const Real limit = mu * std::max(load, 0.0);
    const Real f2 = Ft.squaredNorm();
    if (f2 > limit * limit)
    {
        Ft *= limit / std::sqrt(f2);
        const Vec3 spring = Ft - damp;
        xi = spring.dot(Ft) > 0 ? Vec3(-spring / St) : Vec3::Zero();
    }
    return Ft;
}

/// MindlinTangential on a history kept as three Reals `hist` (m), read and written in place.
inline Vec3 MindlinTangential(Real* hist, const Vec3& n, const Vec3& vt, const Vec3& vs, Real dt, Real St,
                              Real ct, Real mu, Real load)
{
    Vec3 xi(hist[0], hist[1], hist[2]);
    const Vec3 Ft = MindlinTangential(xi, n, vt, vs, dt, St, ct, mu, load);
    hist[0] = xi.x();
    hist[1] = xi.y();
    hist[2] = xi.z();
    return Ft;
}

/// Rolling friction of Eq. 11 (EDEM "standard"): the torque magnitude is mu_r F_load d, with d the
/// arm of the contact point; this returns mu_r F_load (N), the engine multiplies by d and applies it
/// against the particle's own angular velocity without reversing it.
inline Real RollingLoad(Real mur, Real load)
{
    return mur * std::max(load, 0.0);
}

/// Force on side i (N) and mu_r F_load (N) of one contact.
struct ContactForce
{
    Vec3 force;
    Real rollingLoad;
};

/// The Hertz-Mindlin (no slip) contact once its elastic normal force is known: normal damping
/// (Eqs. 4-7), Mindlin spring with damping and the Coulomb limit (Eqs. 8-10), rolling load (Eq. 11).
/// hertz_mindlin and hertz_mindlin_jkr both end here, so at gamma = 0 they give the same bits.
/// a: the Hertz contact radius sqrt(R* delta) (m) of the stiffnesses S_n = 2 E* a, S_t = 8 G* a (EDEM
/// evaluates the damping and tangential parts as Hertz-Mindlin's under JKR too); Fel: the elastic
/// normal force (N, Eq. 1 or 12); load: the force that limits friction and rolling (N), the elastic
/// force of Eq. 1 (the paper's F_n) or JKR's repulsive part; clip: floor the total normal force at 0.
/// n, v, vs, hist, dt as for MindlinTangential (v the predicted relative velocity, vs the mid-step
/// one); m: m* (kg).
inline ContactForce MindlinContact(const PairCoeffs& c, Real a, Real Fel, Real load, bool clip, const Vec3& n,
                                   const Vec3& v, const Vec3& vs, Real m, Real dt, Real* hist)
{
    // Eqs. 4 and 10 with S_n = 2 E* a, S_t = 8 G* a: both dampers scale with sqrt(a m*).
    const Real am = std::sqrt(a * m);
    const Real vn = n.dot(v);
    Real Fn = Fel - c.dampN * am * vn;
    if (clip && Fn < 0) Fn = 0;
    const Vec3 vt = v - vn * n;
    const Vec3 Ft =
        MindlinTangential(hist, n, vt, vs, dt, TangentialStiffness(c.Gstar, a), c.dampT * am, c.mus, load);
    return {Fn * n + Ft, RollingLoad(c.mur, load)};
}

/// JKR (Eqs. 12-13) quantities of one pair, in the paper's gamma convention.
struct Jkr
{
    Real c = 0;         ///< sqrt(pi gamma / E*), m^(1/2)
    Real aFold = 0;     ///< contact radius where d(delta)/da = 0, the end of the stable branch, m
    Real deltaFold = 0; ///< separation at the fold (<= 0), m
    Real aCut = 0;      ///< EDEM's a_c, m (on the unstable branch, below aFold)
    Real deltaCut = 0;  ///< EDEM's delta_c (<= 0, just above deltaFold), m: no force below it

    /// sqrt(pi gamma / E*) (m^(1/2)) for surface energy gamma (J/m^2) and E* (Pa): Eq. 13's constant,
    /// also kept per material pair (PairCoeffs::jkrC).
    static Real CohesionConstant(Real gamma, Real Estar) { return std::sqrt(kPi * gamma / Estar); }

    Jkr(Real gamma, Real Estar, Real Rstar)
    {
        c = CohesionConstant(gamma, Estar);
        // d(delta)/da = 2a/R* - c a^(-1/2) = 0  =>  a^(3/2) = c R* / 2.
        aFold = std::pow(0.5 * c * Rstar, 2.0 / 3.0);
        deltaFold = aFold * aFold / Rstar - 2.0 * c * std::sqrt(aFold);
        // EDEM's documented range of the force (Altair EDEM, "Hertz-Mindlin with JKR"):
        // a_c = [9 pi gamma R*^2 / (2 E*) (3/4 - 1/sqrt 2)]^(1/3), delta_c = a_c^2/R* - sqrt(4 pi gamma a_c
        // / E*). It is 0.35 % short of the fold, so the stable branch covers all of [delta_c, 0].
        aCut = std::cbrt(4.5 * kPi * gamma * Rstar * Rstar / Estar * (0.75 - std::sqrt(0.5)));
        deltaCut = aCut * aCut / Rstar - 2.0 * c * std::sqrt(aCut);
    }

    /// Contact radius a(delta) on the stable branch a >= aFold, for delta >= deltaFold (m).
    Real ContactRadius(Real delta, Real Rstar) const
    {
        const Real s = std::max(RootOfA(delta, c, Rstar, 0.0), std::sqrt(aFold));
        return s * s;
    }

    /// s = sqrt(a) (m^(1/2)) on the stable branch: the root of f(s) = s^4/R* - 2 c s - delta right of
    /// the fold f'(s) = 0 (Eq. 13 in s), for delta >= deltaFold. Newton starts from `guess`, a
    /// contact's root of the step before, when that lies right of the fold (two or three steps
    /// instead of five to seven), else from a point right of the root. Below sqrt(aFold) only where
    /// delta is within round-off of deltaFold; callers clamp there.
    static Real RootOfA(Real delta, Real c, Real Rstar, Real guess)
    {
        // Solved as g(s) = R* f(s) = s^4 - 2 c R* s - R* delta, one division per Newton step. g is
        // convex for s > 0, so Newton from a point right of the root converges monotonically, and
        // one step from a point left of it where g' > 0 lands right of it. Cold start s0:
        // s0^4 >= 2 R* delta and s0^3 >= 4 c R*, which gives g(s0) >= 0.
        const Real twoCR = 2.0 * c * Rstar, Rdelta = Rstar * delta;
        Real s = 0;
        if (guess > 0 && guess * guess < Rstar)
        {
            const Real g3 = guess * guess * guess;
            const Real g = g3 * guess - twoCR * guess - Rdelta;
            const Real gp = 4.0 * g3 - twoCR;
            if (gp > 0) s = g >= 0 ? guess : guess - g / gp;
            // A step that far means the guess sat near the fold, where Newton is slow: start cold.
            if (s > 1.25 * guess) s = 0;
        }
        if (s == 0) s = std::max(std::pow(2.0 * Rstar * std::max(delta, 0.0), 0.25), std::cbrt(2.0 * twoCR));
        // In compression s^3 > 2 c R*, where g' > 3 s^3 and Newton's next error is below 2 (step/s)^2
        // of s: a step under 1e-8 s leaves the root exact to round-off. Near the fold (tension) the
        // bound fails, so there the steps must shrink to round-off themselves.
        const Real tol = delta > 0 ? 1e-8 : 1e-15;
        for (int it = 0; it < 60; ++it)
        {
            const Real s3 = s * s * s;
            const Real gp = 4.0 * s3 - twoCR;
            if (gp <= 0) break;
            const Real step = (s3 * s - twoCR * s - Rdelta) / gp;
            s -= step;
            if (std::abs(step) <= tol * s) break;
        }
        return s;
    }

    /// Eq. 12 from s = sqrt(a) (m^(1/2)), with pull = 4 sqrt(pi gamma E*) (PairCoeffs::jkrPull), which
    /// spares the square roots (N, positive repulsive).
    static Real ForceFromRoot(Real s, Real pull, Real Estar, Real Rstar)
    {
        const Real a = s * s;
        return -pull * a * s + 4.0 * Estar * a * a * a / (3.0 * Rstar);
    }

    /// Repulsive part of Eq. 12, 4 E* a^3 / (3 R*) (N); the friction limit uses it.
    static Real RepulsivePart(Real a, Real Estar, Real Rstar)
    {
        return 4.0 * Estar * a * a * a / (3.0 * Rstar);
    }
};

} // namespace grit::parts
