#pragma once
// Files that appear together or not at all: each is written under a temporary name in its final
// folder, and commit() renames them all into place. Whatever was not committed (and every
// scratch file) is removed by the destructor, also when an exception unwinds.
#include <filesystem>
#include <string>
#include <vector>

namespace tribo::plots::detail {

class StagedFiles {
public:
    StagedFiles();  // draws the token that makes this set's temporary names unique
    ~StagedFiles();
    StagedFiles(const StagedFiles&) = delete;
    StagedFiles& operator=(const StagedFiles&) = delete;

    // The temporary name under which `final_path` is to be written (FINAL.tmp-TOKEN).
    std::filesystem::path stage(const std::filesystem::path& final_path);
    // A helper file beside `near` (NEAR.SUFFIX.tmp-TOKEN), removed in any case.
    std::filesystem::path scratch(const std::filesystem::path& near, const std::string& suffix);

    // Renames every staged file into place, replacing files of those names. If a rename fails,
    // the files it replaced are put back (no mixed set of old and new is left) and
    // std::runtime_error names the file.
    void commit();

private:
    std::string token_;
    std::vector<std::filesystem::path> finals_, temps_, scratch_;
    bool committed_ = false;
};

// Writes `content` to `path` (binary, truncating); throws std::runtime_error naming the path.
void write_text_file(const std::filesystem::path& path, const std::string& content);

}  // namespace tribo::plots::detail
