// The same scene gives bitwise identical state at any thread count.
#include "Helpers.h"
#include "core/Parallel.h"
#include "granular/BedFill.h"
#include "granular/Gemm.h"
#include "granular/MeshWall.h"

#include <catch2/catch.hpp>

using namespace grit;
using namespace grit::test;

namespace
{
// Fills [0, hi] (m) with up to `count` clumps of template t at speeds up to 0.2 m/s and sets the model.
void FillAndPrepare(GranularWorld& w, TemplateId t, MaterialId m, const Vec3& hi, std::size_t count,
                    const std::string& model)
{
    LatticeFill f;
    f.lo = Vec3(0, 0, 0);
    f.hi = hi;
    f.count = count;
    f.templateId = t;
    f.material = m;
    f.scale = ScaleDistribution::Normal(0.05, 0.9, 1.1);
    f.velocity = 0.2;
    FillLattice(w, f);
    w.SetContactModel(MakeBuiltinRegistry().Create(model, {}));
    w.SetTimeStepFraction(0.25);
}

std::uint64_t SettleHash(int threads, bool periodic, const std::string& material, bool active = false)
{
    SetThreadCount(threads);
    WorldSettings ws;
    if (active)
    {
        // Bounds loose enough that clumps freeze and wake all through the settling.
        ws.activeRegion.enabled = true;
        ws.activeRegion.restSpeed = 0.3;
        ws.activeRegion.restForce = 0.5; // a clump in free fall (a = g) stays awake
        ws.activeRegion.restTime = 0;
    }
    if (periodic)
    {
        ws.domain.periodic[0] = true;
        ws.domain.lo = Vec3(0, 0, 0);
        ws.domain.hi = Vec3(0.4, 0, 0);
    }
    GranularWorld w(ws);
    const GemmIds ids = AddGemm(w.Materials(), material);
    const TemplateId t = w.AddTemplate(MakeSphereChainTemplate("gemm", 2, 0.006, 0.3747));
    for (auto& wall : MakeBoxWalls(Vec3(0, 0, 0), Vec3(0.4, 0.25, 0.6), ids.geometry, false))
        if (!periodic || std::abs(static_cast<PlaneWall&>(*wall).Normal().x()) < 0.5)
            w.AddWall(std::move(wall));
    FillAndPrepare(w, t, ids.particle, Vec3(0.4, 0.25, 0.6), 2500,
                   FindGemm(material).jkr ? "hertz_mindlin_jkr" : "hertz_mindlin");
    REQUIRE(w.Particles().ClumpCount() >= 2000);
    // Long enough for the lowest lattice rows to land and pile up: the hash covers hundreds of contacts.
    w.Step(2000);
    REQUIRE(w.TouchingPairCount() + w.TouchingWallCount() > 300);
    if (active) REQUIRE(w.Activity().FrozenClumpSteps() > 20000);
    return w.StateHash() ^ (active ? w.Activity().FrozenClumpSteps() : 0);
}
} // namespace

TEST_CASE("Settling bed of 2000+ clumps: same state hash at 1, 2 and 3 threads", "[determinism]")
{
    const int saved = GetThreadCount();
    for (const auto& [periodic, material] :
         {std::pair{false, std::string("1636")}, std::pair{true, std::string("1308")}})
    {
        INFO("periodic " << periodic << ", material " << material);
        const std::uint64_t h1 = SettleHash(1, periodic, material);
        CHECK(SettleHash(2, periodic, material) == h1);
        CHECK(SettleHash(3, periodic, material) == h1);
    }
    SetThreadCount(saved);
}

TEST_CASE("A settling bed with clumps freezing and waking (active region): same state hash at 1 and 2 "
          "threads",
          "[determinism][active]")
{
    const int saved = GetThreadCount();
    const std::uint64_t h1 = SettleHash(1, false, "1311", true);
    CHECK(SettleHash(2, false, "1311", true) == h1);
    SetThreadCount(saved);
}

TEST_CASE("A bed settling into a triangle-mesh box: same state hash at 1 and 2 threads", "[determinism]")
{
    auto run = [](int threads)
    {
        SetThreadCount(threads);
        GranularWorld w;
        const GemmIds ids = AddGemm(w.Materials(), "1311");
        const TemplateId t = w.AddTemplate(MakeSphereChainTemplate("gemm", 2, 0.006, 0.3747));
        // An open box of 10 triangles with inward normals, 1.6 x 1.0 m, 0.2 m high: wide enough that
        // the wall-contact loops run on several threads.
        TriangleMesh box;
        box.vertices = {{0, 0, 0},   {1.6, 0, 0},   {1.6, 1.0, 0},   {0, 1.0, 0},
                        {0, 0, 0.2}, {1.6, 0, 0.2}, {1.6, 1.0, 0.2}, {0, 1.0, 0.2}};
        box.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 1}, {3, 2, 6},
                         {3, 6, 7}, {0, 3, 7}, {0, 7, 4}, {1, 5, 6}, {1, 6, 2}};
        w.AddWall(std::make_unique<MeshWall>(box, ids.geometry));
        FillAndPrepare(w, t, ids.particle, Vec3(1.6, 1.0, 0.2), 3000, "hertz_mindlin");
        REQUIRE(w.Particles().ClumpCount() == 3000);
        w.Step(2000);
        REQUIRE(w.WallContacts().Size() > 2048);
        REQUIRE(w.TouchingWallCount() > 1000);
        return w.StateHash();
    };
    const int saved = GetThreadCount();
    const std::uint64_t h1 = run(1);
    CHECK(run(2) == h1);
    SetThreadCount(saved);
}
