// A wall moving onto resting particles is seen in time: the neighbour lists are rebuilt when the
// wall's motion and the particles' together use up the skin, not only when the particles move.
#include "Helpers.h"
#include "granular/MeshWall.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

TEST_CASE("A mesh plate lowered onto resting spheres meets them, however still they are", "[wall][mesh]")
{
    for (const Real speed : {0.05, 0.5}) // m/s
    {
        const Real r = 0.01, dt = 1e-5;
        Scene s = MakeScene(r); // no gravity: the spheres do not move until touched
        GranularWorld& w = *s.world;
        const MaterialId m = w.Materials().Add(Elastic("m", 1e7, 0.3, 2500));
        w.Materials().SetPair(m, m, Pair(0.5, 0.3));
        for (int k = 0; k < 3; ++k)
            w.AddClump(s.sphere, Vec3(0.03 * k, 0, r), Quat::Identity(), 1, m);
        // A square plate facing down, starting 5 cm above the sphere tops.
        TriangleMesh plate;
        plate.vertices = {Vec3(-0.2, -0.2, 0), Vec3(0.2, -0.2, 0), Vec3(0.2, 0.2, 0), Vec3(-0.2, 0.2, 0)};
        plate.triangles = {{0, 2, 1}, {0, 3, 2}};
        auto mesh = std::make_unique<MeshWall>(plate, m);
        MeshWall* p = mesh.get();
        Real z = 2 * r + 0.05;
        p->SetPose(Vec3(0, 0, z), Quat::Identity());
        p->ResetMotion();
        const std::size_t wall = w.AddWall(std::move(mesh));
        w.SetContactModel(HertzMindlin());
        w.SetTimeStep(dt);
        // Lower it until it is 0.1 mm into the spheres, moving it each step like a coupled body.
        while (z > 2 * r - 1e-4)
        {
            z -= speed * dt;
            p->SetPose(Vec3(0, 0, z), Quat::Identity(), Vec3(0, 0, -speed));
            w.Step(1);
        }
        INFO("plate speed " << speed << " m/s");
        CHECK(w.TouchingWallCount() == 3);
        CHECK(w.WallForce(wall).z() > 0); // the spheres push the plate up
    }
}
