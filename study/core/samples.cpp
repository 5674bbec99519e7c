#include "study/core/samples.h"

#include <algorithm>
#include <filesystem>

namespace tribo::study {

std::vector<std::string> sample_case_files(const std::string& cases_dir) {
    std::vector<std::string> files;
    for (const auto& f : std::filesystem::directory_iterator(std::filesystem::path(cases_dir) / "samples"))
        if (f.path().extension() == ".toml") files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace tribo::study
