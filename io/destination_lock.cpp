#include "io/destination_lock.h"

#include "io/result_folder.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <signal.h>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tribo::io {

namespace {

constexpr std::string_view journal_header = "# tribo lock: the writer of this result folder and the folders it made";
constexpr std::size_t journal_limit = 64 * 1024;  // a journal names a few folders: more is not ours

std::string os_error() { return std::strerror(errno); }

// A journal line's value names a sibling of the result folder: a plain name that begins with the
// folder's own name and a dot (FINAL.partial-PID, FINAL.old-PID), never a path elsewhere.
bool sibling_name(const std::string& name, const std::string& leaf) {
    return name.size() > leaf.size() + 1 && name.rfind(leaf + ".", 0) == 0 && name.find('/') == std::string::npos &&
           name.find('\0') == std::string::npos;
}

Journal parse_journal(const std::string& text, const std::string& leaf) {
    Journal j;
    // A line cut short by a kill (no newline yet) is not trusted.
    std::istringstream in(text.substr(0, text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1));
    std::string line;
    if (!std::getline(in, line) || line != journal_header) return j;  // not a journal of ours: nothing to trust
    while (std::getline(in, line)) {
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) continue;
        const std::string key = line.substr(0, eq), value = line.substr(eq + 3);
        if (key == "run_id") j.run_id = value;
        else if (key == "pid") j.pid = std::atol(value.c_str());
        else if (key == "started") j.started = value;
        else if (key == "staging" && sibling_name(value, leaf)) j.staging.push_back(value);
        else if (key == "displaced" && sibling_name(value, leaf)) j.displaced.push_back(value);
    }
    return j;
}

std::string read_fd(int fd) {
    std::string s;
    char buf[4096];
    for (off_t at = 0; s.size() < journal_limit;) {
        const ssize_t n = ::pread(fd, buf, sizeof buf, at);
        if (n <= 0) break;
        s.append(buf, static_cast<std::size_t>(n));
        at += n;
    }
    return s;
}

}  // namespace

std::string process_start_time(long pid) {
    std::ifstream in(fmt::format("/proc/{}/stat", pid));
    std::string stat;
    if (!in || !std::getline(in, stat)) return "";
    // Field 2 (the command) is in parentheses and may hold spaces: count fields after its last ')'.
    const auto close = stat.rfind(')');
    if (close == std::string::npos) return "";
    std::istringstream rest(stat.substr(close + 1));
    std::string field;
    for (int i = 3; i <= 22 && rest >> field; ++i)
        if (i == 22) return field;  // starttime, clock ticks after boot (proc(5))
    return "";
}

bool process_alive(long pid, const std::string& started) {
    if (pid <= 0) return false;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
    return started.empty() || process_start_time(pid).empty() || process_start_time(pid) == started;
}

fs::path DestinationLock::lock_path(const fs::path& final_path) { return final_path.string() + ".tribo-lock"; }

DestinationLock::DestinationLock(const fs::path& final_path) : path_(lock_path(final_path)) {
    const std::string leaf = final_path.filename().string();
    const std::string name = path_.filename().string();
    // Held through the parent folder, so that the lock file is found again (and removed) even if
    // the parent was renamed meanwhile (a result folder staged inside another one).
    const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
    parent_fd_ = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (parent_fd_ < 0)
        throw OutputError(final_path.string(), "cannot open the folder it goes in, " + parent.string() + " (" + os_error() + ")");
    // Open, lock, then check that the name still refers to the file locked: a writer that finished
    // in between unlinked it, and a lock on an unlinked file guards nothing.
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int fd = ::openat(parent_fd_, name.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
        if (fd < 0) {
            const int why = errno;
            ::close(parent_fd_);
            errno = why;
            if (errno == ELOOP)
                throw InputError(final_path.string(), "--out", final_path.string(),
                                 fmt::format("its lock file {} is a symbolic link: refusing to follow it", path_.string()));
            throw OutputError(path_.string(), "cannot create the lock file (" + os_error() + ")");
        }
        struct stat held {};
        if (::fstat(fd, &held) != 0 || !S_ISREG(held.st_mode)) {
            ::close(fd);
            ::close(parent_fd_);
            throw InputError(final_path.string(), "--out", final_path.string(),
                             fmt::format("{} exists and is not a lock file of tribo's", path_.string()));
        }
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            const int why = errno;
            const Journal holder = parse_journal(read_fd(fd), leaf);
            ::close(fd);
            ::close(parent_fd_);
            if (why == EWOULDBLOCK)
                throw InputError(final_path.string(), "--out", final_path.string(),
                                 fmt::format("another tribo run{} is writing this result folder now: wait for it to "
                                             "finish, or choose another --out",
                                             holder.pid > 0 ? fmt::format(" (pid {})", holder.pid) : ""));
            errno = why;
            throw OutputError(path_.string(), "cannot lock (" + os_error() + ")");
        }
        struct stat now {};
        if (::fstatat(parent_fd_, name.c_str(), &now, AT_SYMLINK_NOFOLLOW) == 0 && now.st_ino == held.st_ino && now.st_dev == held.st_dev) {
            fd_ = fd;
            previous_ = parse_journal(read_fd(fd), leaf);
            return;
        }
        ::close(fd);
    }
    ::close(parent_fd_);
    throw OutputError(path_.string(), "cannot be locked: it keeps being replaced");
}

DestinationLock::~DestinationLock() { release(); }

void DestinationLock::start_journal(const std::string& run_id) {
    // The header and the writer; record() appends the folders after it.
    const long pid = static_cast<long>(::getpid());
    const std::string text =
        fmt::format("{}\nrun_id = {}\npid = {}\nstarted = {}\n", journal_header, run_id, pid, process_start_time(pid));
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()) ||
        ::fsync(fd_) != 0)
        throw OutputError(path_.string(), "cannot record the run's folders (" + os_error() + ")");
    journal_size_ = static_cast<long>(text.size());
}

void DestinationLock::record(const std::string& kind, const std::string& name) {
    const std::string line = kind + " = " + name + "\n";
    if (::pwrite(fd_, line.data(), line.size(), journal_size_) != static_cast<ssize_t>(line.size()) || ::fsync(fd_) != 0)
        throw OutputError(path_.string(), "cannot record the run's folders (" + os_error() + ")");
    journal_size_ += static_cast<long>(line.size());
}

void DestinationLock::release() {
    if (fd_ < 0) return;
    // Unlinked while still held: a writer waiting on this file then finds the name gone and retries.
    ::unlinkat(parent_fd_, path_.filename().c_str(), 0);
    ::close(fd_);
    ::close(parent_fd_);
    fd_ = parent_fd_ = -1;
}

}  // namespace tribo::io
