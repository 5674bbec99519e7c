#pragma once
// A fresh folder under the system's temporary folder, removed with everything in it at the end
// of the test; and the figures the tests write.
#include "plots/figure.h"

#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace tribo::plots::testing {

class TempDir {
public:
    TempDir() {
        std::random_device rd;
        path_ = std::filesystem::temp_directory_path() /
                ("tribo-plots-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::vector<std::string> entries() const {  // names of everything inside, hidden files too
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(path_)) names.push_back(e.path().filename().string());
        return names;
    }

private:
    std::filesystem::path path_;
};

// Two points series on linear axes: the smallest figure gnuplot renders.
inline Figure small_figure(const std::string& name) {
    Figure f;
    f.name = name;
    f.title = "small";
    f.x_label = "time (s)";
    f.y_label = "charge (C)";
    f.series.push_back({"a", Style::points, {0.0, 1.0, 2.0}, {1.0, 4.0, 9.0}, {}, {}});
    return f;
}

}  // namespace tribo::plots::testing
