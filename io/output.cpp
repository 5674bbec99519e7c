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
