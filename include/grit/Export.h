// What the grit library exports: the public API only (every other symbol is hidden).
#pragma once

#if defined(GRIT_BUILDING_LIBRARY) || !defined(GRIT_STATIC_LIBRARY)
#define GRIT_API __attribute__((visibility("default")))
#else
#define GRIT_API
#endif
