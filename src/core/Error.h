// grit errors: one exception type carrying a message that says what was wrong and what was expected.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace grit
{

/// Every error grit reports to a user is a GritError; its message names the offending input
/// (file, key, value) and the expected form.
class GritError : public std::runtime_error
{
public:
    explicit GritError(const std::string& message) : std::runtime_error(message) {}
};

/// A run that went wrong numerically (a state turned NaN or infinite): not the input's form, so
/// grit reports it as a failed run (exit code 4), not as bad input.
class NumericalFailure : public std::runtime_error
{
public:
    explicit NumericalFailure(const std::string& message) : std::runtime_error(message) {}
};

/// A file grit could not write (disk full, a file-size limit, an I/O error): the run failed (exit
/// code 4), not its input; what was flushed before stays readable (docs/scenes.md, "Output").
class WriteFailure : public std::runtime_error
{
public:
    explicit WriteFailure(const std::string& message) : std::runtime_error(message) {}
};

/// Builds a message from stream-able parts and throws a GritError.
template <typename... Parts> [[noreturn]] void Fail(const Parts&... parts)
{
    std::ostringstream s;
    (s << ... << parts);
    throw GritError(s.str());
}

/// Builds a message from stream-able parts and throws a WriteFailure.
template <typename... Parts> [[noreturn]] void FailWrite(const Parts&... parts)
{
    std::ostringstream s;
    (s << ... << parts);
    throw WriteFailure(s.str());
}

/// Throws a GritError built from `parts` unless `condition` holds.
template <typename... Parts> void Require(bool condition, const Parts&... parts)
{
    if (!condition) Fail(parts...);
}

} // namespace grit
