#include "study/design/design_study.h"

#include "input/dem_case.h"
#include "input/design_file.h"
#include "input/toml_lines.h"
#include "input/unpublished.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "study/design/design_analysis.h"
#include "study/design/design_optimum.h"
#include "study/design/design_outcomes.h"
#include "study/design/design_tables.h"
#include "study/job/input_runs.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>

namespace tribo::study {

namespace {

struct Study {
    model::DesignSpec spec;
    model::DemCase base;  // the sample with the study's declared inputs in force
    std::vector<std::string> outcomes;
};

model::DemCase sample_case(const Context& ctx, const std::string& path, const std::string& inputs_file) {
    const model::DemCase c = input::load_dem_case(path, ctx.materials_default());
    if (inputs_file.empty()) return c;
    const input::InputOverlay ov = input::load_input_overlay(inputs_file, input::load_declared_inputs(c.unpublished_path));
    return case_at(path, ov.values, ov.path);
}

Study load_study(const Context& ctx, const std::string& file) {
    // The outcome names depend on the sample (its species and parameter sets): read it first.
    Study st;
    st.spec = input::load_design(file, [&](const std::string& sample_path, const std::string& inputs_path) {
        st.base = sample_case(ctx, sample_path, inputs_path);
        return design_outcome_names(st.base);
    });
    st.outcomes = design_outcome_names(st.base);
    return st;
}

std::vector<DesignJob> design_jobs(const Study& st, const std::vector<DesignPoint>& points) {
    std::vector<DesignJob> jobs;
    for (int r = 0; r < st.spec.replicates; ++r)  // replicate-major: every point once before any twice
        for (std::size_t i = 0; i < points.size(); ++i) jobs.push_back({"design", static_cast<int>(i), r, design_seed(st.spec, r), points[i]});
    return jobs;
}

std::vector<DesignJob> confirmation_jobs(const Study& st, const std::string& role, const DesignPoint& p) {
    std::vector<DesignJob> jobs;
    for (int r = 0; r < st.spec.confirmation_replicates; ++r) jobs.push_back({role, 0, r, confirmation_seed(st.spec, r), p});
    return jobs;
}

std::size_t outcome_index(const Study& st, const std::string& name) {
    return static_cast<std::size_t>(std::find(st.outcomes.begin(), st.outcomes.end(), name) - st.outcomes.begin());
}

// The surfaces the choice needs (objectives, constrained outcomes) and a few for the report.
std::vector<OutcomeSurface> fit_surfaces(const Study& st, const std::vector<PointSummary>& points) {
    std::vector<std::string> names;
    for (const auto& o : st.spec.objectives) names.push_back(o.outcome);
    for (const auto& c : st.spec.constraints) names.push_back(c.outcome);
    for (const char* extra : {"avg_bulk_charge_C", "mass_throughput_kg_h", "pw_area_rate_m2_s", "pp_over_pw"})
        if (outcome_index(st, extra) < st.outcomes.size()) names.push_back(extra);
    std::vector<OutcomeSurface> out;
    std::set<std::string> done;
    for (const auto& n : names)
        if (done.insert(n).second) out.push_back(fit_outcome_surface(points, outcome_index(st, n), n, static_cast<int>(st.spec.seed % 1000)));
    return out;
}

bool outside_ranges(const model::DesignSpec& s, const DesignPoint& p) {
    for (const auto& v : s.variables) {
        const double x = p.at(v.name);
        if (v.kind == model::VariableKind::choice ? std::find(v.values.begin(), v.values.end(), x) == v.values.end()
                                                  : (x < v.min || x > v.max))
            return true;
    }
    return false;
}

Confirmation confirmation_of(const Study& st, const std::string& design, const DesignPoint& p, const std::vector<DesignRun>& runs,
                             const std::vector<const OutcomeSurface*>& objectives) {
    Confirmation c;
    c.design = design;
    c.values = p;
    c.outside_ranges = outside_ranges(st.spec, p);
    c.objective_values.resize(st.spec.objectives.size());
    for (const DesignRun& r : runs) {
        ++c.runs;
        if (!r.complete()) {
            c.clogged += r.outcome.incomplete.find("clog") != std::string::npos ? 1 : 0;
            c.rejected = true;  // a clogged or time-limited replicate: the design is not chosen
            continue;
        }
        ++c.complete;
        for (std::size_t k = 0; k < st.spec.objectives.size(); ++k) {
            const double v = r.outcome.values[outcome_index(st, st.spec.objectives[k].outcome)];
            if (std::isfinite(v)) c.objective_values[k].push_back(v);
        }
    }
    // The surfaces' predictions, clamped into the unit cube for a design outside the ranges.
    std::vector<double> u = unit_of(st.spec, p);
    for (double& x : u) x = std::clamp(x, 0.0, 1.0);
    for (const OutcomeSurface* o : objectives) {
        const auto pr = o->predict(u);
        c.predicted.push_back(pr.mean), c.predicted_sd.push_back(std::sqrt(pr.variance));
    }
    return c;
}

struct Outcome {
    std::vector<DesignRun> runs;
    std::vector<PointSummary> points;
    std::vector<OutcomeSurface> surfaces;
    OutcomeSurface clog;
    std::vector<Candidate> candidates;
    std::vector<FrontPoint> front;
    std::vector<Confirmation> confirmations;
    int chosen = -1;  // index into confirmations, or -1: no candidate confirmed
    int from_cache = 0, run_now = 0;
};

std::vector<DesignRun> run_or_stop(const Study& st, const std::vector<DesignJob>& jobs, const DesignRunSettings& rs, Outcome& out,
                                   const std::string& cache_file) {
    const RunEvaluator eval = [&](const model::DemCase& c, const std::atomic<bool>* stop) {
        return evaluate_design_run(c, st.spec.near_field, stop);
    };
    const DesignRunsResult r = run_design_jobs(jobs, st.base, st.spec, st.outcomes, eval, rs);
    out.from_cache += r.from_cache;
    out.run_now += r.run_now;
    if (r.stopped) throw io::Interrupted("interrupted: the runs done are cached in " + cache_file + "; rerun to resume");
    return r.runs;
}

void confirm(const Study& st, const DesignRunSettings& rs, const std::string& cache_file, int max_candidates, Outcome& out) {
    std::vector<const OutcomeSurface*> obj;
    for (const auto& o : st.spec.objectives)
        for (const auto& s : out.surfaces)
            if (s.outcome == o.outcome) obj.push_back(&s);
    const DesignPoint paper = paper_design(st.base, st.spec);
    const auto paper_runs = run_or_stop(st, confirmation_jobs(st, "confirm-paper", paper), rs, out, cache_file);
    out.runs.insert(out.runs.end(), paper_runs.begin(), paper_runs.end());
    for (int k = 0; k < std::min<int>(max_candidates, static_cast<int>(out.candidates.size())); ++k) {
        const std::string role = fmt::format("confirm-chosen-{}", k + 1);
        const auto runs = run_or_stop(st, confirmation_jobs(st, role, out.candidates[k].values), rs, out, cache_file);
        out.runs.insert(out.runs.end(), runs.begin(), runs.end());
        out.confirmations.push_back(confirmation_of(st, fmt::format("chosen-{}", k + 1), out.candidates[k].values, runs, obj));
        if (!out.confirmations.back().rejected) {
            out.chosen = static_cast<int>(out.confirmations.size()) - 1;
            break;
        }
    }
    out.confirmations.push_back(confirmation_of(st, "paper", paper, paper_runs, obj));
}

Outcome analyse(const Study& st, const DesignStudyOptions& o, const std::atomic<bool>* stop) {
    Outcome out;
    const std::string cache_file = o.out.empty() ? "" : (std::filesystem::path(o.out + ".cache") / "runs.cache").string();
    if (!cache_file.empty()) std::filesystem::create_directories(o.out + ".cache");
    const DesignRunSettings rs{cache_file, o.jobs, o.quiet, stop};
    const std::vector<DesignPoint> points = design_points(st.spec, st.spec.points, static_cast<int>(st.spec.seed % 100000));
    out.runs = run_or_stop(st, design_jobs(st, points), rs, out, cache_file);
    out.points = summarise_points(st.spec, out.runs, st.spec.points, st.outcomes.size());
    out.surfaces = fit_surfaces(st, out.points);
    out.clog = fit_clog_surface(out.points, static_cast<int>(st.spec.seed % 1000));
    std::map<std::string, OutcomeSurface> by_name;
    for (const auto& s : out.surfaces) {
        if (!s.surface) throw InputError(st.spec.source_file, "objectives", s.outcome, "fewer than 3 design points have a complete run with this outcome");
        by_name[s.outcome] = s;
    }
    out.candidates = propose_designs(st.spec, st.base, by_name, out.clog);
    out.front = predicted_front(st.spec, st.base, by_name, out.clog, 4096);
    confirm(st, rs, cache_file, o.max_candidates, out);
    return out;
}

std::string summary_text(const Study& st, const Outcome& out, const io::Table& confirmation) {
    std::string s = fmt::format("Design study {} ({}): {} points x {} replicates over {} variables; {} runs from the cache, {} run now.\n",
                                st.spec.name, st.spec.source_file, st.spec.points, st.spec.replicates, st.spec.variables.size(),
                                out.from_cache, out.run_now);
    int clogged = 0, incomplete = 0;
    for (const auto& r : out.runs)
        if (!r.complete()) ++incomplete, clogged += r.outcome.incomplete.find("clog") != std::string::npos ? 1 : 0;
    s += fmt::format("{} runs incomplete ({} clogged): counted, never averaged.\n", incomplete, clogged);
    if (out.chosen < 0) s += "No candidate was confirmed (none found feasible, or every confirmed one clogged).\n";
    else
        s += fmt::format("Chosen design: {} (confirmed by {} fresh replicates, none clogged).\n",
                         point_text(out.confirmations[static_cast<std::size_t>(out.chosen)].values), st.spec.confirmation_replicates);
    for (const io::Table& t : {surface_table(out.surfaces), candidates_table(st.spec, out.candidates), confirmation}) {
        s += '\n';
        s += io::print(t);
    }
    return s;
}

void write_results(io::StagedDirectory& dir, const Context& ctx, const Study& st, const Outcome& out, const DesignStudyOptions& o,
                   const io::Table& conf, const std::string& summary) {
    dir.write("design.csv", runs_csv(st.spec, st.outcomes, out.runs).str());
    dir.write("points.csv", points_csv(st.spec, st.outcomes, out.points).str());
    dir.write("surface.csv", surface_table(out.surfaces).csv_rows().str());
    dir.write("candidates.csv", candidates_table(st.spec, out.candidates).csv_rows().str());
    if (st.spec.objectives.size() == 2) dir.write("pareto.csv", front_csv(st.spec, out.front).str());
    dir.write("confirmation.csv", conf.csv_rows().str());
    dir.write("design.txt", summary);
    if (out.chosen >= 0) {
        std::filesystem::create_directories(dir.file("chosen"));
        const auto& c = out.confirmations[static_cast<std::size_t>(out.chosen)];
        dir.write("chosen/case.toml", input::resolved_toml(case_at_point(st.base, st.spec, c.values, confirmation_seed(st.spec, 0))));
    }
    dir.write("design.toml", io::read_whole_file(st.spec.source_file));
    dir.write("run.toml", input::TomlLines()
                              .comment("resolved configuration; the design file as given is design.toml beside this")
                              .add("program", "tribo")
                              .add("command_line", ctx.command_line)
                              .add("design", st.spec.source_file)
                              .add("sample", st.spec.sample_case)
                              .add("inputs", st.spec.inputs_file)
                              .add("near_field", st.spec.near_field)
                              .add("seed", static_cast<long long>(st.spec.seed))
                              .add("points", st.spec.points)
                              .add("replicates", st.spec.replicates)
                              .add("confirmation_replicates", st.spec.confirmation_replicates)
                              .add("max_clog_fraction", max_clog_fraction)
                              .add("cache", o.out + ".cache/runs.cache")
                                                            .str());
    dir.commit();
}

}  // namespace

void run_design_study(const Context& ctx, const DesignStudyOptions& o, const std::atomic<bool>* stop) {
    const Study st = load_study(ctx, o.design_file);
    // The result folder is claimed before any run: a second study writing to the same --out (and
    // so to the same cache) is refused at once, not after its runs.
    std::unique_ptr<io::StagedDirectory> dir;
    if (!o.out.empty()) dir = std::make_unique<io::StagedDirectory>(o.out, replace_policy(ctx));
    const Outcome out = analyse(st, o, stop);
    const io::Table conf = confirmation_table(st.spec, out.confirmations);
    const std::string summary = summary_text(st, out, conf);
    std::cout << summary;
    if (dir) {
        write_results(*dir, ctx, st, out, o, conf, summary);
        std::cout << "wrote " << o.out << "\n";
    }
}

}  // namespace tribo::study
