#include "core/Log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace grit
{

namespace
{
std::atomic<int> gLevel{static_cast<int>(LogLevel::Info)};
std::mutex gMutex;

const char* LevelName(LogLevel level)
{
    switch (level)
    {
    case LogLevel::Debug:
        return "debug";
    case LogLevel::Info:
        return "info";
    case LogLevel::Warning:
        return "warning";
    case LogLevel::Error:
        return "error";
    default:
        return "";
    }
}
} // namespace

void SetLogLevel(LogLevel level)
{
    gLevel.store(static_cast<int>(level));
}

LogLevel GetLogLevel()
{
    return static_cast<LogLevel>(gLevel.load());
}

void LogMessage(LogLevel level, const std::string& message)
{
    // One lock per line keeps lines from different threads whole.
    std::lock_guard<std::mutex> lock(gMutex);
    std::fprintf(stderr, "grit [%s] %s\n", LevelName(level), message.c_str());
}

} // namespace grit
