// write_figure: check the figure, stage the CSV and the script, let gnuplot render the script to
// staged PNG and SVG names, and rename the four files into place together.
#include "plots/figure.h"

#include "plots/check_figure.h"
#include "plots/csv_text.h"
#include "plots/run_gnuplot.h"
#include "plots/script_text.h"
#include "plots/staged_files.h"

#include <fmt/format.h>

#include <stdexcept>

namespace fs = std::filesystem;

namespace tribo::plots {

namespace {

void check_folder(const fs::path& dir) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) throw std::runtime_error(fmt::format("the output folder {} does not exist", dir.string()));
    if (!fs::is_directory(st)) throw std::runtime_error(fmt::format("the output path {} is not a folder", dir.string()));
}

WrittenFigure write_checked(const Figure& f, const fs::path& dir, const std::string& gnuplot_program) {
    detail::check_figure(f);
    check_folder(dir);
    const WrittenFigure out{(dir / (f.name + ".csv")).string(), (dir / (f.name + ".gp")).string(),
                            (dir / (f.name + ".png")).string(), (dir / (f.name + ".svg")).string()};
    for (const std::string& name : {out.csv, out.script, out.png, out.svg}) {
        std::error_code ec;
        const fs::file_status st = fs::status(name, ec);
        if (fs::exists(st) && !fs::is_regular_file(st))
            throw std::runtime_error(fmt::format("{} exists and is not a regular file", name));
    }
    detail::StagedFiles files;
    const fs::path csv = files.stage(out.csv), script = files.stage(out.script);
    const fs::path png = files.stage(out.png), svg = files.stage(out.svg);
    detail::write_text_file(csv, detail::csv_text(f));
    detail::write_text_file(script, detail::script_text(f));
    detail::run_gnuplot({gnuplot_program, script, png, svg, files.scratch(out.script, "err"),
                         files.scratch(out.script, "commands")});
    files.commit();
    return out;
}

}  // namespace

WrittenFigure write_figure(const Figure& f, const fs::path& dir, const std::string& gnuplot_program) {
    try {
        return write_checked(f, dir, gnuplot_program);
    } catch (const std::exception& e) {
        throw std::runtime_error(
            fmt::format("plots: figure '{}' ({}.{{csv,gp,png,svg}}): {}", f.name, (dir / f.name).string(), e.what()));
    }
}

}  // namespace tribo::plots
