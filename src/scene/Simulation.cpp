#include "scene/Simulation.h"

#include "BuiltinDrivers.h"
#include "core/Error.h"
#include "core/Log.h"
#include "granular/MeshWall.h"
#include "rigid/MeshImport.h"
#include "rigid/MeshMass.h"
#include "scene/BedFactory.h"
#include "scene/SceneBuild.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace grit
{
namespace
{

/// The lowest axle height (m) at which a wheel of radius R and width W centred at `start` touches
/// no sphere: every sphere within the wheel's width must be R + r from the axle in the x-z plane.
/// Placing the wheel by the bed's mean surface instead buries it in the grains that stand above
/// it, and their overlap shoots them out at the first step.
Real ClearAxleHeight(const ParticleStore& P, const Vec3& start, Real R, Real W)
{
    Real z = -1e300;
    for (std::size_t s = 0; s < P.SphereCount(); ++s)
    {
        const Vec3& x = P.spherePosition[s];
        const Real r = P.sphereRadius[s], dx = x.x() - start.x();
        if (std::abs(x.y() - start.y()) > 0.5 * W + r || std::abs(dx) >= R + r) continue;
        z = std::max(z, x.z() + std::sqrt((R + r) * (R + r) - dx * dx));
    }
    return z;
}

} // namespace

Simulation::Simulation(const Scene& scene, const std::function<void(const std::string&)>& progress)
    : mScene(scene)
{
    if (mScene.bed) mBed = std::make_unique<SavedBed>(ObtainBed(mScene, progress));
    // Listed particles come first, so particle i of the scene is clump i; the bed's follow.
    mSoil = MakeSoil(mScene, mBed.get());
    mWallIds = AddSceneWalls(mScene, *mSoil);
    if (mScene.bed)
    {
        for (auto& w : BinWalls(*mScene.bed, mSoil->Materials().Find(mScene.bed->wallMaterial)))
            mBinWalls.push_back(mSoil->AddWall(std::move(w)));
        mSurface = mBed->surface;
        // Measured on the bed as saved, so a resumed run, whose particles come from its checkpoint
        // later, reports the same track as the run it continues.
        if (mScene.wheel) mTrack = MeasureTrack(mScene, mSoil->Particles());
        const ParticleStore& P = mSoil->Particles();
        if (!mScene.bodies.empty() && P.SphereCount() > 0)
        {
            // The same window and spacing as the track's bin (clear of the walls); a body's lowest
            // vertex is read against the grains about it, a grain's diameter each way. As with the
            // track, the envelope enters only as a departure from its own mean over the bin: the
            // envelope sits lower than the column tops of the bed's surface height (it dips between
            // grains), and the local sinkage is to be the mean-surface sinkage of a level bed.
            const Vec3 margin = BedSurfaceMargin(*mScene.bed); // x and y only
            const Vec3 lo = mScene.bed->lo + margin, hi = mScene.bed->hi - margin;
            mSurfaceMap = SurfaceMap(P, lo, hi, kTrackGridSpacing);
            mLocalRadius = 2 * *std::max_element(P.sphereRadius.begin(), P.sphereRadius.end());
            mSurfaceMapMean = mSurfaceMap.Mean();
        }
    }
    // A scene of rigid bodies alone has no Rayleigh step (and must give time_step).
    mRayleigh = mSoil->Particles().SphereCount() > 0 ? mSoil->RayleighTimeStep() : 0.0;
    if (mScene.solver.timeStep > 0)
    {
        mSoil->SetTimeStep(mScene.solver.timeStep);
        // A given step beyond the Rayleigh step does not resolve a contact (DEM practice keeps it to a
        // fraction, 0.2 to 0.4; the paper 0.05): the run goes on, with a warning, as a user may mean it.
        if (mRayleigh > 0 && mScene.solver.timeStep > mRayleigh)
            Log(LogLevel::Warning, mScene.file, ": solver.time_step = ", mScene.solver.timeStep, " s is ",
                mScene.solver.timeStep / mRayleigh, " times the Rayleigh step (", mRayleigh,
                " s); contacts will not be resolved (give at most a fraction of it, or rayleigh_fraction)");
    }
    else
        mSoil->SetTimeStepFraction(mScene.solver.rayleighFraction);
    // A run of more than 1e10 steps would take days even at this engine's best (some 1e5 steps/s
    // for a small scene): most likely a time step or an end time typed in the wrong unit.
    const Real steps = mScene.solver.endTime / mSoil->TimeStep();
    if (!mScene.solver.endWheelX && steps > 1e10)
        Log(LogLevel::Warning, mScene.file, ": solver.end_time = ", mScene.solver.endTime,
            " s at a time step of ", mSoil->TimeStep(), " s is ", steps,
            " steps; check both values and their units (s)");

    mColumns = {"time", "kinetic_energy", "contacts"};
    if (mScene.solver.activeRegion.enabled) mColumns.push_back("frozen_fraction");
    for (std::size_t i = 0; i < mScene.particles.size(); ++i)
        if (mScene.particles[i].record)
            for (const char* q : {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz"})
                mColumns.push_back("particle" + std::to_string(i) + "_" + q);
    for (const auto& w : mScene.walls)
        if (w.record)
            for (const char* q : {"fx", "fy", "fz"})
                mColumns.push_back("wall_" + w.name + "_" + q);

    if (!mScene.bodies.empty()) BuildBodies();
    if (mScene.wheel)
    {
        const WheelSpec& ws = *mScene.wheel;
        WheelRigSettings rs;
        rs.radius = ws.radius;
        rs.width = ws.width;
        rs.maxMotorTorque = ws.maxMotorTorque;
        mWheelMesh = LoadWheelMesh(mScene);
        rs.mass = ws.mass;
        if (ws.density > 0 || ws.inertiaFrom == "mesh")
        {
            // The mesh's solid: its volume gives the mass (from a density), its second moments the
            // inertia (scaled to the mass). The body frame must be its centre of mass.
            const MeshMass mm = ComputeMeshMass(mWheelMesh, ws.mesh);
            Require(mm.centerOfMass.norm() < 1e-3 * ws.radius, ws.mesh,
                    ": the wheel mesh's centre of mass is ", mm.centerOfMass.norm(),
                    " m from its origin; the wheel frame must be centred on it");
            if (ws.density > 0) rs.mass = ws.density * mm.volume;
            if (ws.inertiaFrom == "mesh") rs.inertia = rs.mass / mm.volume * mm.inertiaAtCom.diagonal();
        }
        if (ws.inertiaFrom == "given") rs.inertia = ws.inertia;
        rs.start = Vec3(ws.startX, 0.5 * (mScene.bed->lo.y() + mScene.bed->hi.y()),
                        mSurface + ws.radius + ws.clearance);
        if (ws.clearGrains)
            rs.start.z() =
                std::max(rs.start.z(),
                         ClearAxleHeight(mSoil->Particles(), rs.start, ws.radius, ws.width) + ws.clearance);
        // Bullet measures from the axle's start height when asked: the wheel's vertical motion is
        // then resolved to nanometres instead of the 6e-8 m a float has at half a metre.
        mRigid = std::make_unique<RigidWorld>(mScene.gravity, mScene.solver.rigidOriginAtAxle
                                                                  ? Vec3(0, 0, rs.start.z())
                                                                  : mScene.solver.rigidOrigin);
        std::map<std::string, std::string> values(ws.driverSettings.begin(), ws.driverSettings.end());
        auto driver = WheelDrivers(ws).Create(
            ws.driver, PluginSettings(ws.driverWhere + ": wheel.driver.settings", values));
        mRig = std::make_unique<WheelRig>(*mSoil, *mRigid, mWheelMesh, mSoil->Materials().Find(ws.material),
                                          rs, std::move(driver));
        for (const char* q : {"x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"})
            mColumns.push_back(std::string("wheel_") + q);
        for (const char* q : {"net_traction", "gross_traction", "vertical_force", "sinkage", "slip",
                              "motor_torque", "axle_height"})
            mColumns.push_back(q);
    }
    if (mRig)
        mStepper = &mRig->Stepper();
    else
    {
        mOwnStepper = std::make_unique<CoupledStepper>(*mSoil, mBullet.get(), mCoupling.get());
        mStepper = mOwnStepper.get();
    }
    mStepper->AddListener(this);
    mStepper->SetSubsteps(std::size_t(mScene.solver.soilSubsteps));
}

Simulation::~Simulation() = default;

void Simulation::BuildBodies()
{
    const Scene& sc = mScene;
    mRigid = std::make_unique<RigidWorld>(sc.gravity, sc.solver.rigidOrigin);
    if (sc.ground)
    {
        MeshTransform t;
        t.translation = sc.ground->position;
        mRigid->AddStaticMesh(LoadMesh(sc.ground->mesh, t), sc.ground->friction);
    }
    mBodyMeshes.resize(sc.bodies.size());
    for (std::size_t k = 0; k < sc.bodies.size(); ++k)
    {
        const BodySpec& b = sc.bodies[k];
        RigidBodyDesc d;
        d.mass = b.mass;
        d.inertia = b.inertia;
        if (!b.mesh.empty()) mBodyMeshes[k] = LoadMesh(b.mesh);
        if (b.density > 0 || b.inertia.isZero(0))
        {
            // Mass properties of the mesh's solid, scaled to the mass; the body frame must be its COM.
            const MeshMass mm = ComputeMeshMass(mBodyMeshes[k], b.mesh);
            Real reach = 0;
            for (const Vec3& v : mBodyMeshes[k].vertices)
                reach = std::max(reach, v.norm());
            Require(mm.centerOfMass.norm() < 1e-3 * reach, b.mesh, ": body '", b.name,
                    "': the mesh's centre of mass is ", mm.centerOfMass.norm(),
                    " m from its origin; a body's mesh must be given about its centre of mass");
            if (b.density > 0) d.mass = b.density * mm.volume;
            if (b.inertia.isZero(0)) d.inertia = d.mass / mm.volume * mm.inertiaAtCom.diagonal();
        }
        d.position = b.position;
        d.orientation = b.orientation;
        d.velocity = b.velocity;
        d.angularVelocity = b.angularVelocity;
        using ST = CollisionShape::Type;
        d.shape.friction = b.friction;
        if (b.shape == "box") d.shape.type = ST::Box, d.shape.halfExtents = b.halfExtents;
        if (b.shape == "sphere") d.shape.type = ST::Sphere, d.shape.radius = b.radius;
        if (b.shape == "cylinder")
            d.shape.type = ST::Cylinder, d.shape.radius = b.radius, d.shape.halfWidth = b.halfWidth;
        if (b.shape == "convex") d.shape.type = ST::Convex, d.shape.mesh = mBodyMeshes[k];
        mBodies.push_back(mRigid->AddBody(d));
    }
    // Body names were checked when the scene was read.
    auto handle = [&](const std::string& name) -> RigidBodyId
    {
        for (std::size_t k = 0; k < sc.bodies.size(); ++k)
            if (sc.bodies[k].name == name) return mBodies[k];
        Fail(sc.file, ": joints: no body '", name, "'");
    };
    std::optional<RigidBodyId> world; // one static body shared by every joint that names "world"
    for (const JointSpec& j : sc.joints)
    {
        JointDesc d;
        d.type = j.type == "revolute"    ? JointDesc::Type::Revolute
                 : j.type == "prismatic" ? JointDesc::Type::Prismatic
                                         : JointDesc::Type::Fixed;
        if (j.a == "world" && !world)
        {
            RigidBodyDesc w;
            w.motion = BodyMotion::Static;
            world = mRigid->AddBody(w);
        }
        d.a = j.a == "world" ? *world : handle(j.a);
        d.b = handle(j.b);
        d.anchor = j.anchor;
        d.axis = j.axis;
        d.stiffness = j.stiffness;
        d.damping = j.damping;
        mJoints.push_back(mRigid->AddJoint(d));
        mJointA.push_back(d.a);
        mJointB.push_back(d.b);
        std::map<std::string, std::string> values(j.driverSettings.begin(), j.driverSettings.end());
        mJointDrivers.push_back(
            j.driver.empty() ? nullptr
                             : JointDrivers(j).Create(j.driver, PluginSettings(j.driverWhere, values)));
    }
    mBullet = std::make_unique<BulletBodies>(*mRigid);
    mCoupling = std::make_unique<BodyCoupling>(*mSoil, *mBullet);
    mCoupled.assign(sc.bodies.size(), -1);
    for (std::size_t k = 0; k < sc.bodies.size(); ++k)
        if (!sc.bodies[k].soilMaterial.empty())
            mCoupled[k] = int(mCoupling->Couple(mBodies[k], mBodyMeshes[k],
                                                mSoil->Materials().Find(sc.bodies[k].soilMaterial)));

    for (const BodySpec& b : sc.bodies)
    {
        for (const char* q : {"x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"})
            mColumns.push_back("body_" + b.name + "_" + q);
        if (!b.soilMaterial.empty())
        {
            for (const char* q :
                 {"soil_fx", "soil_fy", "soil_fz", "soil_tx", "soil_ty", "soil_tz", "sinkage"})
                mColumns.push_back("body_" + b.name + "_" + q);
            if (!mSurfaceMap.Empty()) mColumns.push_back("body_" + b.name + "_local_sinkage");
            if (b.wheelRadius > 0) mColumns.push_back("body_" + b.name + "_slip");
        }
    }
    for (const JointSpec& j : sc.joints)
        mColumns.push_back("joint_" + j.name + (j.type == "prismatic" ? "_translation" : "_torque"));
    mColumns.push_back("soil_fz_total");
}

void Simulation::OnRigidStep(Real t, Real)
{
    // Drivers command the Bullet step that starts at t, like the wheel rig's.
    for (std::size_t k = 0; k < mJoints.size(); ++k)
        if (mJointDrivers[k])
        {
            const JointCommand c = mJointDrivers[k]->Command(t);
            if (c.torqueMode)
            {
                const Vec3 axis = mRigid->JointAxis(mJoints[k]);
                mRigid->AddExternalWrench(mJointB[k], Vec3::Zero(), c.torque * axis);
                mRigid->AddExternalWrench(mJointA[k], Vec3::Zero(), -c.torque * axis);
            }
            else
                mRigid->SetJointMotor(mJoints[k], c.speed, c.maxTorque);
        }
}

void Simulation::SampleBodies(std::vector<Real>& row) const
{
    Real total = 0;
    const Vec3 up = -mScene.gravity.normalized();
    for (std::size_t k = 0; k < mBodies.size(); ++k)
    {
        const RigidBodyId b = mBodies[k];
        const Vec3 x = mRigid->Position(b), v = mRigid->Velocity(b), w = mRigid->AngularVelocity(b);
        const Quat q = mRigid->Orientation(b);
        row.insert(row.end(), {x.x(), x.y(), x.z(), q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z(), w.x(),
                               w.y(), w.z()});
        if (mCoupled[k] < 0) continue;
        const std::size_t c = std::size_t(mCoupled[k]);
        const Vec3 &f = mCoupling->Force(c), &tq = mCoupling->Torque(c);
        total += f.z();
        const Vec3 low = mCoupling->LowestVertex(c);
        row.insert(row.end(), {f.x(), f.y(), f.z(), tq.x(), tq.y(), tq.z(), mSurface - low.z()});
        if (!mSurfaceMap.Empty())
        {
            // Against the soil's own settled height under the body (NaN off the bed's surface map).
            const Real local = mSurfaceMap.MeanAround(low.x(), low.y(), mLocalRadius) - mSurfaceMapMean;
            row.push_back(mSurface + local - low.z());
        }
        if (mScene.bodies[k].wheelRadius > 0)
        {
            // Slip from the wheel's own motion: 1 - v_forward / (omega r), forward = axle x up.
            Real slip = 0;
            for (std::size_t j = 0; j < mJoints.size(); ++j)
                if (mJointB[j] == b && mScene.joints[j].type == "revolute")
                {
                    const Vec3 axis = mRigid->JointAxis(mJoints[j]);
                    const Real omega = (w - mRigid->AngularVelocity(mJointA[j])).dot(axis);
                    const Real forward = v.dot(axis.cross(up).normalized());
                    slip = omega != 0 ? 1 - forward / (omega * mScene.bodies[k].wheelRadius) : 0.0;
                }
            row.push_back(slip);
        }
    }
    for (std::size_t j = 0; j < mJoints.size(); ++j)
        row.push_back(mScene.joints[j].type == "prismatic" ? mRigid->JointTranslation(mJoints[j])
                                                           : mRigid->JointTorque(mJoints[j]));
    row.push_back(total);
}

void Simulation::OnStepBegin(Real t, Real)
{
    const Real dt = mSoil->TimeStep();
    // Walls with an end time go at the start of the first step that begins at or after it.
    for (std::size_t k = 0; k < mScene.walls.size(); ++k)
        if (mScene.walls[k].until > 0 && t >= mScene.walls[k].until - 0.5 * dt)
            for (std::size_t id : mWallIds[k])
                if (!mSoil->GetWall(id).removed) mSoil->RemoveWall(id);
    if (mScene.bed && !mScene.bed->removeSide.empty() && t >= mScene.bed->removeAt - 0.5 * dt)
    {
        const char* sides[] = {"x_lo", "x_hi", "y_lo", "y_hi"};
        for (std::size_t k = 0; k < 4; ++k)
            if (mScene.bed->removeSide == sides[k] && !mSoil->GetWall(mBinWalls[k]).removed)
                mSoil->RemoveWall(mBinWalls[k]);
    }
}

void Simulation::Step()
{
    mStepper->Step();
}

bool Simulation::Finished() const
{
    if (mSoil->Time() >= mScene.solver.endTime - 0.5 * mSoil->TimeStep()) return true;
    if (mScene.solver.endWheelX && mRig)
        return mRigid->Position(mRig->Wheel()).x() >= *mScene.solver.endWheelX;
    return false;
}

void Simulation::RequireFiniteState() const
{
    mSoil->RequireFiniteState();
    if (!mRigid) return;
    auto check = [&](RigidBodyId b, const std::string& what)
    {
        const Vec3 x = mRigid->Position(b), v = mRigid->Velocity(b), w = mRigid->AngularVelocity(b);
        if (x.allFinite() && v.allFinite() && w.allFinite() && mRigid->Orientation(b).coeffs().allFinite())
            return;
        std::ostringstream s;
        s << "the state became non-finite by the end of step " << mSoil->StepCount()
          << " (t = " << mSoil->Time() << " s): " << what << " has position (" << x.transpose()
          << ") m, velocity (" << v.transpose() << ") m/s, angular velocity (" << w.transpose()
          << ") rad/s; a time step too large for a joint or a contact, or a mass or inertia far out of "
             "range, "
             "blows a run up like this";
        throw NumericalFailure(s.str());
    };
    if (mRig) check(mRig->Wheel(), "the wheel");
    for (std::size_t k = 0; k < mBodies.size(); ++k)
        check(mBodies[k], "body '" + mScene.bodies[k].name + "'");
}

void Simulation::Sample(std::vector<Real>& row) const
{
    row.clear();
    const ParticleStore& P = mSoil->Particles();
    row.push_back(mSoil->Time());
    row.push_back(mSoil->KineticEnergy());
    row.push_back(Real(mSoil->TouchingPairCount() + mSoil->TouchingWallCount()));
    if (mScene.solver.activeRegion.enabled)
        row.push_back(P.ClumpCount() > 0 ? Real(mSoil->Activity().FrozenCount()) / Real(P.ClumpCount())
                                         : 0.0);
    for (std::size_t i = 0; i < mScene.particles.size(); ++i)
        if (mScene.particles[i].record)
            for (const Vec3* v : {&P.position[i], &P.velocity[i], &P.angularVelocity[i], &P.force[i]})
                row.insert(row.end(), {v->x(), v->y(), v->z()});
    for (std::size_t k = 0; k < mScene.walls.size(); ++k)
        if (mScene.walls[k].record)
        {
            Vec3 f = Vec3::Zero();
            for (std::size_t id : mWallIds[k])
                f += mSoil->WallForce(id);
            row.insert(row.end(), {f.x(), f.y(), f.z()});
        }
    if (mCoupling) SampleBodies(row);
    if (mRig)
    {
        const RigidBodyId b = mRig->Wheel();
        const Vec3 x = mRigid->Position(b), v = mRigid->Velocity(b), w = mRigid->AngularVelocity(b);
        const Quat q = mRigid->Orientation(b);
        row.insert(row.end(), {x.x(), x.y(), x.z(), q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z(), w.x(),
                               w.y(), w.z()});
        const WheelMeasurements& m = mRig->Last();
        // Sinkage: the bed surface minus the wheel's lowest point now (m).
        row.insert(row.end(), {m.netTraction, m.grossTraction, m.verticalForce,
                               mSurface - (x.z() - mScene.wheel->radius), m.slip, m.motorTorque, x.z()});
    }
}

std::vector<PlacedMesh> Simulation::Meshes() const
{
    std::vector<PlacedMesh> out;
    const GranularWorld& soil = *mSoil;
    if (mRig)
    {
        const auto& m = dynamic_cast<const MeshWall&>(soil.GetWall(mRig->WallIndex()));
        out.push_back({"wheel", &mWheelMesh, m.Position(), m.Orientation()});
    }
    for (std::size_t k = 0; k < mScene.walls.size(); ++k)
        if (mScene.walls[k].type == "mesh")
        {
            const auto& m = dynamic_cast<const MeshWall&>(soil.GetWall(mWallIds[k][0]));
            out.push_back({mScene.walls[k].name, &m.BodyMesh(), m.Position(), m.Orientation()});
        }
    for (std::size_t k = 0; k < mBodies.size(); ++k)
        if (!mBodyMeshes[k].triangles.empty())
            out.push_back({mScene.bodies[k].name, &mBodyMeshes[k], mRigid->Position(mBodies[k]),
                           mRigid->Orientation(mBodies[k])});
    return out;
}

std::vector<Real> Simulation::SaveCouplingState() const
{
    if (mRig) return mRig->SaveState();
    if (mCoupling) return mCoupling->SaveState();
    return {};
}

void Simulation::LoadCouplingState(const std::vector<Real>& s)
{
    if (mRig) mRig->LoadState(s);
    if (mCoupling) mCoupling->LoadState(s);
}

} // namespace grit
