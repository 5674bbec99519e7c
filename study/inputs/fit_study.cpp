#include "study/inputs/fit_study.h"
#include "study/inputs/fit_model.h"

#include "input/calibration_targets.h"
#include "input/toml_lines.h"
#include "input/unpublished.h"
#include "io/interrupt.h"
#include "io/progress.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "numerics/byte_digest.h"
#include "numerics/sobol_design.h"
#include "study/core/parallel.h"
#include "study/core/samples.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace tribo::study {

namespace fs = std::filesystem;

namespace {

// Table 9 prints three significant digits in nC: half the last digit, as a uniform error.
constexpr double printed_range_sd_C = 0.005e-9 / 1.7320508075688772;

std::string hex_digest(const std::vector<std::string>& parts) {
    numerics::ByteDigest d;
    for (const std::string& p : parts) d.add(p.data(), p.size());
    return fmt::format("{:016x}", d.h);
}

// The calibration targets of s.targets_path, each naming a sample of the cases folder.
std::vector<model::CalibrationTarget> load_targets(const Context& ctx, const FitSettings& s) {
    std::vector<std::string> known;
    for (const std::string& f : sample_case_files(ctx.cases_dir)) known.push_back(fs::path(f).stem().string());
    return input::load_calibration_targets(s.targets_path, known, "--targets");
}

// A target row from a case's three outputs (case_outputs' order) starting at `at`.
FitRow row_of(const model::CalibrationTarget& target, const numerics::Evaluation& e, std::size_t at) {
    FitRow r;
    r.target = target;
    r.low_C = e.values[at];
    r.high_C = e.values[at + 1];
    r.pp_over_pw = e.values[at + 2];
    r.pp_over_pw_se = e.std_errors[at + 2];
    return r;
}

std::string near_field_line(bool near_field) {
    return near_field ? "" : "The runs leave out the near field of Eq. 22 (--no-near-field; study/job/input_runs.h says why).\n";
}

// The provenance both result folders of tribo fit open their run.toml with.
input::TomlLines provenance(const Context& ctx, const FitSettings& s) {
    input::TomlLines t;
    t.add("program", "tribo")
        .add("version", program_version())
        .add("command_line", s.command_line)
        .add("targets", s.targets_path)
        .add("unpublished", ctx.cases_dir + "/unpublished.toml");
    return t;
}

}  // namespace

bool FitRow::ends_within_25pct() const { return std::abs(end_error(false)) <= 0.25 && std::abs(end_error(true)) <= 0.25; }

std::string targets_rows_text(const std::vector<FitRow>& rows) {
    std::string s = fmt::format("{:<18} {:>11} {:>11} {:>8} {:>11} {:>11} {:>8} {:>16} {:>16} {:>7}\n", "case", "low [nC]", "paper",
                                "error", "high [nC]", "paper", "error", "PP/PW", "paper +- CI", "inside");
    int pp_inside = 0, ends_within = 0;
    for (const FitRow& r : rows) {
        pp_inside += r.pp_inside_ci() ? 1 : 0;
        ends_within += r.ends_within_25pct() ? 1 : 0;
        s += fmt::format("{:<18} {:>11.3f} {:>11.3f} {:>7.1f}% {:>11.3f} {:>11.3f} {:>7.1f}% {:>9.4f}+-{:.4f} {:>9.4f}+-{:.4f} {:>7}\n",
                         r.target.case_id, r.low_C * 1e9, r.target.sim_range_low_C * 1e9, 100 * r.end_error(false),
                         r.high_C * 1e9, r.target.sim_range_high_C * 1e9, 100 * r.end_error(true), r.pp_over_pw,
                         1.96 * r.pp_over_pw_se, r.target.pp_over_pw, r.target.pp_over_pw_ci95, r.pp_inside_ci() ? "yes" : "no");
    }
    s += fmt::format("PP/PW inside its CI: {} of {} rows; both range ends within 25%: {} of {} rows\n", pp_inside, rows.size(),
                     ends_within, rows.size());
    return s;
}

