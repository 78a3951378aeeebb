// grit's public API in one include: the soil a host drives (Soil.h), meshes (Mesh.h), whole-scene
// runs (Run.h), the version (Version.h). Contact-model plugins include grit/Plugin.h instead.
#pragma once

#include "grit/Mesh.h"
#include "grit/Run.h"
#include "grit/Soil.h"
#include "grit/Types.h"
#include "grit/Version.h"
