#include "study/campaigns/dem_all.h"
#include "input/dem_case.h"
#include "study/core/agreement.h"
#include "study/core/bulk_columns.h"
#include "study/core/samples.h"
#include "study/job/input_runs.h"

#include "dem/geometry/stl_writer.h"
#include "input/csv_table.h"
#include "input/toml_lines.h"
#include "io/exit_status.h"
#include "io/interrupt.h"
#include "model/input_error.h"
#include "study/core/parallel.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <filesystem>
#include <iostream>
#include <map>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace fs = std::filesystem;

std::vector<SampleResult> run_all_samples(const std::string& cases_dir, const AllOptions& o, const std::atomic<bool>* stop) {
    const std::vector<std::string> files = sample_case_files(cases_dir);
    const input::CsvTable exp = input::CsvTable::load(cases_dir + "/paper/experiments.csv");
    auto experiment = [&](SampleResult& s) {
        for (std::size_t k = 0; k < exp.rows(); ++k)
            if (exp.text(k, "case_id") == s.id && exp.text(k, "condition") == s.condition) {
                s.has_experiment = true;
                s.experiment_C = exp.number(k, "bulk_charge_C");
                s.ci95_C = exp.number(k, "ci95_C");
            }
    };
    std::vector<SampleResult> all;
    std::map<std::string, std::string> file_of_folder;  // each run's result folder, and the case file it came from
    const auto claim = [&](const SampleResult& s, const std::string& file) {
        const std::string folder = sample_folder_name(s.id, s.condition);
        const auto [it, fresh] = file_of_folder.emplace(folder, file);
        if (!fresh)
            throw InputError(file, "case.name", s.id,
                             "the sample " + it->second + " has this name too: their runs would share the result folder " +
                                 folder + "; give each sample its own name");
    };
    for (const std::string& f : files) {
        SampleResult s;
        s.c = o.overlay ? case_at(f, o.overlay->values, o.overlay->path) : input::load_dem_case(f);
        if (!o.near_field) s.c.charging.near_field = false;
        s.id = s.c.name;
        s.condition = condition_of(s.c);
        experiment(s);
        claim(s, f);
        all.push_back(s);
        // Table 8's no-baffle column: the neutralised SSSS PTFE samples through the bare tube.
        if (s.id.rfind("ssss-ptfe", 0) == 0) {
            SampleResult nb = s;
            nb.c.charger.baffle = false;
            for (auto& sp : nb.c.species) sp.has_initial_charge = true, sp.initial_charge_C = 0.0;
            nb.condition = condition_of(nb.c);
            nb.has_experiment = false;
            experiment(nb);
            claim(nb, f);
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
            if (!o.out.empty()) jo.out = o.out + "/" + sample_folder_name(all[k].id, all[k].condition);
            all[k].r = run_dem_job(all[k].c, jo);
        },
        stop,
        [&](std::size_t done, std::size_t n) {
            if (!o.quiet) std::cerr << fmt::format("\r  dem --all: {}/{} runs done ({} threads)   ", done, n, threads) << std::flush;
        });
    if (!o.quiet) std::cerr << "\n";
    return all;
}

std::array<double, 3> bulk_by_set(const DemJobResult& r) {
    std::array<double, 3> b{0.0, 0.0, 0.0};
    for (const ChargeResult& c : r.charges) {
        if (c.channel == "min") b[0] = c.bulk_exit_C;
        if (c.channel == "avg") b[1] = c.bulk_exit_C;
        if (c.channel == "max") b[2] = c.bulk_exit_C;
    }
    return b;
}

Table comparison_table(const std::vector<SampleResult>& results) {
    Table t;
    t.title = "Bulk charge at the exit: DEM (min / avg / max parameter sets) against the experiments (Tables 8-9)";
    t.columns = {Column("sample", "sample"), Column("condition", "condition")};
    for (const Column& c : bulk_columns()) t.columns.push_back(c);
    t.columns.insert(t.columns.end(),
                {Column("experiment_avg_inside_range", "avg inside"),
                 Column("experiment_ci_intersects_range", "CI intersects"),
                 Column("clogged_or_time_limit", "run")});
    AgreementCount baffle, no_baffle;
    for (const SampleResult& s : results) {
        const auto [lo, av, hi] = bulk_by_set(s.r);
        const Agreement g = agreement(s.experiment_C, s.ci95_C, lo, hi);
        const bool in = s.has_experiment && g.inside, cross = s.has_experiment && g.intersects;
        const bool bad_run = s.r.run.clogged || s.r.run.time_limit_reached;
        if (s.has_experiment) (s.condition == "baffle" ? baffle : no_baffle).add(g);
        const bool has = s.has_experiment;
        std::vector<Cell> row{s.id, s.condition};
        for (const Cell& c : bulk_cells({lo, av, hi}, has, s.experiment_C, s.ci95_C)) row.push_back(c);
        row.insert(row.end(), {has ? yes_no(in) : differ("-", Cell()), has ? yes_no(cross) : differ("-", Cell()),
                               differ(bad_run ? "CLOGGED/LIMIT" : "ok", bad_run ? "1" : "0")});
        t.add(std::move(row));
    }
    t.notes.push_back(fmt::format("Samples with a published number: {}. Experimental average inside the DEM's min-max "
                                  "range (stricter than the paper's criterion): {} of {}. Experimental 95% CI intersecting the range "
                                  "(the criterion of the paper's \"12 of 15\"; tribo paper sets the paper's count beside it): {} of {}.",
                                  baffle.n, baffle.inside, baffle.n, baffle.intersects, baffle.n));
    t.notes.push_back(fmt::format("No-baffle check (Table 8, neutralised PTFE through the bare tube): average inside {} of "
                                  "{}, CI intersecting {} of {}.",
                                  no_baffle.inside, no_baffle.n, no_baffle.intersects, no_baffle.n));
    return t;
}