std::string targets_check_csv(const std::vector<FitRow>& rows, const std::string& at) {
    std::string chk = "# the DEM at " + at + " per target case: PP/PW inside the paper's 95% CI; both sorted range ends "
                      "within 25% of the paper's\ncase,pp_over_pw,pp_over_pw_ci95,paper_pp_over_pw,paper_ci95,pp_inside_ci,"
                      "low_error,high_error,ends_within_25pct\n";
    for (const FitRow& r : rows)
        chk += fmt::format("{},{:.6g},{:.4g},{:.6g},{:.4g},{},{:.4f},{:.4f},{}\n", r.target.case_id, r.pp_over_pw, 1.96 * r.pp_over_pw_se,
                           r.target.pp_over_pw, r.target.pp_over_pw_ci95, r.pp_inside_ci() ? 1 : 0, r.end_error(false),
                           r.end_error(true), r.ends_within_25pct() ? 1 : 0);
    return chk;
}

bool FitRow::pp_inside_ci() const { return std::abs(pp_over_pw - target.pp_over_pw) <= target.pp_over_pw_ci95; }

double FitRow::end_error(bool high) const {
    const double paper = high ? target.sim_range_high_C : target.sim_range_low_C;
    return ((high ? high_C : low_C) - paper) / std::abs(paper);
}

std::vector<numerics::Target> fit_targets(const std::vector<model::CalibrationTarget>& t) {
    std::vector<numerics::Target> out;
    for (const auto& r : t) {
        out.push_back({r.case_id, r.case_id + " range low", r.sim_range_low_C, printed_range_sd_C});
        out.push_back({r.case_id, r.case_id + " range high", r.sim_range_high_C, printed_range_sd_C});
        out.push_back({r.case_id, r.case_id + " PP/PW", r.pp_over_pw, r.pp_over_pw_ci95 / 1.959964});
    }
    return out;
}

CaseModel dem_case_model(const std::string& cases_dir, const std::atomic<bool>* stop, bool near_field) {
    return [cases_dir, stop, near_field](const std::string& case_id, const std::map<std::string, double>& values) {
        return run_figures(case_at(cases_dir + "/samples/" + case_id + ".toml", values, "tribo fit"), stop, near_field);
    };
}

