#include "plots/staged_files.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tribo::plots::detail {

StagedFiles::StagedFiles() {
    std::random_device rd;  // a fresh source per set: two threads writing one name do not collide
    token_ = fmt::format("{}-{:08x}{:08x}", static_cast<long>(::getpid()), rd(), rd());
}

StagedFiles::~StagedFiles() {
    std::error_code ec;
    if (!committed_)
        for (const fs::path& t : temps_) fs::remove(t, ec);
    for (const fs::path& s : scratch_) fs::remove(s, ec);
}

fs::path StagedFiles::stage(const fs::path& final_path) {
    finals_.push_back(final_path);
    temps_.push_back(final_path.string() + ".tmp-" + token_);
    return temps_.back();
}

fs::path StagedFiles::scratch(const fs::path& near, const std::string& suffix) {
    scratch_.push_back(near.string() + "." + suffix + ".tmp-" + token_);
    return scratch_.back();
}

void StagedFiles::commit() {
    // 1. Set the files being replaced aside; 2. move the new ones in; 3. drop the old ones. A
    // failure in 1 or 2 puts everything back as it was.
    std::vector<fs::path> backups(finals_.size());
    auto restore = [&](std::size_t moved) {
        std::error_code ignored;
        for (std::size_t j = 0; j < moved; ++j) fs::remove(finals_[j], ignored);
        for (std::size_t j = 0; j < finals_.size(); ++j)
            if (!backups[j].empty()) fs::rename(backups[j], finals_[j], ignored);
    };
    for (std::size_t i = 0; i < finals_.size(); ++i) {
        std::error_code ec;
        if (!fs::exists(finals_[i], ec)) continue;
        const fs::path backup = finals_[i].string() + ".old-" + token_;
        fs::rename(finals_[i], backup, ec);
        if (ec) {
            restore(0);
            throw std::runtime_error(fmt::format("cannot replace {} ({})", finals_[i].string(), ec.message()));
        }
        backups[i] = backup;
    }
    for (std::size_t i = 0; i < finals_.size(); ++i) {
        std::error_code ec;
        fs::rename(temps_[i], finals_[i], ec);
        if (ec) {
            restore(i);
            throw std::runtime_error(fmt::format("cannot rename {} into place ({})", finals_[i].string(), ec.message()));
        }
    }
    committed_ = true;
    std::error_code ignored;
    for (const fs::path& b : backups)
        if (!b.empty()) fs::remove(b, ignored);
}

void write_text_file(const fs::path& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot create {} ({})", path.string(), std::strerror(errno)));
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

}  // namespace tribo::plots::detail