void write_all_samples(const Context& ctx, const std::string& out, int jobs, bool quiet, bool near_field) {
    if (out.empty()) throw InputError("command line", "--out", "", "give the result folder");
    StagedDirectory dir(out, replace_policy(ctx));
    AllOptions ao;
    ao.near_field = near_field;
    ao.out = dir.file("").string();
    if (!ao.out.empty() && ao.out.back() == '/') ao.out.pop_back();
    ao.jobs = jobs;
    ao.quiet = quiet;
    ao.command_line = ctx.command_line;
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = run_all_samples(ctx.cases_dir, ao, &install_interrupt_handler());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Table t = comparison_table(results);
    double worst_ratio = 0.0;
    for (const auto& r : results) worst_ratio = std::max(worst_ratio, r.r.max_force_to_weight);
    std::string text = print(t) + fmt::format("Largest electrostatic force / weight at a contact: {:.3e}. "
                                              "Wall time of --all: {:.1f} s on {} threads.\n"
                                              "Predictor-only: cases/predictor/five-part.toml (no particle-"
                                              "particle parameters for most pairs).\n",
                                              worst_ratio, wall, worker_count(jobs));
    std::cout << text;
    dir.write("comparison.txt", text);
    dir.write("comparison.csv", t.csv_rows().str());
    dir.write("run.toml", input::TomlLines()
                              .comment("provenance: every sample's own folder holds its resolved case and seed")
                              .add("program", "tribo")
                              .add("version", program_version())
                              .add("command_line", ctx.command_line)
                              .add("near_field", near_field)
                              .str());
    if (install_interrupt_handler().load()) {
        const auto kept = dir.commit_interrupted();
        throw Interrupted("interrupted: what was computed is in " + kept.string() + " (" + out +
                          " was not touched)");
    }
    dir.commit();
    std::cout << "wrote " << dir.final_path().string() << "\n";
    int failing = 0;
    for (const auto& r : results) failing += !r.r.summary.failed_checks.empty();
    if (failing > 0)
        throw ChecksFailed(fmt::format("{} of {} runs failed a physical check (see their summary.txt)", failing,
                                       results.size()));
    std::string incomplete;
    for (const auto& r : results)
        if (!r.r.summary.incomplete.empty()) incomplete += fmt::format("\n  {}-{}: {}", r.id, r.condition, r.r.summary.incomplete);
    if (!incomplete.empty()) throw RunIncomplete("incomplete runs (their summary.txt says so):" + incomplete);
}

void write_geometry_stl(const std::string& stl, double pitch_deg, double thickness_mm, double step_deg, int segments,
                        double segment_angle_deg, double segment_gap_mm) {
    if (pitch_deg == 0.0) throw InputError("command line", "--pitch", "0", "the baffle needs a nonzero twist");
    if (!(thickness_mm > 0.0 && thickness_mm < 9.5))
        throw InputError("command line", "--thickness-mm", fmt::format("{}", thickness_mm), "must lie in (0, 9.5)");
    if (!(step_deg > 0.0 && step_deg <= 90.0))
        throw InputError("command line", "--angle-step-deg", fmt::format("{}", step_deg), "must lie in (0, 90]");
    if (segments < 1 || segments > 10)
        throw InputError("command line", "--segments", fmt::format("{}", segments), "must be a whole number from 1 to 10");
    if (!(segment_angle_deg >= 0.0 && segment_angle_deg <= 360.0))
        throw InputError("command line", "--segment-angle-deg", fmt::format("{}", segment_angle_deg), "must lie in [0, 360]");
    if (!(segment_gap_mm >= 0.0 && segment_gap_mm <= 1000.0))
        throw InputError("command line", "--segment-gap-mm", fmt::format("{}", segment_gap_mm), "must lie in [0, 1000]");
    geometry::BaffleStackParams p;
    p.segment.twist = pitch_deg * std::numbers::pi / 180.0;
    p.segment.thickness = thickness_mm * 1e-3;
    p.segments = segments;
    p.segment_angle = segment_angle_deg * std::numbers::pi / 180.0;
    p.gap = segment_gap_mm * 1e-3;
    const geometry::BaffleStack baffle(p);
    geometry::BaffleMeshOptions mesh;
    mesh.angle_step_deg = step_deg;
    try {
        geometry::write_baffle_stl(stl, baffle, mesh);
        std::filesystem::path tube = stl;
        tube.replace_filename(tube.stem().string() + "-tube.stl");
        // The tube from the lowest segment's bottom edge to the collar's top (the case defaults).
        geometry::write_tube_stl(tube, geometry::Tube(9.5e-3, baffle.z_bottom(), 75e-3), step_deg);
        std::cout << "wrote " << stl << " and " << tube.string() << "\n";
    } catch (const std::runtime_error& e) {
        throw InputError(stl, "--stl", stl, e.what());
    }
}

}  // namespace tribo::study