namespace {

// The command line's choices checked before any file is read: how many inputs, which method.
void check_fit_method(const FitSettings& s, const std::string& cli) {
    if (s.inputs.empty() || s.inputs.size() > 4)
        throw InputError(cli, "--inputs", fmt::format("{} inputs", s.inputs.size()), "fit one to four declared inputs (issue 15)");
    if (s.method != "surface" && s.method != "direct")
        throw InputError(cli, "--method", s.method, "expected surface or direct");
}

// --fixed: declared values held in every run (an input file; readings by name), never fitted;
// their text goes into o.fixed.
std::map<std::string, double> fixed_values(const FitSettings& s, const model::DeclaredInputs& decl, FitOutcome& o) {
    std::map<std::string, double> fixed;
    if (!s.fixed_file.empty()) {
        const input::InputOverlay f = input::load_input_overlay(s.fixed_file, decl);
        if (!f.ci95_low.empty() || !f.ci95_high.empty())
            throw InputError(s.fixed_file, f.ci95_low.empty() ? "ci95_high" : "ci95_low", "", "a --fixed file gives values, not CIs");
        for (const auto& [name, v] : f.values) {
            const std::string text = input::input_value_text(*input::find_input(decl, name), v);
            if (std::find(s.inputs.begin(), s.inputs.end(), name) != s.inputs.end())
                throw InputError(s.fixed_file, "inputs." + name, text, "is fitted (--inputs): it cannot also be fixed");
            fixed[name] = v;
            o.fixed[name] = text;
        }
    }
    return fixed;
}

// What the cached runs depend on: the declared inputs, the materials, the --fixed file and every
// target case file, as one digest, with the near-field setting.
std::string cache_fingerprint(const Context& ctx, const FitSettings& s, const std::string& decl_path,
                              const std::vector<model::CalibrationTarget>& targets) {
    std::vector<std::string> fingerprint_parts{io::read_whole_file(decl_path), io::read_whole_file(ctx.materials_path())};
    if (!s.fixed_file.empty()) fingerprint_parts.push_back(io::read_whole_file(s.fixed_file));
    for (const auto& t : targets) fingerprint_parts.push_back(io::read_whole_file(ctx.cases_dir + "/samples/" + t.case_id + ".toml"));
    return fmt::format("data {}; near field {}", hex_digest(fingerprint_parts), s.near_field ? "on" : "off");
}

// The surface method: its design run first with every (point, case) as one job of the pool, so
// that both cores work; then the fit on the quadratic surface and its leave-one-out error.
void fit_on_surface(FitModel& m, const numerics::FitProblem& problem, const numerics::FitOptions& fo, const FitSettings& s,
                    std::chrono::steady_clock::time_point start, const std::atomic<bool>* stop, FitOutcome& o) {
    const int k = static_cast<int>(o.ranges.size());
    const std::vector<std::string>& case_ids = m.case_ids();
    numerics::SurfaceOptions so;
    so.points = s.points;
    // The design the surface method evaluates (numerics/least_squares.cpp).
    const int n = s.points > 0 ? s.points : 3 * numerics::quadratic_terms(k);
    std::vector<std::vector<double>> design = numerics::sobol_design(k, n, 0);
    const std::vector<double> centre(k, 0.5);
    if (std::find(design.begin(), design.end(), centre) == design.end()) design.insert(design.begin(), centre);
    const std::size_t jobs = design.size() * case_ids.size();
    parallel_for(
        jobs, s.jobs,
        [&](std::size_t j) {
            m.case_eval(case_ids[j % case_ids.size()], numerics::from_unit(o.ranges, design[j / case_ids.size()]));
        },
        stop,
        [&](std::size_t done, std::size_t all) {
            if (!s.quiet)
                std::cerr << "\r" << io::progress_line(double(done) / double(all),
                                                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                                                       fmt::format("fit design: {}/{} runs", done, all))
                          << std::flush;
        });
    if (!s.quiet) std::cerr << "\n";
    if (stop && stop->load()) throw io::Interrupted("interrupted: the runs done are cached in " + s.out + ".cache; rerun to resume");
    m.design_stage = true;
    const numerics::SurfaceFit sf = numerics::fit_via_surface(problem, so, fo);
    m.design_stage = false;
    o.fit = sf.fit;
    o.design = sf.design;
    for (const auto& u : sf.design) o.design_outputs.push_back(m.full(numerics::from_unit(o.ranges, u)).values);
    for (std::size_t q = 0; q < sf.surface.loo_rms.size(); ++q) {
        double scale = 0.0;
        for (const auto& row : o.design_outputs) scale += std::abs(row[q]) / double(o.design_outputs.size());
        if (scale > 0.0) o.surface_loo_rms_max_rel = std::max(o.surface_loo_rms_max_rel, sf.surface.loo_rms[q] / scale);
    }
}

}  // namespace

