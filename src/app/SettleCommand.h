// `grit settle`: the granular engine alone, on a settling bed.
#pragma once

namespace grit
{
int SettleMain(int argc, char** argv);
} // namespace grit
