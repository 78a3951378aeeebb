#include "scene/Simulation.h"

#include "BuiltinDrivers.h"
#include "core/Error.h"
#include "rigid/MeshImport.h"
#include "rigid/MeshMass.h"
#include "scene/BedFactory.h"
#include "scene/SceneBuild.h"

#include <map>

namespace grit
{

Simulation::Simulation(const Scene& scene, const std::function<void(const std::string&)>& progress)
    : mScene(scene), mSoil(std::make_unique<GranularWorld>(MakeWorldSettings(scene)))
{
    ConfigureSoil(mScene, *mSoil);
    mWallIds = AddSceneWalls(mScene, *mSoil);
    // Listed particles come first, so particle i of the scene is clump i.
    AddSceneParticles(mScene, *mSoil);
    if (mScene.bed)
    {
        mBed = std::make_unique<SavedBed>(ObtainBed(mScene, progress));
        PlaceBed(mScene, *mBed, *mSoil);
        for (auto& w : MakeBoxWalls(mScene.bed->lo,
                                    Vec3(mScene.bed->hi.x(), mScene.bed->hi.y(), mScene.bed->hi.z() + 10.0),
                                    mSoil->Materials().Find(mScene.bed->wallMaterial), false))
            mBinWalls.push_back(mSoil->AddWall(std::move(w)));
        mSurface = mBed->surface;
    }
    mRayleigh = mSoil->RayleighTimeStep();
    if (mScene.solver.timeStep > 0)
        mSoil->SetTimeStep(mScene.solver.timeStep);
    else
        mSoil->SetTimeStepFraction(mScene.solver.rayleighFraction);

    mColumns = {"time", "kinetic_energy", "contacts"};
    for (std::size_t i = 0; i < mScene.particles.size(); ++i)
        if (mScene.particles[i].record)
            for (const char* q : {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz"})
                mColumns.push_back("particle" + std::to_string(i) + "_" + q);
    for (const auto& w : mScene.walls)
        if (w.record)
            for (const char* q : {"fx", "fy", "fz"})
                mColumns.push_back("wall_" + w.name + "_" + q);

    if (mScene.wheel)
    {
        const WheelSpec& ws = *mScene.wheel;
        mRigid = std::make_unique<RigidWorld>(mScene.gravity);
        WheelRigSettings rs;
        rs.radius = ws.radius;
        rs.width = ws.width;
        rs.maxMotorTorque = ws.maxMotorTorque;
        mWheelMesh = LoadMesh(ws.mesh);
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
        std::map<std::string, std::string> values(ws.driverSettings.begin(), ws.driverSettings.end());
        auto driver = MakeBuiltinDriverRegistry().Create(
            ws.driver, PluginSettings(ws.driverWhere + ": wheel.driver.settings", values));
        mRig = std::make_unique<WheelRig>(*mSoil, *mRigid, mWheelMesh, mSoil->Materials().Find(ws.material),
                                          rs, std::move(driver));
        for (const char* q : {"x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"})
            mColumns.push_back(std::string("wheel_") + q);
        for (const char* q : {"net_traction", "gross_traction", "vertical_force", "sinkage", "slip",
                              "motor_torque", "axle_height"})
            mColumns.push_back(q);
    }
}

Simulation::~Simulation() = default;

void Simulation::Step()
{
    // Walls with an end time go at the start of the first step that begins at or after it.
    for (std::size_t k = 0; k < mScene.walls.size(); ++k)
        if (mScene.walls[k].until > 0 && mSoil->Time() >= mScene.walls[k].until - 0.5 * mSoil->TimeStep())
            for (std::size_t id : mWallIds[k])
                if (!mSoil->GetWall(id).removed) mSoil->RemoveWall(id);
    if (mScene.bed && !mScene.bed->removeSide.empty() &&
        mSoil->Time() >= mScene.bed->removeAt - 0.5 * mSoil->TimeStep())
    {
        const char* sides[] = {"x_lo", "x_hi", "y_lo", "y_hi"};
        for (std::size_t k = 0; k < 4; ++k)
            if (mScene.bed->removeSide == sides[k] && !mSoil->GetWall(mBinWalls[k]).removed)
                mSoil->RemoveWall(mBinWalls[k]);
    }
    if (mRig)
        mRig->Step();
    else
        mSoil->Step(1);
}

bool Simulation::Finished() const
{
    if (mSoil->Time() >= mScene.solver.endTime - 0.5 * mSoil->TimeStep()) return true;
    if (mScene.solver.endWheelX && mRig)
        return mRigid->Position(mRig->Wheel()).x() >= *mScene.solver.endWheelX;
    return false;
}

void Simulation::Sample(std::vector<Real>& row) const
{
    row.clear();
    const ParticleStore& P = mSoil->Particles();
    row.push_back(mSoil->Time());
    row.push_back(mSoil->KineticEnergy());
    row.push_back(Real(mSoil->TouchingPairCount() + mSoil->TouchingWallCount()));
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
    if (mRig)
    {
        const BodyHandle b = mRig->Wheel();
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

std::vector<Simulation::DrawnMesh> Simulation::Meshes() const
{
    std::vector<DrawnMesh> out;
    if (mRig) out.push_back({"wheel", &mWheelMesh, mRig->WallIndex()});
    for (std::size_t k = 0; k < mScene.walls.size(); ++k)
        if (mScene.walls[k].type == "mesh")
        {
            auto* m =
                dynamic_cast<const MeshWall*>(&const_cast<GranularWorld&>(*mSoil).GetWall(mWallIds[k][0]));
            if (m) out.push_back({mScene.walls[k].name, &m->BodyMesh(), mWallIds[k][0]});
        }
    return out;
}

} // namespace grit