FitOutcome run_fit(const Context& ctx, const FitSettings& s, const CaseModel& model, const std::atomic<bool>* stop) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const std::string cli = "command line";
    check_fit_method(s, cli);
    const auto targets = load_targets(ctx, s);
    const std::string decl_path = ctx.cases_dir + "/unpublished.toml";
    const model::DeclaredInputs decl = input::load_declared_inputs(decl_path);
    FitOutcome o;
    o.ranges = numeric_ranges(decl, s.inputs, cli + " --inputs");
    if (s.points < 0) throw InputError(cli, "--points", std::to_string(s.points), "must be 0 (automatic) or positive");
    const int k = static_cast<int>(o.ranges.size());
    if (s.method == "surface" && s.points > 0 && s.points < numerics::quadratic_terms(k))
        throw InputError(cli, "--points", std::to_string(s.points),
                         fmt::format("a quadratic in {} inputs needs at least {} points", k, numerics::quadratic_terms(k)));

    std::map<std::string, double> fixed = fixed_values(s, decl, o);
    std::vector<std::string> case_ids;
    for (const auto& t : targets) case_ids.push_back(t.case_id);
    CaseCaches caches(case_ids, s.inputs, s.out.empty() ? "" : s.out + ".cache", cache_fingerprint(ctx, s, decl_path, targets));
    FitModel m(model, caches, o.ranges, std::move(fixed), case_ids, s.jobs, stop);
    const numerics::Model full = [&m](const std::vector<double>& x) { return m.full(x); };
    numerics::FitProblem problem{o.ranges, {}, fit_targets(targets), full};
    numerics::FitOptions fo;
    fo.scale_covariance = s.scale_covariance;
    if (s.method == "surface") {
        fit_on_surface(m, problem, fo, s, start, stop, o);
    } else {
        fo.fd_step = 0.05;  // the DEM is repeatable for a seed but not smooth below a few % of a range
        // Steps far below the finite-difference step only chase that roughness (a 2-input fit on
        // the samples crawled through 30 DEM points with steps of 1e-5 of a range): stop there.
        fo.step_tol_u = 1e-3;
        o.fit = numerics::fit_least_squares(problem, fo);
    }
    // The DEM at the fitted values: the check of every target.
    const numerics::Evaluation at = full(o.fit.values);
    for (std::size_t c = 0; c < targets.size(); ++c) o.rows.push_back(row_of(targets[c], at, 3 * c));
    o.runs = caches.runs();
    for (const auto& [point, why] : m.incomplete()) o.incomplete_runs.push_back(point + ": " + why);
    o.near_field = s.near_field;
    o.scale_covariance = s.scale_covariance;
    o.wall_s = std::chrono::duration<double>(clock::now() - start).count();
    return o;
}

std::string fit_text(const FitOutcome& o) {
    const numerics::FitResult& f = o.fit;
    std::string s = "Fit of declared unpublished inputs against the paper's own simulation (simulation_calibration.csv; never "
                    "against experiments)\n";
    s += near_field_line(o.near_field);
    if (!o.fixed.empty()) {
        s += "Held in every run (--fixed, not fitted):";
        for (const auto& [name, v] : o.fixed) s += " " + name + " = " + v;
        s += "\n";
    }
    s += "\n";
    s += fmt::format("{:<22} {:>12} {:>12} {:>25}  {}\n", "input", "value", "std error", "95% CI", "range");
    for (std::size_t i = 0; i < f.names.size(); ++i)
        s += fmt::format("{:<22} {:>12.4g} {:>12.3g} {:>12.4g} .. {:<10.4g}  [{:.4g}, {:.4g}] {}{}\n", f.names[i], f.values[i],
                         f.std_errors[i], f.ci95_low[i], f.ci95_high[i], o.ranges[i].low, o.ranges[i].high,
                         o.ranges[i].log_scale ? "log" : "linear", f.at_bound[i] ? "  AT A BOUND" : "");
    s += fmt::format("\nchi^2 {:.3g} on {} degrees of freedom; {} iterations, {}converged ({})\n", f.chi2, f.dof, f.iterations,
                     f.converged ? "" : "not ", f.stop);
    if (o.scale_covariance)
        s += fmt::format("CIs scaled by the misfit (--scale-covariance): covariance x chi^2/dof = {:.3g}, Student's t quantile "
                         "{:.4g} on {} dof\n",
                         f.dof > 0 ? std::max(1.0, f.chi2 / f.dof) : 1.0, f.quantile, f.dof);
    else if (f.dof > 0 && f.chi2 > f.dof)
        s += fmt::format("CIs from the targets' uncertainties alone: chi^2/dof = {:.3g} > 1, so they understate the uncertainty "
                         "of this fit (--scale-covariance widens them by sqrt(chi^2/dof))\n",
                         f.chi2 / f.dof);
    if (!o.design.empty())
        s += fmt::format("response surface: {} design points; largest leave-one-out RMS / output scale {:.3f}\n", o.design.size(),
                         o.surface_loo_rms_max_rel);
    s += "\nCorrelation of the fitted inputs (how well they are identified; near +-1: only a combination is):\n";
    for (std::size_t i = 0; i < f.names.size(); ++i) {
        s += fmt::format("  {:<22}", f.names[i]);
        for (std::size_t j = 0; j < f.names.size(); ++j) s += fmt::format(" {:>7.3f}", f.correlation[i][j]);
        s += "\n";
    }
    if (!f.unidentified.empty()) s += fmt::format("  {} direction(s) not identified by the targets\n", f.unidentified.size());
    s += "\nThe DEM at the fitted values against each target (ends sorted; issue 15: PP/PW inside its CI, ends within 25%):\n";
    s += targets_rows_text(o.rows);
    s += "\nLeave one case out (refit without it; the shift of each input in units of its standard error, and the chi^2 the "
         "refit predicts for the case left out):\n";
    for (const auto& l : f.leave_one_out) {
        s += fmt::format("  without {:<18}", l.group);
        if (!l.refitted) {
            s += " not refitted (too few targets left)\n";
            continue;
        }
        for (std::size_t i = 0; i < l.values.size(); ++i) s += fmt::format(" {}={:.4g} ({:+.2f} sd)", f.names[i], l.values[i], l.shift_in_sigma[i]);
        s += fmt::format("; predicted chi^2 {:.3g}\n", l.predicted_chi2);
    }
    s += fmt::format("\n{} DEM runs made by this call (any others came from the cache), {:.0f} s wall\n", o.runs, o.wall_s);
    if (!o.incomplete_runs.empty()) {
        s += fmt::format("{} incomplete runs (clogged or time-limited), left out of the response surface:\n", o.incomplete_runs.size());
        for (const std::string& r : o.incomplete_runs) s += fmt::format("  {}\n", r);
    }
    return s;
}

