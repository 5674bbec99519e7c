#include "study/dem_all.h"
#include "cases/dem_case.h"

#include "study/parallel.h"
#include "cases/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace fs = std::filesystem;

std::vector<SampleResult> run_all_samples(const std::string& cases_dir, const AllOptions& o, const std::atomic<bool>* stop) {
    std::vector<std::string> files;
    for (const auto& f : fs::directory_iterator(fs::path(cases_dir) / "samples"))
        if (f.path().extension() == ".toml") files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    const cases::CsvTable exp = cases::CsvTable::load(cases_dir + "/paper/experiments.csv");
    auto experiment = [&](SampleResult& s) {
        for (std::size_t k = 0; k < exp.rows(); ++k)
            if (exp.text(k, "case_id") == s.id && exp.text(k, "condition") == s.condition) {
                s.has_experiment = true;
                s.experiment_C = exp.number(k, "bulk_charge_C");
                s.ci95_C = exp.number(k, "ci95_C");
            }
    };
    std::vector<SampleResult> all;
    for (const std::string& f : files) {
        SampleResult s;
        s.c = cases::load_dem_case(f);
        s.id = s.c.name;
        s.condition = "baffle";
        experiment(s);
        all.push_back(s);
        // Table 8's no-baffle column: the neutralised SSSS PTFE samples through the bare tube.
        if (s.id.rfind("ssss-ptfe", 0) == 0) {
            SampleResult nb = s;
            nb.c.charger.baffle = false;
            for (auto& sp : nb.c.species) sp.has_initial_charge = true, sp.initial_charge_C = 0.0;
            nb.condition = "no-baffle";
            nb.has_experiment = false;
            experiment(nb);
            all.push_back(nb);
        }
    }
    const int threads = worker_count(o.jobs);
    parallel_for(
        all.size(), o.jobs,
        [&](std::size_t k) {
            DemJobOptions jo;
            jo.quiet = true;
            jo.stop = stop;
            jo.command_line = o.command_line;
            if (!o.out.empty()) jo.out = fmt::format("{}/{}-{}", o.out, all[k].id, all[k].condition);
            all[k].r = run_dem_job(all[k].c, jo);
        },
        stop,
        [&](std::size_t done, std::size_t n) {
            if (!o.quiet) std::cerr << fmt::format("\r  dem --all: {}/{} runs done ({} threads)   ", done, n, threads) << std::flush;
        });
    if (!o.quiet) std::cerr << "\n";
    return all;
}

Table comparison_table(const std::vector<SampleResult>& results) {
    Table t;
    t.title = "Bulk charge at the exit: DEM (min / avg / max parameter sets) against the experiments (Tables 8-9)";
    t.text.header = {"sample", "condition", "DEM min [C]", "DEM avg [C]", "DEM max [C]", "experiment [C]", "+- 95% CI [C]",
                     "avg inside", "CI intersects", "run"};
    t.csv.columns = {"sample", "condition", "dem_min_C", "dem_avg_C", "dem_max_C", "experiment_C", "experiment_ci95_C",
                     "experiment_avg_inside_range", "experiment_ci_intersects_range", "clogged_or_time_limit"};
    int n = 0, inside = 0, intersects = 0, nb_n = 0, nb_inside = 0, nb_intersects = 0;
    for (const SampleResult& s : results) {
        double lo = 0, av = 0, hi = 0;
        for (const ChargeResult& c : s.r.charges) {
            if (c.channel == "min") lo = c.bulk_exit_C;
            if (c.channel == "avg") av = c.bulk_exit_C;
            if (c.channel == "max") hi = c.bulk_exit_C;
        }
        const double a = std::min(lo, hi), b = std::max(lo, hi);
        const bool in = s.has_experiment && s.experiment_C >= a && s.experiment_C <= b;
        const bool cross = s.has_experiment && s.experiment_C + s.ci95_C >= a && s.experiment_C - s.ci95_C <= b;
        const bool bad_run = s.r.run.clogged || s.r.run.time_limit_reached;
        if (s.has_experiment && s.condition == "baffle") ++n, inside += in, intersects += cross;
        if (s.has_experiment && s.condition == "no-baffle") ++nb_n, nb_inside += in, nb_intersects += cross;
        t.text.rows.push_back({s.id, s.condition, sci(lo, 3), sci(av, 3), sci(hi, 3),
                               s.has_experiment ? sci(s.experiment_C, 3) : "not published",
                               s.has_experiment ? sci(s.ci95_C, 2) : "-", s.has_experiment ? (in ? "yes" : "no") : "-",
                               s.has_experiment ? (cross ? "yes" : "no") : "-", bad_run ? "CLOGGED/LIMIT" : "ok"});
        t.csv.rows.push_back({s.id, s.condition, fmt::format("{:.6e}", lo), fmt::format("{:.6e}", av), fmt::format("{:.6e}", hi),
                              s.has_experiment ? fmt::format("{:.6e}", s.experiment_C) : "",
                              s.has_experiment ? fmt::format("{:.6e}", s.ci95_C) : "", s.has_experiment ? (in ? "1" : "0") : "",
                              s.has_experiment ? (cross ? "1" : "0") : "", bad_run ? "1" : "0"});
    }
    t.notes.push_back(fmt::format("Samples with a published number: {}. Experimental average inside the DEM's min-max "
                                  "range (the paper's criterion): {} of {} (the paper's own model: 8 of 11). "
                                  "Experimental 95% CI intersecting the range: {} of {}.",
                                  n, inside, n, intersects, n));
    t.notes.push_back(fmt::format("No-baffle check (Table 8, neutralised PTFE through the bare tube): average inside {} of "
                                  "{}, CI intersecting {} of {}.",
                                  nb_inside, nb_n, nb_intersects, nb_n));
    return t;
}

}  // namespace tribo::study
