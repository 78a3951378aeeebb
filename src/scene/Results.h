// What a run's timeseries says: the summary over the measuring window and the scene's expectations.
#pragma once

#include "io/H5.h"
#include "io/ResultFile.h"
#include "scene/Scene.h"
#include "scene/Track.h"

#include <string>
#include <vector>

namespace grit
{

/// A timeseries in memory: named columns, one row per record.
struct Table
{
    std::vector<std::string> columns;
    std::vector<std::vector<Real>> rows;
    /// Index of a column; -1 when absent.
    int Column(const std::string& name) const;
};

/// The first `rows` records (all with rows = -1) of `columns` of the timeseries of an open result
/// file; a column the file lacks is a GritError naming it.
Table ReadTimeseries(const h5::File& result, const std::vector<std::string>& columns,
                     std::size_t rows = std::size_t(-1));

/// Means and standard deviations over the scene's summary window: the wheel measurements (net and
/// gross traction, vertical force, sinkage, slip) when there is a wheel, else kinetic energy and
/// contact count, and with bodies each soil-coupled body's soil_fx and soil_fz (N), sinkage and
/// local_sinkage (m) and slip, and soil_fz_total (N). Each is over the window's finite values (a
/// local sinkage is NaN off the bed), which its `samples` counts. `window` receives a description
/// of the window. With the wheel's `track`, also `track_sinkage` (m): the sinkage's mean plus the
/// track's offset, with the sinkage's deviation.
/// `w`, when given, receives the window.
std::vector<SummaryEntry> Summarize(const Scene& s, const Table& t, std::string& window,
                                    const TrackSurface* track = nullptr, SummaryWindow* w = nullptr);
/// Mean, standard deviation, batch-means standard error and samples of each of `columns` over the
/// rows inside window `w` (as Summarize does for the scene's quantities; `grit summarize`).
std::vector<SummaryEntry> SummarizeColumns(const Table& t, const std::vector<std::string>& columns,
                                           const SummaryWindow& w);

struct ExpectResult
{
    ExpectSpec spec;
    Real got = 0;
    bool pass = false;
    std::string problem; ///< why it could not be evaluated (unknown column, empty window)
};

/// Before a run: throws a GritError naming the scene file, the expectation and the columns when an
/// `expect` entry names a quantity that is no column of `columns` (a typo found before the run, not
/// after it).
void RequireKnownQuantities(const Scene& s, const std::vector<std::string>& columns);

/// Evaluates every `expect` entry of the scene on the timeseries.
std::vector<ExpectResult> Evaluate(const Scene& s, const Table& t);

/// One line per expectation: name, quantity, stat, expected, got, tolerance, PASS/FAIL.
std::string FormatExpectations(const std::vector<ExpectResult>& results);

} // namespace grit
