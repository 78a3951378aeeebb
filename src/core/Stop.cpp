#include "core/Stop.h"

namespace grit
{

namespace
{
volatile std::sig_atomic_t gStop = 0;

extern "C" void OnStopSignal(int sig)
{
    RequestStop(sig);
}
} // namespace

void RequestStop(int signal)
{
    gStop = signal;
}

int StopSignal()
{
    return gStop;
}

void ClearStop()
{
    gStop = 0;
}

void InstallStopHandlers()
{
    std::signal(SIGINT, OnStopSignal);
    std::signal(SIGTERM, OnStopSignal);
}

void ThrowIfStopped(const std::string& what)
{
    const int sig = StopSignal();
    if (sig == 0) return;
    throw Interrupted(sig, std::string("stopped by ") +
                               (sig == SIGTERM  ? "SIGTERM"
                                : sig == SIGINT ? "SIGINT"
                                                : "a signal") +
                               " " + what);
}

} // namespace grit
