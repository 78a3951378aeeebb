#include "scene/Results.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace grit
{

int Table::Column(const std::string& name) const
{
    for (std::size_t k = 0; k < columns.size(); ++k)
        if (columns[k] == name) return int(k);
    return -1;
}

namespace
{
// Rows inside [lo, hi] of the window column ("time" or "wheel_x").
std::vector<std::size_t> WindowRows(const Table& t, const std::string& by, Real lo, Real hi)
{
    const int c = t.Column(by);
    std::vector<std::size_t> rows;
    if (c < 0) return rows;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (t.rows[r][c] >= lo && t.rows[r][c] <= hi) rows.push_back(r);
    return rows;
}

constexpr std::size_t kBatches = 10;

// Standard error of the mean of consecutive values by batch means: kBatches blocks of equal length
// (the remainder left out), which allows for the records' correlation over less than a block; NaN
// with fewer than 2 kBatches values (as tools/study_stats.py's batch_sem).
Real BatchSem(const std::vector<Real>& v)
{
    if (v.size() < 2 * kBatches) return std::numeric_limits<Real>::quiet_NaN();
    const std::size_t n = v.size() / kBatches;
    Real means[kBatches], mu = 0;
    for (std::size_t b = 0; b < kBatches; ++b)
    {
        Real sum = 0;
        for (std::size_t k = b * n; k < (b + 1) * n; ++k)
            sum += v[k];
        means[b] = sum / Real(n);
        mu += means[b];
    }
    mu /= Real(kBatches);
    Real var = 0;
    for (Real m : means)
        var += (m - mu) * (m - mu);
    return std::sqrt(var / Real(kBatches - 1) / Real(kBatches));
}

// Mean and standard deviation over the rows' finite values (a body's local sinkage is NaN while it
// is off the bed); `samples` receives how many there were (none: NaN). All finite: the plain sums,
// in row order.
void MeanStd(const Table& t, int c, const std::vector<std::size_t>& rows, Real& mean, Real& std,
             std::size_t& samples, Real& sem)
{
    std::vector<Real> finite;
    for (std::size_t r : rows)
        if (std::isfinite(t.rows[r][c])) finite.push_back(t.rows[r][c]);
    sem = BatchSem(finite);
    mean = 0;
    samples = 0;
    for (std::size_t r : rows)
        if (std::isfinite(t.rows[r][c]))
        {
            mean += t.rows[r][c];
            ++samples;
        }
    if (samples == 0)
    {
        mean = std = std::numeric_limits<Real>::quiet_NaN(); // nothing to average
        return;
    }
    mean /= Real(samples);
    Real var = 0;
    for (std::size_t r : rows)
        if (std::isfinite(t.rows[r][c])) var += (t.rows[r][c] - mean) * (t.rows[r][c] - mean);
    std = std::sqrt(var / Real(samples));
}

std::string WindowText(const std::string& by, Real lo, Real hi)
{
    std::ostringstream s;
    if (lo < -1e299 && hi > 1e299) return "the whole run";
    s << by << " in [" << lo << ", " << hi << "] " << (by == "time" ? "s" : "m");
    return s.str();
}
} // namespace

Table ReadTimeseries(const h5::File& result, const std::vector<std::string>& columns, std::size_t rows)
{
    h5::Handle ts = h5::OpenGroup(result.Id(), "timeseries");
    std::vector<std::vector<Real>> data;
    std::size_t n = rows;
    for (const auto& c : columns)
    {
        data.push_back(h5::ReadReal(ts.Id(), c));
        Require(rows == std::size_t(-1) || data.back().size() >= rows, "timeseries column '", c, "' holds ",
                data.back().size(), " records, fewer than the ", rows, " asked for");
        n = std::min(n, data.back().size());
    }
    Table t;
    t.columns = columns;
    for (std::size_t r = 0; r < (data.empty() ? 0 : n); ++r)
    {
        std::vector<Real> row;
        for (const auto& d : data)
            row.push_back(d[r]);
        t.rows.push_back(std::move(row));
    }
    return t;
}

std::vector<SummaryEntry> SummarizeColumns(const Table& t, const std::vector<std::string>& columns,
                                           const SummaryWindow& w)
{
    const std::vector<std::size_t> rows = WindowRows(t, w.by, w.lo, w.hi);
    std::vector<SummaryEntry> out;
    for (const auto& q : columns)
    {
        const int c = t.Column(q);
        if (c < 0) continue;
        SummaryEntry e;
        e.quantity = q;
        MeanStd(t, c, rows, e.mean, e.std, e.samples, e.sem);
        out.push_back(e);
    }
    return out;
}

std::vector<SummaryEntry> Summarize(const Scene& s, const Table& t, std::string& window,
                                    const TrackSurface* track, SummaryWindow* w)
{
    const OutputSpec& o = s.output;
    if (w) *w = {o.windowBy, o.windowLo, o.windowHi, o.windowBy == "time" ? "s" : "m"};
    window = WindowText(o.windowBy, o.windowLo, o.windowHi);
    const std::vector<std::size_t> rows = WindowRows(t, o.windowBy, o.windowLo, o.windowHi);
    std::vector<std::string> quantities = {"kinetic_energy", "contacts"};
    if (s.wheel)
        quantities = {"net_traction", "gross_traction", "vertical_force", "sinkage", "slip", "motor_torque"};
    else
    {
        // A vehicle: what each soil-coupled body meets (its soil loads, sinkages and slip), then the
        // soil's share of the weight.
        for (const BodySpec& b : s.bodies)
            if (!b.soilMaterial.empty())
                for (const char* q : {"soil_fx", "soil_fz", "sinkage", "local_sinkage", "slip"})
                    quantities.push_back("body_" + b.name + "_" + q);
        if (!s.bodies.empty()) quantities.push_back("soil_fz_total");
    }
    std::vector<SummaryEntry> out;
    for (const auto& q : quantities)
    {
        const int c = t.Column(q);
        if (c < 0) continue; // a column this run does not have (no bed: no local sinkage)
        SummaryEntry e;
        e.quantity = q;
        MeanStd(t, c, rows, e.mean, e.std, e.samples, e.sem);
        out.push_back(e);
        // The offset is one number for the whole run, so it shifts the mean and leaves the
        // deviation over the window as it is.
        if (q == "sinkage" && track)
        {
            e.quantity = "track_sinkage";
            e.mean += track->Offset();
            out.push_back(e);
        }
    }
    return out;
}

namespace
{
// A quantity is a column or a sum of columns ("a + b"): appends it as a column; "" if all are known,
// else the first unknown name.
std::string AddQuantity(Table& t, const std::string& quantity, int& column)
{
    std::vector<int> terms;
    std::size_t pos = 0;
    while (pos <= quantity.size())
    {
        std::size_t plus = quantity.find('+', pos);
        if (plus == std::string::npos) plus = quantity.size();
        std::string name = quantity.substr(pos, plus - pos);
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        const int c = t.Column(name);
        if (c < 0) return name;
        terms.push_back(c);
        pos = plus + 1;
    }
    if (terms.size() == 1)
    {
        column = terms[0];
        return "";
    }
    t.columns.push_back(quantity);
    for (auto& row : t.rows)
    {
        Real sum = 0;
        for (int c : terms)
            sum += row[c];
        row.push_back(sum);
    }
    column = int(t.columns.size()) - 1;
    return "";
}
} // namespace

void RequireKnownQuantities(const Scene& s, const std::vector<std::string>& columns)
{
    Table t;
    t.columns = columns;
    for (const auto& e : s.expects)
    {
        int c = -1;
        const std::string unknown = AddQuantity(t, e.quantity, c);
        if (c >= 0) continue;
        std::string known;
        for (const auto& n : columns)
            known += (known.empty() ? "" : ", ") + n;
        Fail(e.where.empty() ? s.file : e.where, ": expect '", e.name, "': quantity '", e.quantity,
             "' names no timeseries column '", unknown, "' of this scene (columns: ", known, ")");
    }
}

std::vector<ExpectResult> Evaluate(const Scene& s, const Table& table)
{
    std::vector<ExpectResult> out;
    Table t = table;
    for (const auto& e : s.expects)
    {
        ExpectResult r;
        r.spec = e;
        int c = -1;
        const std::string unknown = AddQuantity(t, e.quantity, c);
        const std::vector<std::size_t> rows = WindowRows(t, e.windowBy, e.windowLo, e.windowHi);
        if (c < 0)
        {
            std::string known;
            for (const auto& n : table.columns)
                known += (known.empty() ? "" : ", ") + n;
            r.problem = "no timeseries column '" + unknown + "' (columns: " + known + ")";
        }
        else if (rows.empty())
            r.problem = "no records inside the window";
        else
        {
            Real mean = 0, std = 0, sem = 0;
            std::size_t finite = 0;
            MeanStd(t, c, rows, mean, std, finite, sem);
            if ((e.stat == "mean" || e.stat == "std") && finite == 0)
                r.problem = "no finite values inside the window";
            else if (e.stat == "mean")
                r.got = mean;
            else if (e.stat == "std")
                r.got = std;
            else if (e.stat == "initial")
                r.got = t.rows[rows.front()][c];
            else if (e.stat == "final")
                r.got = t.rows[rows.back()][c];
            else if (e.stat == "max" || e.stat == "min")
            {
                r.got = t.rows[rows.front()][c];
                for (std::size_t k : rows)
                    r.got = e.stat == "max" ? std::max(r.got, t.rows[k][c]) : std::min(r.got, t.rows[k][c]);
            }
            else // duration: time during which the quantity is non-zero, s
            {
                const int tc = t.Column("time");
                r.got = 0;
                for (std::size_t k = 1; k < t.rows.size(); ++k)
                    if (t.rows[k][c] != 0 && std::binary_search(rows.begin(), rows.end(), k))
                        r.got += t.rows[k][tc] - t.rows[k - 1][tc];
            }
            r.pass = r.problem.empty() && std::abs(r.got - e.value) <=
                                              std::max(e.tolerance * std::abs(e.value), e.absoluteTolerance);
        }
        out.push_back(r);
    }
    return out;
}

std::string FormatExpectations(const std::vector<ExpectResult>& results)
{
    std::ostringstream s;
    for (const auto& r : results)
    {
        const ExpectSpec& e = r.spec;
        char line[512];
        if (!r.problem.empty())
            std::snprintf(line, sizeof line, "FAIL  %s (%s): %s\n", e.name.c_str(), e.where.c_str(),
                          r.problem.c_str());
        else
            std::snprintf(line, sizeof line,
                          "%s  %s: %s of %s expected %.6g, got %.6g (tolerance %.3g rel, %.3g abs)\n",
                          r.pass ? "PASS" : "FAIL", e.name.c_str(), e.stat.c_str(), e.quantity.c_str(),
                          e.value, r.got, e.tolerance, e.absoluteTolerance);
        s << line;
    }
    return s.str();
}

} // namespace grit