void write_fit(const Context& ctx, const FitSettings& s, const std::atomic<bool>* stop) {
    if (s.out.empty()) throw InputError("command line", "--out", "", "tribo fit writes a result folder: give --out DIR");
    io::StagedDirectory dir(s.out, replace_policy(ctx));
    const FitOutcome o = [&] {
        try {
            return run_fit(ctx, s, dem_case_model(ctx.cases_dir, stop, s.near_field), stop);
        } catch (const io::Interrupted&) {  // a run cut short: the finished ones are in the cache
            throw io::Interrupted("interrupted: the runs done are cached in " + s.out + ".cache; rerun to resume");
        }
    }();
    const numerics::FitResult& f = o.fit;
    const std::string text = fit_text(o);
    if (!s.quiet) std::cout << text;
    dir.write("fit.txt", text);

    std::string csv = "# fitted declared inputs (SI units of each input), 95% CI (numerics/least_squares.h)\n"
                      "input,value,std_error,ci95_low,ci95_high,at_bound,range_low,range_high,scale\n";
    for (std::size_t i = 0; i < f.names.size(); ++i)
        csv += fmt::format("{},{:.9g},{:.6g},{:.9g},{:.9g},{},{},{},{}\n", f.names[i], f.values[i], f.std_errors[i], f.ci95_low[i],
                           f.ci95_high[i], f.at_bound[i] ? 1 : 0, o.ranges[i].low, o.ranges[i].high,
                           o.ranges[i].log_scale ? "log" : "linear");
    dir.write("fit.csv", csv);

    std::string res = "# residual per target at the fit (on the surface) and of the DEM run at the fitted values\n"
                      "case,target,paper,surface,sigma,weighted_residual,dem_check\n";
    for (std::size_t t = 0; t < f.residuals.size(); ++t) {
        const auto& r = f.residuals[t];
        const FitRow& row = o.rows[t / 3];
        const double check = t % 3 == 0 ? row.low_C : t % 3 == 1 ? row.high_C : row.pp_over_pw;
        res += fmt::format("{},{},{:.6g},{:.6g},{:.4g},{:.4g},{:.6g}\n", r.group, r.name, r.target, r.model, r.sigma, r.weighted, check);
    }
    dir.write("residuals.csv", res);

    // The figures per target row, as the DEM at the fitted values gives them (read by tribo paper).
    dir.write("targets_check.csv", targets_check_csv(o.rows, "the fitted values"));

    std::string loo = "# leave one case out: refit without it\nleft_out,input,refit_value,shift,shift_in_sd,predicted_chi2\n";
    for (const auto& l : f.leave_one_out)
        for (std::size_t i = 0; i < l.values.size(); ++i)
            loo += fmt::format("{},{},{:.9g},{:.6g},{:.4g},{:.4g}\n", l.group, f.names[i], l.values[i], l.shift[i],
                               l.shift_in_sigma[i], l.predicted_chi2);
    dir.write("leave_one_out.csv", loo);

    std::string cor = "input";
    for (const auto& n : f.names) cor += "," + n;
    cor += "\n";
    for (std::size_t i = 0; i < f.names.size(); ++i) {
        cor += f.names[i];
        for (double v : f.correlation[i]) cor += fmt::format(",{:.6f}", v);
        cor += "\n";
    }
    dir.write("correlation.csv", cor);

    std::string runs = "# the design's DEM runs: unit coordinates, input values, then per case low_C,high_C,pp_over_pw\npoint";
    for (const auto& n : f.names) runs += ",u_" + n;
    for (const auto& n : f.names) runs += "," + n;
    for (const FitRow& r : o.rows) runs += fmt::format(",{0}_low_C,{0}_high_C,{0}_pp_over_pw", r.target.case_id);
    runs += "\n";
    for (std::size_t p = 0; p < o.design.size(); ++p) {
        runs += std::to_string(p);
        for (double u : o.design[p]) runs += fmt::format(",{:.9g}", u);
        for (double x : numerics::from_unit(o.ranges, o.design[p])) runs += fmt::format(",{:.9g}", x);
        for (double y : o.design_outputs[p]) runs += fmt::format(",{:.6g}", y);
        runs += "\n";
    }
    dir.write("design_runs.csv", runs);

    // The calibrated inputs as a case's [inputs] table (tribo dem-results --inputs FILE).
    std::string inputs = "# Calibrated declared inputs: tribo fit against the paper's own simulation only.\n"
                         "# Use: tribo dem-results --inputs FILE (every sample with these values in force).\n[inputs]\n";
    for (std::size_t i = 0; i < f.names.size(); ++i) inputs += fmt::format("{} = {:.9g}\n", input::toml_string(f.names[i]), f.values[i]);
    const model::DeclaredInputs decl = input::load_declared_inputs(ctx.cases_dir + "/unpublished.toml");
    for (const auto& [name, v] : o.fixed)  // held, not fitted: no CI
        inputs += fmt::format("{} = {}  # fixed (--fixed)\n", input::toml_string(name),
                              input::find_input(decl, name)->categorical() ? input::toml_string(v) : v);
    inputs += "\n# 95% confidence intervals of the fit (numerics/least_squares.h), for the honest interval\n[ci95_low]\n";
    for (std::size_t i = 0; i < f.names.size(); ++i) inputs += fmt::format("{} = {:.9g}\n", input::toml_string(f.names[i]), f.ci95_low[i]);
    inputs += "\n[ci95_high]\n";
    for (std::size_t i = 0; i < f.names.size(); ++i) inputs += fmt::format("{} = {:.9g}\n", input::toml_string(f.names[i]), f.ci95_high[i]);
    dir.write("calibrated_inputs.toml", inputs);

    dir.write("run.toml", provenance(ctx, s)
                              .add("inputs", s.inputs)
                              .add("method", s.method)
                              .add("near_field", s.near_field)
                              .add("scale_covariance", s.scale_covariance)
                              .add("fixed", s.fixed_file)
                              .add("design_points", static_cast<int>(o.design.size()))
                              .add("dem_runs_made", o.runs)
                              .add("wall_s", o.wall_s, 4)
                              .comment("each run uses its sample's own seed (cases/samples/*.toml); runs cached in OUT.cache/")
                              .str());
    dir.commit();
}

