// The unit (SI) and, where a sign rule matters, the description of every quantity grit writes:
// timeseries columns and snapshot datasets. One table, so a name and its unit cannot drift apart.
#pragma once

#include <string>

namespace grit
{

/// The SI unit of a timeseries column ("1" for a pure number); throws a GritError for a column
/// the table does not know (a new column must be given its unit here).
std::string ColumnUnit(const std::string& column);
/// A sentence on the column's meaning and sign where one matters (Jelinek et al. 2024, Eqs. 14-16),
/// else "".
std::string ColumnDescription(const std::string& column);
/// The SI unit of a snapshot or mesh dataset (position, velocity, ...); throws for an unknown one.
std::string DatasetUnit(const std::string& dataset);

} // namespace grit
