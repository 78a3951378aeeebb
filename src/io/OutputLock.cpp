#include "io/OutputLock.h"

#include "core/Error.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <signal.h>
#include <sstream>
#include <unistd.h>

namespace grit
{

namespace
{
std::string HostName()
{
    char host[256] = {};
    if (gethostname(host, sizeof host - 1) != 0) return "?";
    return host;
}

// Creates the lock file exclusively with our "pid host"; false if it exists.
bool TryCreate(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
    {
        Require(errno == EEXIST, "output folder: cannot create the lock file '", path,
                "': ", std::strerror(errno));
        return false;
    }
    const std::string text = std::to_string(::getpid()) + " " + HostName() + "\n";
    const bool ok = ::write(fd, text.data(), text.size()) == ssize_t(text.size());
    ::close(fd);
    Require(ok, "output folder: cannot write the lock file '", path, "'");
    return true;
}
} // namespace

OutputLock::OutputLock(const std::string& dir) : mPath(dir + "/grit.lock")
{
    for (int attempt = 0; attempt < 3; ++attempt)
    {
        if (TryCreate(mPath)) return;
        long pid = 0;
        std::string host;
        {
            std::ifstream in(mPath);
            in >> pid >> host;
        }
        // A live writer on this host keeps it. Another host's lock cannot be checked: refused too.
        const bool mine = host == HostName();
        const bool alive = pid > 0 && (!mine || ::kill(pid_t(pid), 0) == 0 || errno == EPERM);
        if (alive)
            Fail("output folder '", dir, "' is being written by process ", pid, " on ",
                 host.empty() ? "?" : host, " (lock file ", mPath,
                 "); wait for it to finish, or choose another folder with -o");
        // Stale: its process is gone. Remove it and try again (another process may win the race).
        std::remove(mPath.c_str());
    }
    Fail("output folder '", dir, "': could not take the lock file ", mPath,
         " (another process keeps taking it)");
}

OutputLock::~OutputLock()
{
    std::remove(mPath.c_str());
}

std::string NewRunId()
{
    std::random_device rd;
    const std::uint64_t t = std::uint64_t(std::chrono::system_clock::now().time_since_epoch().count());
    std::mt19937_64 g((std::uint64_t(rd()) << 32) ^ rd() ^ t ^ (std::uint64_t(::getpid()) << 17));
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", (unsigned long long)g());
    return text;
}

} // namespace grit
