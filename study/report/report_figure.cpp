#include "study/report/report_figure.h"

#include <fmt/format.h>

#include <filesystem>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

std::string embed_figure(const plots::Figure& f, const StagedDirectory& dir) {
    const std::filesystem::path figures = dir.file("figures");
    std::filesystem::create_directories(figures);
    plots::write_figure(f, figures);
    return fmt::format("![{0}](figures/{1}.png)\n\n*{0}* (data `figures/{1}.csv`; vector `figures/{1}.svg`; script "
                       "`figures/{1}.gp`)\n\n",
                       f.title, f.name);
}

}  // namespace tribo::study
