#include "app/output.h"

#include "cases/input_error.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tribo::app {

void write_file_atomically(const fs::path& path, const std::string& content) {
    const fs::path tmp = path.string() + fmt::format(".tmp-{}", static_cast<long>(::getpid()));
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path.string(), "(output file)", path.string(), "cannot be written");
        out << content;
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw InputError(path.string(), "(output file)", path.string(), "write failed");
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path.string(), "(output file)", path.string(), "cannot be renamed into place");
    }
}

StagedDirectory::StagedDirectory(fs::path final_path) : final_(std::move(final_path)) {
    if (final_.filename().empty()) final_ = final_.parent_path();
    const std::string leaf = final_.filename().string();
    if (leaf.empty() || leaf == "." || leaf == "..")
        throw InputError(final_.string(), "--out", final_.string(), "name a result folder, not the current, parent or root folder");
    // A result folder is replaced as a whole when complete: refuse to replace anything that is
    // not one of ours (every tribo result folder holds a run.toml).
    std::error_code probe;
    if (fs::exists(final_, probe)) {
        if (!fs::is_directory(final_, probe))
            throw InputError(final_.string(), "--out", final_.string(), "exists and is not a folder");
        if (!fs::is_empty(final_, probe) && !fs::exists(final_ / "run.toml", probe))
            throw InputError(final_.string(), "--out", final_.string(),
                             "exists, is not empty and holds no run.toml (not a tribo result folder): refusing to replace it");
    }
    staging_ = final_.string() + fmt::format(".partial-{}", static_cast<long>(::getpid()));
    std::error_code ec;
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec) throw InputError(final_.string(), "--out", final_.string(), "cannot create the output folder (" + ec.message() + ")");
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

void StagedDirectory::commit() {
    std::error_code ec;
    const fs::path old = final_.string() + fmt::format(".old-{}", static_cast<long>(::getpid()));
    const bool had_old = fs::exists(final_);
    if (had_old) {
        fs::rename(final_, old, ec);
        if (ec) throw InputError(final_.string(), "--out", final_.string(), "cannot replace the existing folder (" + ec.message() + ")");
    }
    fs::rename(staging_, final_, ec);
    if (ec) {
        if (had_old) fs::rename(old, final_, ec);
        throw InputError(final_.string(), "--out", final_.string(), "cannot move the results into place");
    }
    if (had_old) fs::remove_all(old, ec);
    committed_ = true;
}

std::string CsvTable::str() const {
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

}  // namespace tribo::app
