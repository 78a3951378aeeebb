// A run folder's lock: one writer at a time, so a second run into the same folder is refused before
// it touches the first one's files.
#pragma once

#include <string>

namespace grit
{

/// Holds `DIR/grit.lock` (created exclusively, holding "pid host") for its lifetime. A lock whose
/// process has ended on this host (a crash, SIGKILL) is stale and taken over; a live one is a
/// GritError naming the folder, the process and the lock file.
class OutputLock
{
public:
    explicit OutputLock(const std::string& dir);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    const std::string& Path() const { return mPath; }

private:
    std::string mPath;
};

/// A new run's identity (16 hex digits), stored in its result and every checkpoint so a resume can
/// tell its own result from another run's.
std::string NewRunId();

} // namespace grit
