// grit logging: levelled messages to stderr, thread-safe, with a global threshold.
#pragma once

#include <sstream>
#include <string>

namespace grit
{

enum class LogLevel
{
    Debug = 0,
    Info = 1,
    Warning = 2,
    Error = 3,
    Off = 4
};

/// Sets the lowest level that is printed (default Info).
void SetLogLevel(LogLevel level);
/// Current threshold.
LogLevel GetLogLevel();
/// Prints one line "grit [level] message" to stderr if `level` passes the threshold.
void LogMessage(LogLevel level, const std::string& message);

template <typename... Parts> void Log(LogLevel level, const Parts&... parts)
{
    if (level < GetLogLevel()) return;
    std::ostringstream s;
    (s << ... << parts);
    LogMessage(level, s.str());
}

} // namespace grit
