// StagedDirectory (io/result_folder.h): a result folder written beside its final name and moved into place
// whole, under an exclusive lock on that name for the whole run (io/destination_lock.h).
#include "io/destination_lock.h"
#include "io/result_folder.h"

#include "model/input_error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <sstream>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tribo::io {

namespace {

std::string os_error() { return std::strerror(errno); }

// The first line of every marker: what tells a folder tribo wrote from one of the user's.
constexpr std::string_view marker_header = "# tribo result folder: written by tribo, replaced by tribo only with --overwrite";

std::string new_run_id() {
    std::random_device rd;  // a label, not a stochastic input: no seed needed
    const std::uint64_t bits = (std::uint64_t(rd()) << 32) ^ rd();
    return fmt::format("{:016x}-{}", bits, static_cast<long>(::getpid()));
}

// A staging marker also names its writer (pid and start time), so that a folder left by a writer
// that is gone is known as such even without the lock's journal. A complete or interrupted
// result's marker does not: those lines would differ between two runs of the same case.
std::string marker_text(const std::string& run_id, const std::string& state) {
    std::string s = fmt::format("{}\nrun_id = \"{}\"\nstate = \"{}\"\n", marker_header, run_id, state);
    if (state == "staging") {
        const long pid = static_cast<long>(::getpid());
        s += fmt::format("pid = {}\nstarted = \"{}\"\n", pid, process_start_time(pid));
    }
    return s;
}

// The marker's fields, if `folder` holds a marker tribo wrote (else `ours` is false).
struct Marker {
    bool ours = false;
    std::string run_id, state, started;
    long pid = -1;
};

std::string quoted_value(const std::string& line, const std::string& key) {
    const std::string prefix = key + " = ";
    if (line.rfind(prefix, 0) != 0) return "";
    std::string v = line.substr(prefix.size());
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
    return v;
}

Marker read_marker(const fs::path& folder) {
    Marker m;
    std::error_code ec;
    const fs::path file = folder / result_marker;
    if (!fs::is_regular_file(fs::symlink_status(file, ec))) return m;
    std::ifstream in(file, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || line != marker_header) return m;
    m.ours = true;
    for (int n = 0; n < 16 && std::getline(in, line); ++n) {
        if (line.rfind("run_id = ", 0) == 0) m.run_id = quoted_value(line, "run_id");
        else if (line.rfind("state = ", 0) == 0) m.state = quoted_value(line, "state");
        else if (line.rfind("started = ", 0) == 0) m.started = quoted_value(line, "started");
        else if (line.rfind("pid = ", 0) == 0) m.pid = std::atol(quoted_value(line, "pid").c_str());
    }
    return m;
}

// A whole number of decimal digits, or -1.
long parse_pid(const std::string& s) {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return -1;
    return std::stol(s);
}

bool is_real_directory(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(fs::symlink_status(p, ec));
}

bool is_empty_directory(const fs::path& p) {
    std::error_code ec;
    return is_real_directory(p) && fs::is_empty(p, ec);
}

// Removes a folder of tribo's with its marker last, so that a removal cut short by a kill leaves a
// folder that is still marked (and so still known as tribo's) or nothing at all.
void remove_marker_last(const fs::path& folder) {
    std::error_code ec;
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(folder, ec)) entries.push_back(e.path());
    for (const fs::path& p : entries)
        if (p.filename() != result_marker) fs::remove_all(p, ec);  // a symlink is removed, not followed
    fs::remove(folder / result_marker, ec);
    fs::remove(folder, ec);
}

