// Golden files for every built-in contact model: one contact driven through a fixed scripted history
// (loading, tangential reversals, sliding, separation, JKR attraction across the gap) and every output of
// every step compared with tests/golden/contact/<model>.csv. The analytic tests prove the laws; these catch
// any change of a model's numbers, intended or not. Regenerate on purpose only, with tools/regen_golden (it
// sets GRIT_WRITE_GOLDEN=1, and this test then writes the files instead of comparing).
#include "../granular/Helpers.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace grit;
using namespace grit::test;

namespace
{
struct GoldenCase
{
    const char* file;  // under tests/golden/contact/
    const char* model; // registered name
    std::map<std::string, std::string> settings;
};

const GoldenCase kCases[] = {
    {"hertz_mindlin.csv", "hertz_mindlin", {}},
    {"hertz_mindlin_clip.csv", "hertz_mindlin", {{"normal_tension", "clip"}}},
    {"hertz_mindlin_jkr.csv", "hertz_mindlin_jkr", {}},
};

constexpr int kSteps = 80;
constexpr Real kDt = 1e-5; // s

// One row per step: step, overlap (m), force x y z (N), rolling load (N), touching, history...
std::vector<std::vector<Real>> Run(const ContactModel& model)
{
    MaterialTable t;
    const MaterialId m = t.Add(Elastic("sand", 2.5e7, 0.25, 3300));
    // GEMM 1308-like pair with rolling friction, so every output is exercised; gamma only acts in JKR.
    t.SetPair(m, m, Pair(0.35, 0.68, 0.05, 9.0));
    const PairCoeffs c = t.Pair(m, m);
    const Real Rstar = 4.75e-3, mstar = 0.012; // m, kg
    const int H = model.HistorySize();
    std::vector<Real> hist(std::size_t(H), 0.0);
    std::vector<std::vector<Real>> rows;
    for (int k = 0; k < kSteps; ++k)
    {
        // Overlap rises to 20 um, then opens to a 60 um gap, past JKR's reach for this pair (33 um):
        // the JKR attraction acts across the gap until delta_c. The normal tilts slowly; the tangential
        // velocity turns and reverses, so the spring loads, slides at the Coulomb limit and unloads.
        const Real delta = 2e-5 * std::sin(kPi * k / 50.0) - (k > 50 ? 1.5e-6 * (k - 50) : 0.0);
        const Real th = 0.01 * k;
        const Vec3 n(std::sin(th), 0, std::cos(th));
        const Vec3 tangent1(std::cos(th), 0, -std::sin(th)), tangent2 = Vec3::UnitY();
        const Vec3 v = -0.05 * std::cos(kPi * k / 50.0) * n + 0.03 * std::cos(0.2 * k) * tangent1 +
                       0.02 * std::sin(0.15 * k) * tangent2;
        // The mid-step velocity the spring advances with differs from the predicted one the dampers see.
        const Vec3 vs = v + 0.004 * std::sin(0.3 * k) * tangent1;
        const OneContact r = ComputeOne(model, c, delta, n, v, Rstar, mstar, kDt, hist.data(), &vs);
        std::vector<Real> row = {Real(k),     delta,         r.force.x(),     r.force.y(),
                                 r.force.z(), r.rollingLoad, Real(r.touching)};
        row.insert(row.end(), hist.begin(), hist.end());
        rows.push_back(row);
    }
    return rows;
}

std::string GoldenPath(const char* file)
{
    return std::string(GRIT_SOURCE_DIR) + "/tests/golden/contact/" + file;
}

std::vector<std::vector<Real>> Read(const std::string& path)
{
    std::ifstream in(path);
    if (!in) FAIL("cannot read golden file " << path << " (regenerate with tools/regen_golden)");
    std::vector<std::vector<Real>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::vector<Real> row;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ','))
            row.push_back(std::strtod(cell.c_str(), nullptr));
        rows.push_back(row);
    }
    return rows;
}

void Write(const std::string& path, const GoldenCase& gc, const std::vector<std::vector<Real>>& rows, int H)
{
    std::ofstream out(path);
    if (!out) FAIL("cannot write golden file " << path);
    out << "# golden output of contact model '" << gc.model << "'";
    for (const auto& [k, v] : gc.settings)
        out << " " << k << "=" << v;
    out << "; written by tools/regen_golden (tests/unit/plugins/TestContactGolden.cpp)\n";
    out << "# step,overlap_m,fx_N,fy_N,fz_N,rolling_load_N,touching";
    for (int h = 0; h < H; ++h)
        out << ",history" << h;
    out << "\n";
    char buf[64];
    for (const auto& row : rows)
    {
        for (std::size_t q = 0; q < row.size(); ++q)
        {
            std::snprintf(buf, sizeof buf, "%.17g", row[q]);
            out << (q ? "," : "") << buf;
        }
        out << "\n";
    }
}
} // namespace

TEST_CASE("Every built-in contact model reproduces its golden file", "[golden]")
{
    const bool write = std::getenv("GRIT_WRITE_GOLDEN") != nullptr;
    const ContactModelRegistry registry = MakeBuiltinRegistry();
    for (const GoldenCase& gc : kCases)
    {
        SECTION(gc.file)
        {
            const auto model = registry.Create(gc.model, PluginSettings("golden", gc.settings));
            const auto rows = Run(*model);
            if (write)
            {
                Write(GoldenPath(gc.file), gc, rows, model->HistorySize());
                WARN("wrote " << GoldenPath(gc.file));
                continue;
            }
            const auto want = Read(GoldenPath(gc.file));
            REQUIRE(want.size() == rows.size());
            // Each column is compared at 1e-10 of its own largest magnitude: tight enough that any
            // change to a law shows, loose enough for another compiler's last bits.
            std::vector<Real> scale(rows[0].size(), 0.0);
            for (const auto& r : want)
            {
                REQUIRE(r.size() == scale.size());
                for (std::size_t q = 0; q < r.size(); ++q)
                    scale[q] = std::max(scale[q], std::abs(r[q]));
            }
            int touchingSteps = 0;
            for (std::size_t k = 0; k < rows.size(); ++k)
            {
                touchingSteps += rows[k][6] != 0;
                for (std::size_t q = 0; q < scale.size(); ++q)
                {
                    INFO(gc.file << " step " << k << " column " << q);
                    CHECK(std::abs(rows[k][q] - want[k][q]) <= 1e-10 * scale[q]);
                }
            }
            // The script must have exercised contact and its end, or the file proves little.
            CHECK(touchingSteps > 20);
            CHECK(touchingSteps < kSteps);
        }
    }
}
