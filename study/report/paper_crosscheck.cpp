#include "study/report/paper_crosscheck.h"

#include "input/csv_table.h"
#include "input/toml_access.h"
#include "io/input_file.h"

#include <fmt/format.h>
#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace tribo::study {

std::string crosscheck_section(const std::string& dem_results, const io::StagedDirectory& dir, ShippedCrosscheck& counts) {
    const std::string folder = dem_results + "/crosscheck";
    std::string s = "## 7. Our DEM against LIGGGHTS (beyond the paper)\n\n";
    if (!std::filesystem::exists(folder + "/crosscheck.csv"))
        return s + "Not shipped: `mpiexec -n 2 tribo crosscheck --out " + folder + "` makes it (hours: LIGGGHTS' mesh).\n\n";
    const std::vector<CrosscheckRow> rows = read_crosscheck_csv(folder + "/crosscheck.csv");
    counts.baffle = count(rows, 0.05, true);
    counts.bare_tube = count(rows, 0.05, false);
    counts.shipped = true;
    const toml::value step_value = toml::find(input::parse_toml_file(folder + "/run.toml").root, "baffle_mesh_step_deg");
    const double step = step_value.is_integer() ? static_cast<double>(step_value.as_integer()) : step_value.as_floating();
    const io::TextTable md = crosscheck_table(rows);
    dir.write("crosscheck.csv", io::read_whole_file(folder + "/crosscheck.csv"));
    s += fmt::format(
        "The same cases in three series over seeds, no near field in any: our engine on the exact helicoid (`tribo`), "
        "LIGGGHTS 3.8 (`tribo dem --engine liggghts`: LIGGGHTS' Hertz contacts, its primitive tube and a {0}-degree "
        "mesh of our baffle, with our insertion, bookkeeping and charging in each step), and our engine on the same "
        "{0}-degree mesh (`charger.baffle_surface = \"mesh\"`). Means +- 95% CI half-widths over seeds, the seed count "
        "in brackets; a difference agrees when it lies within sqrt(h_a^2 + h_b^2). The last column is the mesh's own "
        "effect on our engine. Shipped from `{1}` (its `run.toml` has the command), not rerun.\n\n",
        step, folder);
    s += md.markdown() + "\n";
    s += counts_line(counts.baffle, true, step, 0.05) + "\n";
    if (counts.bare_tube.quantities > 0) s += counts_line(counts.bare_tube, false, step, 0.05) + "\n";
    s += "\n";
    s += "Both engines book with the same kernels, so a difference is contact model or geometry. The baffle's mesh is "
         "geometry, and the last column measures it on our engine alone: on the facets no sphere slides, because each kink "
         "between two facets is a small impact that the area bookkeeping counts (docs/performance.md), and a finer mesh "
         "makes the kinks smaller but more frequent. The engines also ride over the facets differently (ours: one contact "
         "at the nearest point of the mesh; LIGGGHTS: a contact per triangle), so they need not agree on the same mesh "
         "either. The bare-tube rows hold no mesh: there the remaining differences (LIGGGHTS' total-displacement shear "
         "spring against our incremental one, its tube without rims, the charges of a step's start for every contact "
         "against ours one contact after the other) are what is tested.\n\n";
    return s;
}

}  // namespace tribo::study