// What a writer to `final_` that is gone left behind (a SIGKILL, a second Ctrl-C, a power loss).
// Called with the lock on `final_` held, so no writer of this name is running. Removes only what
// is provably tribo's staging: the folders the previous writer's journal names, and folders whose
// marker says "staging" and whose writer (pid and start time) is gone; never a complete or
// interrupted result, never a folder tribo did not write. A result moved aside while being
// replaced goes back to `final_` if nothing took its place.
void clean_up_after_dead_writers(const fs::path& final_, const fs::path& parent, const Journal& dead) {
    const std::string leaf = final_.filename().string();
    std::error_code ec;
    for (const std::string& name : dead.staging) {
        const fs::path p = parent / name;
        if (!is_real_directory(p)) continue;
        // The writer made it with mkdir(2), which fails on anything already there: what it holds is
        // the writer's, unless it is marked as another run's result (a folder moved there later).
        const Marker m = read_marker(p);
        if (!m.ours || m.run_id == dead.run_id) remove_marker_last(p);
    }
    for (const std::string& name : dead.displaced) {
        const fs::path p = parent / name;
        if (!is_real_directory(p)) continue;
        if (!fs::exists(fs::symlink_status(final_, ec))) {
            fs::rename(p, final_, ec);  // the replacement never arrived: the earlier result is restored
        } else if (read_marker(p).ours || is_empty_directory(p)) {
            remove_marker_last(p);  // the result that the finished replacement displaced
        }
    }
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(parent, ec)) found.push_back(e.path());
    for (const fs::path& p : found) {
        const std::string name = p.filename().string();
        if (name.rfind(leaf + ".", 0) != 0) continue;
        // Staging folders: FINAL.partial-PID, marked "staging" by that very process, which is gone.
        const std::string staging_prefix = leaf + ".partial-";
        if (name.rfind(staging_prefix, 0) == 0 && is_real_directory(p)) {
            const long pid = parse_pid(name.substr(staging_prefix.size()));
            const Marker m = read_marker(p);
            if (pid < 0 || !m.ours || m.state != "staging" || (m.pid > 0 && m.pid != pid)) continue;
            if (pid == static_cast<long>(::getpid()) || process_alive(pid, m.started)) continue;
            remove_marker_last(p);
            continue;
        }
        // Temporary files of an atomic write cut short: FINAL.<file>.tmp-PID of a process that is gone.
        const auto tmp = name.rfind(".tmp-");
        if (tmp == std::string::npos || !fs::is_regular_file(fs::symlink_status(p, ec))) continue;
        const long pid = parse_pid(name.substr(tmp + 5));
        if (pid > 0 && pid != static_cast<long>(::getpid()) && !process_alive(pid)) fs::remove(p, ec);
    }
}

fs::path parent_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

}  // namespace

bool holds_result_marker(const fs::path& folder) { return read_marker(folder).ours; }

StagedDirectory::StagedDirectory(fs::path final_path, Replace replace)
    : final_(std::move(final_path)), run_id_(new_run_id()), replace_(replace) {
    if (final_.filename().empty()) final_ = final_.parent_path();
    const std::string leaf = final_.filename().string();
    if (leaf.empty() || leaf == "." || leaf == "..")
        throw InputError(final_.string(), "--out", final_.string(), "name a result folder, not the current, parent or root folder");
    const fs::path parent = parent_of(final_);
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(final_.string(), "cannot create the folder it goes in, " + parent.string() + " (" + ec.message() + ")");
    // Held until the result is in place: a second writer to this name is refused at once.
    lock_ = std::make_unique<DestinationLock>(final_);
    clean_up_after_dead_writers(final_, parent, lock_->previous());
    // Refuse before any work is done, so that a long run never ends in a refusal.
    refuse_occupied(final_);
    staging_ = final_.string() + fmt::format(".partial-{}", static_cast<long>(::getpid()));
    lock_->start_journal(run_id_);
    lock_->record("staging", staging_.filename().string());
    // mkdir(2) itself: it fails on anything already at the name, a planted symbolic link included.
    if (::mkdir(staging_.c_str(), 0755) != 0) {
        const int why = errno;
        if (why == EEXIST)
            throw InputError(final_.string(), "--out", final_.string(),
                             fmt::format("{} exists and is not a staging folder of a finished tribo run: "
                                         "refusing to write into it; remove it or choose another --out",
                                         staging_.string()));
        errno = why;
        throw OutputError(final_.string(), "cannot create the output folder (" + os_error() + ")");
    }
    staged_ = true;
    write(result_marker, marker_text(run_id_, "staging"));
}

