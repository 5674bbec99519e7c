#include "study/paper_crosscheck.h"

#include "cases/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tribo::study {

std::string crosscheck_section(const std::string& dem_results, const io::StagedDirectory& dir, CrosscheckCounts& counts) {
    const std::string folder = dem_results + "/crosscheck";
    std::string s = "## 7. Our DEM against LIGGGHTS (beyond the paper)\n\n";
    if (!std::filesystem::exists(folder + "/crosscheck.csv"))
        return s + "Not shipped: `mpiexec -n 2 tribo crosscheck --out " + folder + "` makes it (hours: LIGGGHTS' mesh).\n\n";
    const cases::CsvTable t = cases::CsvTable::load(folder + "/crosscheck.csv");
    counts.shipped = true;
    counts.min_seeds = 1 << 30;
    io::TextTable md;
    md.header = {"case", "quantity", "tribo", "LIGGGHTS", "LIGGGHTS - tribo", "agree"};
    for (std::size_t k = 0; k < t.rows(); ++k) {
        const double a = t.number(k, "tribo_mean"), ha = t.number(k, "tribo_ci95"), b = t.number(k, "liggghts_mean"),
                     hb = t.number(k, "liggghts_ci95"), d = t.number(k, "difference"), hd = t.number(k, "combined_ci95");
        const bool agree = std::abs(d) <= hd;  // recomputed from the numbers, not read from the flag
        const int na = static_cast<int>(t.count(k, "tribo_seeds")), nb = static_cast<int>(t.count(k, "liggghts_seeds"));
        counts.min_seeds = std::min({counts.min_seeds, na, nb});
        ++counts.quantities;
        counts.agree += agree;
        counts.narrow += ha <= 0.05 * std::abs(a) && hb <= 0.05 * std::abs(b);
        md.rows.push_back({t.text(k, "case"), t.text(k, "quantity") + " [" + t.text(k, "unit") + "]",
                           fmt::format("{:.4g} +- {:.2g} ({})", a, ha, na), fmt::format("{:.4g} +- {:.2g} ({})", b, hb, nb),
                           fmt::format("{:+.3g} +- {:.2g} ({:+.1f}%)", d, hd, 100.0 * d / std::abs(a)), agree ? "yes" : "NO"});
    }
    std::ifstream in(folder + "/crosscheck.csv");
    std::stringstream copy;
    copy << in.rdbuf();
    dir.write("crosscheck.csv", copy.str());
    s += "The same cases on our engine and on LIGGGHTS 3.8 (`tribo dem --engine liggghts`: LIGGGHTS' Hertz contacts, "
         "its primitive tube and a 3-degree mesh of our baffle, with our insertion, bookkeeping and charging in each "
         "step), no near field on either, over seeds (means +- 95% CI half-widths over seeds, the seed count in "
         "brackets); a quantity agrees when the difference lies within sqrt(h_tribo^2 + h_LIGGGHTS^2). Shipped from `" +
         folder + "` (its `run.toml` has the command), not rerun.\n\n";
    s += md.markdown() + "\n";
    s += fmt::format("{} of {} quantities agree; {} of {} have both CI half-widths under 5% of the mean; at least {} seeds "
                     "per case and engine.\n\n",
                     counts.agree, counts.quantities, counts.narrow, counts.quantities, counts.min_seeds);
    s += "A difference is LIGGGHTS' contact model or geometry against ours, not bookkeeping: both engines book with the "
         "same kernels. Candidates: the baffle's flat facets (up to about 8 um off the helicoid on the 3-degree mesh, "
         "and a contact that slides across them books what the facets give: docs/performance.md), LIGGGHTS' shear "
         "spring (total displacement, ours incremental), its infinite tube without rims, and within one step the "
         "charges of the step's start for every contact (ours one contact after the other).\n\n";
    return s;
}

}  // namespace tribo::study
