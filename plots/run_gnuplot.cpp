#include "plots/run_gnuplot.h"

#include "plots/text.h"
#include "plots/validate.h"

#include <fmt/format.h>
#include <gnuplot-iostream.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tribo::plots::detail {

namespace {

std::string read_all(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && (s[b] == '\n' || s[b] == ' ')) ++b;
    return s.substr(b);
}

// The shell line popen runs. gnuplot's stderr and exit status go to files; `cat` then drains
// whatever gnuplot did not read, so that our writes never meet a closed pipe (SIGPIPE) when
// gnuplot is missing or stops early, and the pipe's own status is always 0.
std::string shell_line(const GnuplotRun& run) {
    return fmt::format("{{ {} -d 2>{}; echo $? >{}; cat >/dev/null; }}", shell_word(run.program),
                       shell_word(run.err.string()), shell_word(run.status.string()));
}

}  // namespace

void run_gnuplot(const GnuplotRun& run) {
    try {
        Gnuplot gp(shell_line(run));
        gp << "png_file = " << gnuplot_string(run.png.string()) << "\n";
        gp << "svg_file = " << gnuplot_string(run.svg.string()) << "\n";
        gp << "load " << gnuplot_string(run.script.string()) << "\n";
        gp << "exit" << std::endl;
    } catch (const std::ios_base::failure& e) {  // popen failed: no shell, no processes left
        throw std::runtime_error(fmt::format("cannot start gnuplot ({})", e.what()));
    }  // ~Gnuplot closes the pipe and waits for gnuplot to finish
    const std::string status = trimmed(read_all(run.status));
    std::string err = trimmed(read_all(run.err));
    if (err.size() > 2000) err = err.substr(0, 2000) + " ...";  // the first error is what matters
    if (status == "127") throw std::runtime_error(fmt::format("gnuplot program '{}' not found ({})", run.program, err));
    if (status != "0")
        throw std::runtime_error(fmt::format("gnuplot ('{}') failed with exit status {}: {}", run.program,
                                             status.empty() ? "unknown" : status, err.empty() ? "(no message)" : err));
    if (!is_png(run.png)) throw std::runtime_error(fmt::format("gnuplot did not write a complete PNG {}", run.png.string()));
    if (!is_svg(run.svg)) throw std::runtime_error(fmt::format("gnuplot did not write a complete SVG {}", run.svg.string()));
}

}  // namespace tribo::plots::detail