StagedDirectory::~StagedDirectory() {
    if (staged_ && !committed_) remove_marker_last(staging_);
}

void StagedDirectory::refuse_occupied(const fs::path& final_path) const {
    std::error_code probe;
    const auto st = fs::symlink_status(final_path, probe);
    if (!fs::exists(st)) return;
    if (!fs::is_directory(st))
        throw InputError(final_path.string(), "--out", final_path.string(), "exists and is not a folder");
    if (fs::is_empty(final_path, probe)) return;
    if (!holds_result_marker(final_path))
        throw InputError(final_path.string(), "--out", final_path.string(),
                         fmt::format("exists, is not empty and holds no {} marker (not a folder tribo wrote): "
                                     "refusing to replace it; choose another --out or remove it yourself",
                                     result_marker));
    if (replace_ != Replace::overwrite)
        throw InputError(final_path.string(), "--out", final_path.string(),
                         "holds an earlier tribo result: pass --overwrite to replace it");
}

void StagedDirectory::write(const std::string& name, const std::string& content) const {
    write_file_atomically(staging_ / name, content);
}

void StagedDirectory::move_into_place(const fs::path& target, const std::string& state) {
    write(result_marker, marker_text(run_id_, state));
    std::error_code ec;
    const fs::path parent = parent_of(final_);
    if (fs::exists(fs::symlink_status(target, ec))) {
        // One atomic exchange (Linux renameat2): at every instant `target` holds a complete result.
        // The journal names the staging folder as displaced first: after the exchange it holds the
        // replaced result, which a writer coming after a kill then removes.
        lock_->record("displaced", staging_.filename().string());
        if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
            committed_ = true;
            remove_marker_last(staging_);  // now the replaced result
            return;
        }
        // Filesystems without the exchange: move the old aside, the new in, then drop the old.
        const fs::path old = target.string() + fmt::format(".old-{}", static_cast<long>(::getpid()));
        lock_->record("displaced", old.filename().string());
        if (::rename(target.c_str(), old.c_str()) != 0)
            throw OutputError(target.string(), "cannot replace the existing folder (" + os_error() + ")");
        if (::rename(staging_.c_str(), target.c_str()) != 0) {
            const std::string why = os_error();
            fs::rename(old, target, ec);
            throw OutputError(target.string(), "cannot move the results into place (" + why + ")");
        }
        committed_ = true;
        remove_marker_last(old);
    } else {
        if (::rename(staging_.c_str(), target.c_str()) != 0)
            throw OutputError(target.string(), "cannot move the results into place (" + os_error() + ")");
        committed_ = true;
    }
}

void StagedDirectory::commit() {
    // Refused at the start and again here: a folder that appeared at the name while this run worked
    // (another program; tribo's own writers are held off by the lock) is never replaced without
    // --overwrite, nor is a folder tribo did not write. This run's result is then kept beside it.
    try {
        refuse_occupied(final_);
    } catch (const InputError& e) {
        const fs::path kept = final_.string() + fmt::format(".new-{}", static_cast<long>(::getpid()));
        move_into_place(kept, "complete");
        lock_->release();
        throw OutputError(final_.string(), fmt::format("{}; this run's complete result is kept at {}", e.what(), kept.string()));
    }
    move_into_place(final_, "complete");
    lock_->release();
}

fs::path StagedDirectory::commit_interrupted() {
    // An earlier interrupted result of the same name is replaced; anything else there (a complete
    // result someone named so, a folder of the user's) is not.
    fs::path target = final_.string() + ".interrupted";
    std::error_code ec;
    const auto st = fs::symlink_status(target, ec);
    if (fs::exists(st) && !(fs::is_directory(st) && (fs::is_empty(target, ec) || read_marker(target).state == "interrupted")))
        target = final_.string() + fmt::format(".interrupted-{}", static_cast<long>(::getpid()));
    move_into_place(target, "interrupted");
    lock_->release();
    return target;
}

}  // namespace tribo::io
