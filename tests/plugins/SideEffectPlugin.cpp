// A plugin library whose loading has a visible effect: its constructor writes the file named by
// GRIT_TEST_SIDE_EFFECT. `grit check` must not run it (the tests look for the file).
#include <grit/Plugin.h>

#include <cstdio>
#include <cstdlib>

namespace
{
[[gnu::constructor]] void OnLoad()
{
    if (const char* path = std::getenv("GRIT_TEST_SIDE_EFFECT"))
        if (std::FILE* f = std::fopen(path, "w"))
        {
            std::fputs("loaded\n", f);
            std::fclose(f);
        }
}
// A model that exerts no force: the library must register something to load.
void* Create(const grit_plugin_host*, const grit_settings*)
{
    return std::malloc(1);
}
void Destroy(void* m)
{
    std::free(m);
}
int History(const void*)
{
    return 0;
}
double Range(const void*, const grit_pair_coeffs*, double)
{
    return 0;
}
void Compute(const void*, const grit_contact_batch* b)
{
    for (std::size_t c = 0; c < b->count; ++c)
    {
        b->force[3 * c] = b->force[3 * c + 1] = b->force[3 * c + 2] = 0;
        b->rolling_load[c] = 0;
        b->touching[c] = 0;
    }
}
} // namespace

extern "C" GRIT_PLUGIN_ENTRY int grit_plugin_entry(const grit_plugin_host* host)
{
    if (host->abi != GRIT_PLUGIN_ABI) return 1;
    const grit_contact_model_type type = {
        "test_side_effect", "no force", Create, Destroy, History, Range, Compute};
    return host->register_contact_model(host->registry, &type);
}