CheckOutcome run_check(const Context& ctx, const FitSettings& s, const std::map<std::string, double>& values,
                       const CaseModel& model, const std::atomic<bool>* stop) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto targets = load_targets(ctx, s);
    std::vector<numerics::Evaluation> per(targets.size());
    parallel_for(targets.size(), s.jobs, [&](std::size_t c) { per[c] = case_outputs(model(targets[c].case_id, values)); }, stop);
    if (stop && stop->load()) throw io::Interrupted("interrupted: nothing written");
    CheckOutcome o;
    const std::vector<numerics::Target> weights = fit_targets(targets);
    for (std::size_t c = 0; c < targets.size(); ++c) {
        o.rows.push_back(row_of(targets[c], per[c], 0));
        double case_chi2 = 0.0;
        for (std::size_t q = 0; q < 3; ++q) {  // the fit's cost (numerics/least_squares.h)
            const numerics::Target& t = weights[3 * c + q];
            const double se = per[c].std_errors[q];
            const double sd2 = t.sigma * t.sigma + se * se;
            case_chi2 += (per[c].values[q] - t.value) * (per[c].values[q] - t.value) / sd2;
            ++o.targets;
        }
        o.case_chi2.push_back(case_chi2);
        o.chi2 += case_chi2;
    }
    o.wall_s = std::chrono::duration<double>(clock::now() - start).count();
    return o;
}

