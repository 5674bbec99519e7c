#include "io/output.h"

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

// The first line of every marker: what tells a folder tribo wrote from one of the user's.
constexpr std::string_view marker_header = "# tribo result folder: written by tribo, replaced by tribo only with --overwrite";

std::string new_run_id() {
    std::random_device rd;  // a label, not a stochastic input: no seed needed
    const std::uint64_t bits = (std::uint64_t(rd()) << 32) ^ rd();
    return fmt::format("{:016x}-{}", bits, static_cast<long>(::getpid()));
}

std::string marker_text(const std::string& run_id, const std::string& state) {
    return fmt::format("{}\nrun_id = \"{}\"\nstate = \"{}\"\n", marker_header, run_id, state);
}

// A whole number of decimal digits, or -1.
long parse_pid(const std::string& s) {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return -1;
    return std::stol(s);
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

// Staging and replaced folders named after `final` whose writer died without cleaning up (SIGKILL,
// a second Ctrl-C, power loss): tribo's own (they hold the marker) are removed; a replaced result
// whose replacement never arrived is moved back to `final`.
void clean_up_after_dead_writers(const fs::path& final_) {
    const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
    const std::string leaf = final_.filename().string();
    std::error_code ec;
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(parent, ec)) found.push_back(e.path());
    for (const fs::path& p : found) {
        const std::string name = p.filename().string();
        for (const std::string suffix : {".partial-", ".old-"}) {
            const std::string prefix = leaf + suffix;
            if (name.rfind(prefix, 0) != 0) continue;
            const long pid = parse_pid(name.substr(prefix.size()));
            if (pid < 0 || pid == ::getpid() || process_alive(pid) || !holds_result_marker(p)) continue;
            if (suffix == ".old-" && !fs::exists(final_, ec))
                fs::rename(p, final_, ec);
            else
                fs::remove_all(p, ec);
        }
    }
}

}  // namespace

bool holds_result_marker(const fs::path& folder) {
    std::error_code ec;
    const fs::path m = folder / result_marker;
    if (!fs::is_regular_file(m, ec)) return false;
    std::ifstream in(m, std::ios::binary);
    std::string first;
    std::getline(in, first);
    return first == marker_header;
}

void write_file_atomically(const fs::path& path, const std::string& content) {
    const fs::path tmp = path.string() + fmt::format(".tmp-{}", static_cast<long>(::getpid()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw OutputError(path.string(), "cannot be created (" + os_error() + ")");
        out << content;
        out.flush();
        if (!out) {
            const std::string why = os_error();
            out.close();
            std::error_code ec;
            fs::remove(tmp, ec);
            throw OutputError(path.string(), "write failed (" + why + ")");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw OutputError(path.string(), "cannot be renamed into place (" + ec.message() + ")");
    }
}

StagedDirectory::StagedDirectory(fs::path final_path, Replace replace)
    : final_(std::move(final_path)), run_id_(new_run_id()) {
    if (final_.filename().empty()) final_ = final_.parent_path();
    const std::string leaf = final_.filename().string();
    if (leaf.empty() || leaf == "." || leaf == "..")
        throw InputError(final_.string(), "--out", final_.string(), "name a result folder, not the current, parent or root folder");
    clean_up_after_dead_writers(final_);
    // Refuse before any work is done, so that a long run never ends in a refusal.
    std::error_code probe;
    if (fs::exists(final_, probe)) {
        if (!fs::is_directory(final_, probe))
            throw InputError(final_.string(), "--out", final_.string(), "exists and is not a folder");
        if (!fs::is_empty(final_, probe)) {
            if (!holds_result_marker(final_))
                throw InputError(final_.string(), "--out", final_.string(),
                                 fmt::format("exists, is not empty and holds no {} marker (not a folder tribo wrote): "
                                             "refusing to replace it; choose another --out or remove it yourself",
                                             result_marker));
            if (replace != Replace::overwrite)
                throw InputError(final_.string(), "--out", final_.string(),
                                 "holds an earlier tribo result: pass --overwrite to replace it");
        }
    }
    staging_ = final_.string() + fmt::format(".partial-{}", static_cast<long>(::getpid()));
    std::error_code ec;
    if (holds_result_marker(staging_)) fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec) throw OutputError(final_.string(), "cannot create the output folder (" + ec.message() + ")");
    write(result_marker, marker_text(run_id_, "staging"));
}

StagedDirectory::~StagedDirectory() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(staging_, ec);
    }
}

