#include "study/report/dem_comparison.h"

#include "study/core/bulk_columns.h"

#include "input/csv_table.h"

#include <fmt/format.h>

namespace tribo::study {

using namespace tribo::io;  // tables

DemComparison dem_comparison(const std::string& samples_dir) {
    const input::CsvTable c = input::CsvTable::load(samples_dir + "/comparison.csv");
    DemComparison d;
    Table& t = d.table;
    t.title = "Bulk charge at the exit: DEM (min / avg / max parameter sets) against the experiments (Tables 8-9)";
    t.columns = {Column("sample", "sample"), Column("condition", "condition")};
    for (const Column& c : bulk_columns()) t.columns.push_back(c);  // the experiment's CSV cells: as read
    t.columns.insert(t.columns.end(), {Column("", "avg inside").text_only(), Column("", "CI intersects").text_only()});
    for (std::size_t k = 0; k < c.rows(); ++k) {
        const std::string id = c.text(k, "sample"), cond = c.text(k, "condition");
        const std::array<double, 3> r{c.number(k, "dem_min_C"), c.number(k, "dem_avg_C"), c.number(k, "dem_max_C")};
        const bool has = !c.text(k, "experiment_C").empty();
        // The criteria recomputed from the numbers (agreement.h), not read back from the flags.
        const Agreement g = has ? agreement(c.number(k, "experiment_C"), c.number(k, "experiment_ci95_C"), r[0], r[2]) : Agreement{};
        const bool in = g.inside, x = g.intersects;
        if (cond == "baffle") d.baffle_range[id] = r;
        if (cond == "no-baffle") d.no_baffle_range[id] = r;
        if (has && cond == "baffle") d.baffle.add(g);
        if (has && cond == "no-baffle") d.no_baffle.add(g);
        t.add({id, cond, r[0], r[1], r[2],
               differ(has ? sci(c.number(k, "experiment_C"), 3) : "not published", c.text(k, "experiment_C")),
               differ(has ? sci(c.number(k, "experiment_ci95_C"), 2) : "-", c.text(k, "experiment_ci95_C")),
               has ? (in ? "yes" : "no") : "-", has ? (x ? "yes" : "no") : "-"});
    }
    t.notes.push_back(fmt::format("Experimental average inside the DEM's min-max range: {} of {}. Experimental 95% CI "
                                  "intersecting the range, the criterion of the paper's \"12 of 15\": {} of {} (the paper's "
                                  "own counts on each criterion: the agreement counts at the top). "
                                  "No-baffle runs (neutralised PTFE, bare tube): inside {} of {}, intersecting {} of {}.",
                                  d.baffle.inside, d.baffle.n, d.baffle.intersects, d.baffle.n, d.no_baffle.inside,
                                  d.no_baffle.n, d.no_baffle.intersects, d.no_baffle.n));
    return d;
}

}  // namespace tribo::study