void write_check(const Context& ctx, const FitSettings& s, const std::atomic<bool>* stop) {
    write_check(ctx, s, dem_case_model(ctx.cases_dir, stop, s.near_field), stop);
}

void write_check(const Context& ctx, const FitSettings& s, const CaseModel& model, const std::atomic<bool>* stop) {
    if (s.out.empty()) throw InputError("command line", "--out", "", "tribo fit --check writes a result folder: give --out DIR");
    if (!s.inputs.empty())
        throw InputError("command line", "--inputs", fmt::format("{} inputs", s.inputs.size()),
                         "--check fits nothing: its FILE gives the values");
    const model::DeclaredInputs decl = input::load_declared_inputs(ctx.cases_dir + "/unpublished.toml");
    const input::InputOverlay overlay = input::load_input_overlay(s.check_file, decl);
    io::StagedDirectory dir(s.out, replace_policy(ctx));
    const CheckOutcome o = run_check(ctx, s, overlay.values, model, stop);
    std::string text = "The DEM at the declared input values of " + s.check_file +
                       " against the paper's own simulation (simulation_calibration.csv; never against experiments)\n";
    text += near_field_line(s.near_field);
    text += "values:";
    for (const auto& [name, v] : overlay.values) text += " " + name + " = " + input::input_value_text(*input::find_input(decl, name), v);
    text += " (every other declared input at its default)\n\n" + targets_rows_text(o.rows);
    text += fmt::format("chi^2 {:.4g} over {} targets (the fit's weights: Table 9's printed digits and the CIs of PP/PW, with "
                        "the runs' own standard errors); by case:",
                        o.chi2, o.targets);
    for (std::size_t c = 0; c < o.rows.size(); ++c) text += fmt::format(" {} {:.4g}", o.rows[c].target.case_id, o.case_chi2[c]);
    text += fmt::format("; {:.0f} s wall\n", o.wall_s);
    if (!s.quiet) std::cout << text;
    dir.write("check.txt", text);
    dir.write("targets_check.csv", targets_check_csv(o.rows, "the values of inputs.toml"));
    dir.write("inputs.toml", io::read_whole_file(s.check_file));
    input::TomlLines run = provenance(ctx, s);
    run.add("check", s.check_file)
        .add("near_field", s.near_field)
        .add("chi2", o.chi2, 6);
    for (std::size_t c = 0; c < o.rows.size(); ++c) run.add("chi2_" + o.rows[c].target.case_id, o.case_chi2[c], 6);
    run.add("wall_s", o.wall_s, 4).comment("each run uses its sample's own seed (cases/samples/*.toml)");
    dir.write("run.toml", run.str());
    dir.commit();
}

}  // namespace tribo::study