void StagedDirectory::write(const std::string& name, const std::string& content) const {
    write_file_atomically(staging_ / name, content);
}

void StagedDirectory::move_into_place(const fs::path& target, const std::string& state) {
    write(result_marker, marker_text(run_id_, state));
    std::error_code ec;
    if (fs::exists(target, ec)) {
        // One atomic exchange (Linux renameat2): at every instant `target` holds a complete result.
        if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
            fs::remove_all(staging_, ec);  // now the replaced result
            committed_ = true;
            return;
        }
        // Filesystems without the exchange: move the old aside, the new in, then drop the old.
        const fs::path old = target.string() + fmt::format(".old-{}", static_cast<long>(::getpid()));
        fs::rename(target, old, ec);
        if (ec) throw OutputError(target.string(), "cannot replace the existing folder (" + ec.message() + ")");
        fs::rename(staging_, target, ec);
        if (ec) {
            const std::string why = ec.message();
            fs::rename(old, target, ec);
            throw OutputError(target.string(), "cannot move the results into place (" + why + ")");
        }
        fs::remove_all(old, ec);
    } else {
        fs::rename(staging_, target, ec);
        if (ec) throw OutputError(target.string(), "cannot move the results into place (" + ec.message() + ")");
    }
    committed_ = true;
}

void StagedDirectory::commit() { move_into_place(final_, "complete"); }

fs::path StagedDirectory::commit_interrupted() {
    fs::path target = final_.string() + ".interrupted";
    std::error_code ec;
    if (fs::exists(target, ec) && !(fs::is_directory(target, ec) && (fs::is_empty(target, ec) || holds_result_marker(target))))
        target = final_.string() + fmt::format(".interrupted-{}", static_cast<long>(::getpid()));
    move_into_place(target, "interrupted");
    return target;
}

std::string CsvRows::str() const {
    std::string s;
    std::string c = comment;
    while (!c.empty()) {
        const auto nl = c.find('\n');
        s += "# " + c.substr(0, nl) + "\n";
        c = nl == std::string::npos ? "" : c.substr(nl + 1);
    }
    for (std::size_t i = 0; i < columns.size(); ++i) s += (i ? "," : "") + columns[i];
    s += "\n";
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) s += (i ? "," : "") + row[i];
        s += "\n";
    }
    return s;
}

namespace {
std::vector<std::size_t> widths(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> w(header.size(), 0);
    for (std::size_t i = 0; i < header.size(); ++i) w[i] = header[i].size();
    for (const auto& r : rows)
        for (std::size_t i = 0; i < r.size() && i < w.size(); ++i) w[i] = std::max(w[i], r[i].size());
    return w;
}
}  // namespace

std::string TextTable::str() const {
    const auto w = widths(header, rows);
    auto line = [&](const std::vector<std::string>& cells) {
        std::string s;
        for (std::size_t i = 0; i < w.size(); ++i)
            s += fmt::format("{:>{}}", i < cells.size() ? cells[i] : "", w[i]) + (i + 1 < w.size() ? "  " : "");
        return s + "\n";
    };
    std::string s = line(header);
    std::size_t total = 0;
    for (auto x : w) total += x + 2;
    s += std::string(total > 2 ? total - 2 : 0, '-') + "\n";
    for (const auto& r : rows) s += line(r);
    return s;
}

std::string TextTable::markdown() const {
    std::string s = "|";
    for (const auto& h : header) s += " " + h + " |";
    s += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) s += "---:|";
    s += "\n";
    for (const auto& r : rows) {
        s += "|";
        for (const auto& c : r) s += " " + c + " |";
        s += "\n";
    }
    return s;
}

std::string print(const Table& t) {
    std::string s = t.title + "\n" + t.text.str();
    for (const auto& n : t.notes) s += "  " + n + "\n";
    return s;
}

std::string markdown(const Table& t) {
    std::string s = "### " + t.title + "\n\n" + t.text.markdown() + "\n";
    for (const auto& n : t.notes) s += n + "\n\n";
    return s;
}

std::string sci(double v, int digits) { return std::isnan(v) ? "nan" : fmt::format("{:.{}e}", v, digits); }
std::string fixed(double v, int digits) { return std::isnan(v) ? "nan" : fmt::format("{:.{}f}", v, digits); }

}  // namespace tribo::io
