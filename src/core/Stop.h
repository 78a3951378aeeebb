// Stops asked for by signals (SIGINT, SIGTERM). A run checks between steps and checkpoints; loops
// that cannot checkpoint (building a bed) end by throwing Interrupted, and the command exits with
// 128 + the signal (130, 143).
#pragma once

#include <csignal>
#include <stdexcept>
#include <string>

namespace grit
{

/// Records `signal` (async-signal-safe: a handler may call it).
void RequestStop(int signal);
/// The signal of a stop asked for and not yet cleared, or 0.
int StopSignal();
void ClearStop();
/// Installs SIGINT and SIGTERM handlers that call RequestStop.
void InstallStopHandlers();

/// Thrown by work that ends early on a stop request; not an input or run error.
struct Interrupted : std::runtime_error
{
    int signal;
    Interrupted(int sig, const std::string& what) : std::runtime_error(what), signal(sig) {}
};

/// Throws Interrupted (with "stopped by SIG...: " + `what`) when a stop has been asked for.
void ThrowIfStopped(const std::string& what);

} // namespace grit
