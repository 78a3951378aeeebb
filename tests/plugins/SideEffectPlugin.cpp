// A plugin library whose loading has a visible effect: its constructor writes the file named by
// GRIT_TEST_SIDE_EFFECT. `grit check` must not run it (the tests look for the file).
#include "granular/ContactModelRegistry.h"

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
} // namespace

extern "C" int grit_register_plugins(int abi, grit::ContactModelRegistry*)
{
    return abi == grit::kPluginAbiVersion ? 0 : 1;
}
