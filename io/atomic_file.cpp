#include "io/result_folder.h"

#include "model/input_error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <random>
#include <signal.h>
#include <string_view>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tribo::io {

namespace {

std::string os_error() { return std::strerror(errno); }

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
    const fs::path tmp = path.string() + fmt::format(".tmp-{}", static_cast<long>(::getpid()));
    // Created new (O_EXCL) and never through a symbolic link planted at the temporary name; one
    // left by an earlier process with this pid is stale and goes first.
    constexpr int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
    int fd = ::open(tmp.c_str(), flags, 0644);
    if (fd < 0 && errno == EEXIST && ::unlink(tmp.c_str()) == 0) fd = ::open(tmp.c_str(), flags, 0644);
    if (fd < 0) throw OutputError(path.string(), "cannot be created (" + os_error() + ")");
    auto fail = [&](const std::string& what) {
        const std::string why = os_error();
        if (fd >= 0) ::close(fd);
        ::unlink(tmp.c_str());
        throw OutputError(path.string(), what + " (" + why + ")");
    };
    for (std::size_t done = 0; done < content.size();) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("write failed");
        done += static_cast<std::size_t>(n);
    }
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) fail("write failed");
    if (::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot be renamed into place");
}

}  // namespace tribo::io
