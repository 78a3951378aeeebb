#include "scene/RunEstimate.h"

#include "core/Error.h"
#include "granular/BedFill.h"
#include "granular/World.h"
#include "scene/BedFactory.h"
#include "scene/SceneBuild.h"

#include <algorithm>
#include <filesystem>

namespace grit
{

RunEstimate EstimateRun(const Scene& s)
{
    RunEstimate e;
    // Materials, templates and particles only: the Rayleigh step needs no contact model.
    GranularWorld w(MakeWorldSettings(s));
    AddSceneMaterials(s, w);
    AddSceneParticles(s, w);
    e.clumps = w.Particles().ClumpCount();
    e.spheres = w.Particles().SphereCount();
    if (s.bed)
    {
        const BedSpec& b = *s.bed;
        const TemplateId t = TemplateIndex(s, b.templateName);
        const std::size_t perClump = s.templates[t].spheres.size();
        Real smallest = 1;
        std::size_t clumps = 0;
        if (std::filesystem::exists(b.file))
        {
            try
            {
                const SavedBed bed = LoadSceneBed(s, "rebuild it with grit bed --force");
                clumps = bed.position.size();
                if (!bed.scale.empty()) smallest = *std::min_element(bed.scale.begin(), bed.scale.end());
                e.bedFromFile = true;
            }
            catch (const GritError& x)
            {
                e.bedRefused = x.what(); // a run refuses it too; estimated as a bed still to build
            }
        }
        if (!e.bedFromFile)
        {
            const LatticeFill fill = FirstLayerFill(s);
            const auto n = LatticeShape(fill, w.Template(t));
            clumps = std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]) * std::size_t(b.layers) *
                     std::size_t(b.blocks);
            smallest = fill.scale.scales.empty()
                           ? fill.scale.minScale
                           : *std::min_element(fill.scale.scales.begin(), fill.scale.scales.end());
        }
        e.clumps += clumps;
        e.spheres += clumps * perClump;
        // One clump of the bed's smallest scale stands for the bed in the Rayleigh step.
        w.AddClump(t, Vec3(0, 0, 1e6), Quat::Identity(), smallest, w.Materials().Find(b.material));
    }
    if (w.Particles().SphereCount() > 0) e.rayleighStep = w.RayleighTimeStep();
    e.timeStep = s.solver.timeStep > 0 ? s.solver.timeStep : s.solver.rayleighFraction * e.rayleighStep;
    if (!s.solver.endWheelX && e.timeStep > 0) e.steps = s.solver.endTime / e.timeStep;
    // Peak memory measured on the benchmark beds: about 1.6 kB per one-sphere particle and 2.5 kB
    // per two-sphere clump (docs/performance.md), i.e. 0.7 kB per clump and 0.9 kB per sphere.
    e.memoryBytes = 700.0 * Real(e.clumps) + 900.0 * Real(e.spheres);
    return e;
}

} // namespace grit
