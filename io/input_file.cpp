#include "io/input_file.h"

#include "io/interrupt.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tribo::io {

namespace {

// What a file is, for the refusal of anything but a regular file.
const char* file_type(mode_t m) {
    if (S_ISDIR(m)) return "a folder";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISFIFO(m)) return "a FIFO (named pipe)";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

// Closes the descriptor on every path out.
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

// Chunks of 1 MiB: the stop flag is seen within a few milliseconds of a signal, and the system
// calls cost nothing beside the bytes.
constexpr std::size_t chunk_bytes = 1u << 20;

}  // namespace

std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& kind,
                            const std::string& origin) {
    const std::string from = origin.empty() ? "" : " (given as " + origin + ")";
    const auto refuse = [&](const std::string& problem) { throw InputError(path, "(file)", path, problem + from); };
    // stat() first: a device or a FIFO is refused without being opened (opening one may block or
    // act on the device); fstat() of the opened file below closes the gap of a swap in between.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR) refuse("does not exist");
        refuse(std::string("cannot be read: ") + std::strerror(errno));
    }
    const auto check = [&](const struct stat& s) {
        if (!S_ISREG(s.st_mode))
            refuse(fmt::format("is {}, not a regular {} file", file_type(s.st_mode), kind));
        if (static_cast<std::uintmax_t>(s.st_size) > max_bytes)
            refuse(fmt::format("is {} bytes; a {} input may hold at most {} bytes", s.st_size, kind, max_bytes));
    };
    check(st);
    // O_NONBLOCK: should a FIFO take the file's place after stat(), opening it does not wait for a writer.
    Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
    if (f.fd < 0) refuse(std::string("cannot be opened for reading: ") + std::strerror(errno));
    if (::fstat(f.fd, &st) != 0) refuse(std::string("cannot be read: ") + std::strerror(errno));
    check(st);
    std::string bytes;
    bytes.reserve(static_cast<std::size_t>(st.st_size));
    std::string chunk(chunk_bytes, '\0');
    // A signal stops a load under way after its first chunk: a file of one chunk is read whole,
    // so that a run stopped by a signal can still read what it needs to keep its result.
    for (;;) {
        if (bytes.size() >= chunk_bytes) throw_if_interrupted("interrupted while reading " + path);
        const ssize_t n = ::read(f.fd, chunk.data(), chunk.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) refuse(std::string("cannot be read: ") + std::strerror(errno));
        if (n == 0) break;
        bytes.append(chunk.data(), static_cast<std::size_t>(n));
        // A file growing while it is read is cut at the limit, never read without end.
        if (bytes.size() > max_bytes)
            refuse(fmt::format("grew past {} bytes while being read; a {} input may hold at most that", max_bytes, kind));
    }
    return bytes;
}

std::string read_whole_file(const std::string& path) { return read_input_file(path, max_text_bytes, "text"); }

}  // namespace tribo::io
