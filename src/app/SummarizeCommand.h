// grit summarize: a result's window statistics, so no tool re-implements them.
#pragma once

namespace grit
{

int SummarizeMain(int argc, char** argv);

} // namespace grit
