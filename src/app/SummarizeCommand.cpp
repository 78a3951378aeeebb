#include "SummarizeCommand.h"

#include "SceneCommands.h"
#include "core/Error.h"
#include "core/NumberText.h"
#include "io/H5.h"
#include "io/Units.h"
#include "scene/Results.h"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace grit
{
namespace
{

const char* kHelp =
    "usage: grit summarize RESULT.h5 [--window BY LO HI]\n"
    "  Mean, standard deviation, standard error of the mean (batch means, 10 blocks) and sample\n"
    "  count of every timeseries column over a window, as the run's own summary computes them: the\n"
    "  records whose column BY (time s, wheel_x m, any column) lies in [LO, HI]. Without --window,\n"
    "  the run's summary window. Prints a tab-separated table (quantity, unit, mean, std, sem,\n"
    "  samples) after one comment line naming the window. SI units. Exit 3 for a file that is not\n"
    "  a result or a window column it lacks.";

std::vector<std::string> Split(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        out.push_back(item);
    return out;
}

} // namespace

int SummarizeMain(int argc, char** argv)
{
    std::string path;
    SummaryWindow w;
    bool given = false;
    for (int k = 2; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (a == "--help" || a == "-h")
        {
            std::puts(kHelp);
            return kExitOk;
        }
        if (a == "--window")
        {
            if (k + 3 >= argc)
            {
                std::fprintf(stderr, "grit summarize: --window needs BY LO HI (see grit summarize --help)\n");
                return kExitUsage;
            }
            w.by = argv[++k];
            const std::string lo = argv[++k], hi = argv[++k];
            std::string why;
            if (!ParseNumberText(lo, w.lo, &why) || !ParseNumberText(hi, w.hi, &why) || !(w.lo <= w.hi))
            {
                std::fprintf(stderr, "grit summarize: --window %s %s %s: expected two numbers LO <= HI %s\n",
                             w.by.c_str(), lo.c_str(), hi.c_str(), why.c_str());
                return kExitUsage;
            }
            given = true;
        }
        else if (!a.empty() && a[0] == '-')
        {
            std::fprintf(stderr, "grit summarize: unknown option '%s' (see grit summarize --help)\n",
                         a.c_str());
            return kExitUsage;
        }
        else if (path.empty())
            path = a;
        else
        {
            std::fprintf(stderr, "grit summarize: one result file, got '%s' too\n", a.c_str());
            return kExitUsage;
        }
    }
    if (path.empty())
    {
        std::fprintf(stderr, "grit summarize: expected a result file (see grit summarize --help)\n");
        return kExitUsage;
    }
    try
    {
        h5::File f(path, h5::Mode::ReadOnly);
        Require(h5::Exists(f.Id(), "timeseries"), path, ": no timeseries: not a grit result");
        const std::string columns = h5::GetAttrString(h5::OpenGroup(f.Id(), "timeseries").Id(), "columns");
        const Table t = ReadTimeseries(f, Split(columns));
        const std::size_t n = t.rows.size();
        if (!given && h5::Exists(f.Id(), "summary"))
        {
            h5::Handle s = h5::OpenGroup(f.Id(), "summary");
            if (h5::HasAttr(s.Id(), "window_by"))
            {
                w.by = h5::GetAttrString(s.Id(), "window_by");
                w.lo = h5::GetAttrReal(s.Id(), "window_lo");
                w.hi = h5::GetAttrReal(s.Id(), "window_hi");
            }
        }
        Require(t.Column(w.by) >= 0, path, ": --window ", w.by,
                ": no such timeseries column (columns: ", columns, ")");
        const std::vector<SummaryEntry> entries = SummarizeColumns(t, t.columns, w);
        std::printf("# %s: %s in [%.10g, %.10g] %s, %zu records of %zu\n", path.c_str(), w.by.c_str(), w.lo,
                    w.hi, ColumnUnit(w.by).c_str(), entries.empty() ? std::size_t(0) : entries[0].samples, n);
        std::printf("quantity\tunit\tmean\tstd\tsem\tsamples\n");
        for (const auto& e : entries)
        {
            std::string unit = "?";
            try
            {
                unit = ColumnUnit(e.quantity);
            }
            catch (const GritError&)
            {
            }
            std::printf("%s\t%s\t%.17g\t%.17g\t%.17g\t%zu\n", e.quantity.c_str(), unit.c_str(), e.mean, e.std,
                        e.sem, e.samples);
        }
        return kExitOk;
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "grit summarize: %s\n", e.what());
        return kExitInput;
    }
}

} // namespace grit
