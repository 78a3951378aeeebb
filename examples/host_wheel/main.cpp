// A host that owns a wheel's motion and uses grit only as the soil, as a multibody code drives a
// co-simulation terrain node: each host step it tells the soil where the wheel is and how it
// moves, advances the soil over the host step (several soil steps), reads the soil's wrench on the
// wheel and integrates the wheel's own equations of motion with it.
//
// The wheel (the rover wheel mesh at half size: D = 0.1 m, W = 0.04 m) carries a load W, rolls
// along x at a set speed and slip, and is free to sink. Once it has settled, the soil's mean
// vertical force equals the load (the host's momentum balance): `load_balance` is their ratio.
//
// usage: host_wheel WHEEL_MESH [seconds]
#include <grit/grit.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv)
{
    if (argc < 2)
    {
        std::fprintf(stderr, "usage: host_wheel WHEEL_MESH [seconds]\n");
        return 2;
    }
    const double roll = argc > 2 ? std::atof(argv[2]) : 1.0; // s of rolling
    try
    {
        std::printf("grit %s (compiled against %s)\n", grit::LibraryVersion(), GRIT_VERSION_STRING);
        grit::SoilSettings settings;
        settings.threads = 1;
        grit::Soil soil(settings);
        const auto sand = soil.AddMaterial({"sand", 2500, 1e7, 0.3});
        const auto steel = soil.AddMaterial({"wheel", 0, 0, 0, true});
        soil.SetPair(sand, sand, {0.5, 0.5, 0.1, 0});
        soil.SetPair(sand, steel, {0.5, 0.5, 0.05, 0});

        // A bin 0.4 x 0.08 m with a floor and four walls, filled with spheres of r = 4 mm +- 10 %.
        const double L = 0.4, B = 0.08, r = 0.004;
        soil.AddPlane({0, 0, 0}, {0, 0, 1}, steel);
        soil.AddPlane({0, 0, 0}, {1, 0, 0}, steel);
        soil.AddPlane({L, 0, 0}, {-1, 0, 0}, steel);
        soil.AddPlane({0, 0, 0}, {0, 1, 0}, steel);
        soil.AddPlane({0, B, 0}, {0, -1, 0}, steel);
        std::uint32_t seed = 12345;
        const auto uniform = [&seed] { return (seed = seed * 1664525u + 1013904223u) / 4294967296.0; };
        grit::TemplateHandle sizes[5];
        for (int k = 0; k < 5; ++k)
            sizes[k] = soil.AddSphereTemplate(r * (0.9 + 0.05 * k));
        const double pitch = 2.4 * r;
        for (int iz = 0; iz < 10; ++iz)
            for (int iy = 0; iy < int(B / pitch); ++iy)
                for (int ix = 0; ix < int(L / pitch); ++ix)
                    soil.AddParticle(sizes[int(5 * uniform())], sand,
                                     {(ix + 0.5 + 0.05 * uniform()) * pitch,
                                      (iy + 0.5 + 0.05 * uniform()) * pitch, (iz + 0.6) * pitch});
        std::printf("particles %zu, soil time step %.3e s\n", soil.ParticleCount(), soil.TimeStep());
        soil.Advance(0.4); // settle

        double surface = 0;
        const grit::ParticleState p = soil.Particles();
        for (std::size_t s = 0; s < p.sphereRadius.size(); ++s)
            surface = std::fmax(surface, p.spherePosition[s].z + p.sphereRadius[s]);
        std::printf("settled: kinetic energy %.3e J, top of the bed %.4f m\n", soil.KineticEnergy(), surface);

        // The wheel: the host's body. Mass 0.51 kg (load 5 N), speed 0.05 m/s, slip 0.2.
        const double R = 0.05, mass = 0.51, g = 9.81, load = mass * g, speed = 0.05, slip = 0.2;
        const grit::BodyHandle wheel = soil.AddBody(grit::ReadMesh(argv[1], 0.5), steel);
        grit::BodyState w;
        w.position = {0.1, 0.5 * B, surface + R};
        w.velocity = {speed, 0, 0};
        w.angularVelocity = {0, speed / (R * (1 - slip)), 0};
        const int substeps = 10;
        const double h = substeps * soil.TimeStep(); // the host's step
        double fzSum = 0, fxSum = 0, t = 0, samples = 0;
        for (; t < roll; t += h)
        {
            soil.SetBodyState(wheel, w);
            soil.Advance(h);
            const grit::Wrench f = soil.BodyWrench(wheel);
            w = soil.GetBodyState(wheel);               // moved on over the step at its velocity
            w.velocity.z += (f.force.z / mass - g) * h; // the host's own dynamics: free to sink
            if (t > 0.5 * roll) fzSum += f.force.z, fxSum += f.force.x, samples += 1;
        }
        const double sinkage = surface + R - w.position.z;
        std::printf(
            "rolled %.3f m: mean soil force Fz %.4f N on a load of %.4f N, Fx %.4f N, sinkage %.4f m\n",
            w.position.x - 0.1, fzSum / samples, load, fxSum / samples, sinkage);
        std::printf("load_balance %.5f\n", fzSum / samples / load);
        return 0;
    }
    catch (const grit::Error& e)
    {
        std::fprintf(stderr, "host_wheel: %s\n", e.what());
        return 1;
    }
}
