#include "study/inputs/sensitivity.h"

#include "input/dem_case.h"
#include "input/toml_lines.h"
#include "input/unpublished.h"
#include "io/progress.h"
#include "io/table.h"
#include "model/input_error.h"
#include "numerics/evaluation_cache.h"
#include "study/core/parallel.h"
#include "study/inputs/tornado_figure.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <set>

namespace tribo::study {

namespace {

const std::string kCommandLine = "command line";

std::string join(const std::vector<std::string>& v, const char* sep = ",") {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
}

// Whether an input with this target can change a run of a case made of `materials`: a material's
// or a pair's property acts only if the case holds that material (both of the pair's).
bool acts_on(const std::string& target, const std::set<std::string>& materials) {
    const auto part = [&](std::size_t n) {
        std::size_t start = 0;
        for (std::size_t i = 0; i < n; ++i) start = target.find('.', start) + 1;
        return target.substr(start, target.find('.', start) - start);
    };
    if (target.rfind("material.", 0) == 0) return materials.count(part(1)) > 0;
    if (target.rfind("pair.", 0) == 0) return materials.count(part(1)) > 0 && materials.count(part(2)) > 0;
    return true;
}

// Column-name suffix of a unit ("Pa" -> "_Pa", "1/s" -> "_1_s", "-" -> "").
std::string unit_suffix(const std::string& unit) {
    if (unit.empty() || unit == "-") return "";
    std::string s = "_" + unit;
    std::replace(s.begin(), s.end(), '/', '_');
    return s;
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// What a cache entry holds: the 8 figures, then the run's wall time, its checks (1/0) and
// whether it is complete (1/0). An incomplete run's figures are stored as NaN: they cover only
// the particles that left before it stopped, so no effect is ever taken from them.
std::vector<double> stored_values(const RunFigures& f) {
    std::vector<double> v = figure_values(f);
    if (!f.incomplete.empty()) v.assign(v.size(), nan);
    v.push_back(f.wall_s);
    v.push_back(f.checks_passed ? 1.0 : 0.0);
    v.push_back(f.incomplete.empty() ? 1.0 : 0.0);
    return v;
}
constexpr std::size_t stored_extra = 3;  // wall_s, checks_passed, complete

std::string cache_signature(const SensitivityPlan& plan, const SensitivitySample& s) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < plan.ranges.size(); ++i)
        if (s.acts[i]) names.push_back(plan.ranges[i].name);
    return fmt::format("tribo sensitivity; sample {} ({}); inputs {}; outputs {},wall_s,checks_passed,complete", s.name,
                       s.case_path, join(names), join(figure_names()));
}

// The acting inputs' SI values at a unit-cube point: the cache key.
std::vector<double> key_of(const SensitivityPlan& plan, const SensitivitySample& s, const std::vector<double>& u) {
    std::vector<double> x;
    for (std::size_t i = 0; i < plan.ranges.size(); ++i)
        if (s.acts[i]) x.push_back(numerics::from_unit(plan.ranges[i], u[i]));
    return x;
}

}  // namespace

void make_designs(SensitivityPlan& plan, int r, int p, std::uint64_t seed, bool check, std::uint64_t check_seed) {
    plan.r = r;
    plan.p = p;
    plan.designs.clear();
    const int k = static_cast<int>(plan.ranges.size());
    plan.designs.push_back(numerics::morris_design(k, r, p, seed));
    if (check) plan.designs.push_back(numerics::morris_design(k, r, p, check_seed));
}

SensitivityPlan plan_sensitivity(const std::string& cases_dir, const SensitivitySettings& s) {
    if (s.trajectories < 2)
        throw InputError(kCommandLine, "--trajectories", std::to_string(s.trajectories),
                         "needs at least 2 trajectories (sigma and the CI of mu* need two effects per input)");
    if (s.levels < 2 || s.levels % 2 != 0)
        throw InputError(kCommandLine, "--levels", std::to_string(s.levels),
                         "needs an even number of grid levels >= 2 (Morris's balanced steps)");
    if (s.jobs < 0) throw InputError(kCommandLine, "--jobs", std::to_string(s.jobs), "must be >= 0 (0: all cores)");
    if (s.samples.empty()) throw InputError(kCommandLine, "--samples", "", "names no sample");
    if (s.check && s.check_seed == s.seed)
        throw InputError(kCommandLine, "--check-seed", std::to_string(s.check_seed), "must differ from --seed");

    SensitivityPlan plan;
    std::set<std::string> seen;
    model::DeclaredInputs decl;
    for (const std::string& name : s.samples) {
        const std::string path = (std::filesystem::path(cases_dir) / "samples" / (name + ".toml")).string();
        if (name.empty() || name.find('/') != std::string::npos || !std::filesystem::is_regular_file(path))
            throw InputError(kCommandLine, "--samples", name, "not a sample of " + cases_dir + "/samples");
        if (!seen.insert(name).second) throw InputError(kCommandLine, "--samples", name, "named twice");
        const model::DemCase c = input::load_dem_case(path);
        if (c.unpublished_path.empty())
            throw InputError(kCommandLine, "--samples", name, "its case declares no unpublished inputs");
        if (plan.declared_path.empty()) {
            plan.declared_path = c.unpublished_path;
            decl = input::load_declared_inputs(plan.declared_path);
        } else if (std::filesystem::weakly_canonical(c.unpublished_path) != std::filesystem::weakly_canonical(plan.declared_path)) {
            throw InputError(kCommandLine, "--samples", name,
                             "declares its inputs in " + c.unpublished_path + ", not in " + plan.declared_path +
                                 " as the first sample: one study screens one set of inputs");
        }
        SensitivitySample smp;
        smp.name = name;
        smp.case_path = path;
        plan.samples.push_back(smp);
    }

    std::vector<std::string> names;
    const bool all = s.inputs.empty() || (s.inputs.size() == 1 && s.inputs[0] == "all");
    if (all) {
        for (const model::DeclaredInput& d : decl.inputs)
            if (!d.categorical()) names.push_back(d.name);
    } else {
        std::set<std::string> given;
        for (const std::string& n : s.inputs) {
            const model::DeclaredInput* d = input::find_input(decl, n);
            if (!d) throw InputError(kCommandLine, "--inputs", n, "not a declared input of " + decl.path);
            if (d->categorical())
                throw InputError(kCommandLine, "--inputs", n,
                                 "a reading (choices), not a numerical range: readings are not screened");
            if (!given.insert(n).second) throw InputError(kCommandLine, "--inputs", n, "named twice");
            names.push_back(n);
        }
    }
    for (const model::DeclaredInput& d : decl.inputs)
        if (d.categorical()) plan.not_screened.push_back(d.name);
    // Whether each input acts on each sample: a material's or pair's property only on a case
    // holding it; and only an input the case records (a stream-fed case has no hold-up count).
    std::vector<std::vector<bool>> acts(plan.samples.size()), recorded(plan.samples.size());
    for (std::size_t k = 0; k < plan.samples.size(); ++k) {
        const model::DemCase c = case_at(plan.samples[k].case_path, {}, kCommandLine);  // the sample is a valid case
        std::set<std::string> materials{c.charger.wall_material};
        for (const auto& sp : c.species) materials.insert(sp.material);
        for (const std::string& n : names) {
            const bool rec = std::any_of(c.inputs.begin(), c.inputs.end(), [&](const model::InputValue& v) { return v.name == n; });
            recorded[k].push_back(rec);
            acts[k].push_back(rec && acts_on(input::find_input(decl, n)->target, materials));
        }
    }
    // "all": the numeric inputs that some sample records (a hold-up count only with a holdup feed).
    std::vector<std::string> screened;
    for (std::size_t i = 0; i < names.size(); ++i) {
        bool any = !all;
        for (const auto& r : recorded) any = any || r[i];
        if (!any) {
            plan.not_screened.push_back(names[i]);
            continue;
        }
        screened.push_back(names[i]);
        for (std::size_t k = 0; k < acts.size(); ++k) plan.samples[k].acts.push_back(acts[k][i]);
    }
    names = screened;
    plan.ranges = numeric_ranges(decl, names, kCommandLine);
    for (const std::string& n : names) plan.units.push_back(input::find_input(decl, n)->unit);
    make_designs(plan, s.trajectories, s.levels, s.seed, s.check, s.check_seed);
    return plan;
}

Evaluator dem_evaluator(bool near_field) {
    return [near_field](const SensitivitySample& s, const std::map<std::string, double>& values, const std::atomic<bool>* stop) {
        return run_figures(case_at(s.case_path, values, "tribo sensitivity"), stop, near_field);
    };
}

SensitivityOutcome run_sensitivity(const SensitivityPlan& plan, const Evaluator& eval, const std::string& cache_dir,
                                   int jobs, const std::atomic<bool>* stop, bool quiet) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    SensitivityOutcome out;
    const std::size_t ns = plan.samples.size();
    std::vector<std::unique_ptr<numerics::EvaluationCache>> caches;
    if (!cache_dir.empty()) std::filesystem::create_directories(cache_dir);
    for (const SensitivitySample& s : plan.samples) {
        if (s.acts.size() != plan.ranges.size()) throw std::invalid_argument("run_sensitivity: sample " + s.name + ": acts");
        caches.push_back(cache_dir.empty() ? std::make_unique<numerics::EvaluationCache>()
                                           : std::make_unique<numerics::EvaluationCache>(
                                                 (std::filesystem::path(cache_dir) / (s.name + ".cache")).string(),
                                                 cache_signature(plan, s)));
    }

    // The distinct evaluations of every design, in design order (so the jobs' order, and the
    // progress, is the same on every run); those not cached yet are the jobs.
    struct Job {
        std::size_t sample;
        std::vector<double> key;
    };
    std::vector<Job> jobs_todo;
    std::vector<std::set<std::vector<double>>> distinct(ns);
    for (const numerics::MorrisDesign& d : plan.designs)
        for (const auto& u : d.points)
            for (std::size_t s = 0; s < ns; ++s) {
                std::vector<double> key = key_of(plan, plan.samples[s], u);
                if (!distinct[s].insert(key).second) continue;
                if (caches[s]->find(key)) {
                    ++out.runs_from_cache;
                } else {
                    jobs_todo.push_back({s, std::move(key)});
                }
            }
    for (const auto& d : distinct) out.runs_needed += static_cast<int>(d.size());
    if (!quiet)
        std::cerr << fmt::format("sensitivity: {} distinct runs, {} already cached, {} to run\n", out.runs_needed,
                                 out.runs_from_cache, jobs_todo.size());

    std::mutex lock;  // guards the caches and the counters
    std::map<std::pair<std::size_t, std::vector<double>>, std::vector<double>> failed;
    std::map<std::pair<std::size_t, std::vector<double>>, std::string> fresh_incomplete;  // why, for runs made now
    parallel_for(
        jobs_todo.size(), jobs,
        [&](std::size_t j) {
            const Job& job = jobs_todo[j];
            const SensitivitySample& smp = plan.samples[job.sample];
            std::map<std::string, double> values;
            for (std::size_t i = 0, a = 0; i < plan.ranges.size(); ++i)
                if (smp.acts[i]) values[plan.ranges[i].name] = job.key[a++];
            RunFigures f;
            std::string failure;
            try {
                f = eval(smp, values, stop);
            } catch (const InputError&) {
                throw;  // a bad declared range or case: the study cannot go on
            } catch (const std::exception& e) {
                failure = e.what();
            }
            if (stop && stop->load()) return;  // possibly cut short: not kept
            std::lock_guard<std::mutex> g(lock);
            if (!failure.empty()) {
                ++out.runs_failed;
                out.failures.push_back(fmt::format("{} at {}: {}", smp.name, fmt::join(job.key, ","), failure));
                failed[{job.sample, job.key}] = std::vector<double>(figure_names().size() + stored_extra, nan);
                return;
            }
            if (!f.incomplete.empty()) fresh_incomplete[{job.sample, job.key}] = f.incomplete;
            caches[job.sample]->insert(job.key, {stored_values(f), {}});
            ++out.runs_evaluated;
            out.evaluated_wall_s += f.wall_s;
        },
        stop,
        [&](std::size_t, std::size_t n) {
            // Runs kept (a run cut short by a stop is not), read under the lock that counts them.
            std::lock_guard<std::mutex> g(lock);
            const int kept = out.runs_evaluated + out.runs_failed;
            if (!quiet)
                std::cerr << io::progress_line(double(kept) / double(n), elapsed(), fmt::format("{}/{} runs", kept, n)) << std::flush;
        });
    if (!quiet && !jobs_todo.empty()) std::cerr << "\n";
    out.wall_s = elapsed();
    if (stop && stop->load()) return out;

    for (const numerics::MorrisDesign& d : plan.designs) {
        auto& per_sample = out.outputs.emplace_back();
        auto& eff = out.effects.emplace_back();
        for (std::size_t s = 0; s < ns; ++s) {
            auto& rows = per_sample.emplace_back();
            std::vector<std::vector<double>> figures;
            for (const auto& u : d.points) {
                const std::vector<double> key = key_of(plan, plan.samples[s], u);
                const numerics::Evaluation* e = caches[s]->find(key);
                rows.push_back(e ? e->values : failed.at({s, key}));
                figures.emplace_back(rows.back().begin(), rows.back().begin() + static_cast<long>(figure_names().size()));
            }
            eff.push_back(numerics::morris_analyse(d, figures));
        }
    }
    for (std::size_t s = 0; s < ns; ++s)
        for (const auto& key : distinct[s])
            if (const numerics::Evaluation* e = caches[s]->find(key)) {
                out.all_runs_wall_s += e->values.at(figure_names().size());
                if (e->values.at(figure_names().size() + 2) != 0.0) continue;
                ++out.runs_incomplete;
                const auto why = fresh_incomplete.find({s, key});
                out.incomplete.push_back(fmt::format("{} at {}: {}", plan.samples[s].name, fmt::join(key, ","),
                                                     why != fresh_incomplete.end() ? why->second : "incomplete (a cached run)"));
            }
    out.complete = true;
    return out;
}

std::string design_csv(const SensitivityPlan& plan) {
    io::CsvRows t;
    t.comment = fmt::format(
        "tribo sensitivity: Morris design, r = {} trajectories of k + 1 = {} points on a p = {} level grid;\n"
        "u_<input>: unit-cube coordinate (0: declared low, 1: declared high; log inputs on a log scale); "
        "<input>_<unit>: the SI value",
        plan.r, plan.ranges.size() + 1, plan.p);
    t.columns = {"seed", "point", "trajectory", "moved_input"};
    for (const auto& r : plan.ranges) t.columns.push_back("u_" + r.name);
    for (std::size_t i = 0; i < plan.ranges.size(); ++i) t.columns.push_back(plan.ranges[i].name + unit_suffix(plan.units[i]));
    for (const numerics::MorrisDesign& d : plan.designs)
        for (std::size_t j = 0; j < d.points.size(); ++j) {
            const std::size_t traj = j / (d.k + 1), step = j % (d.k + 1);
            std::vector<std::string> row{std::to_string(d.seed), std::to_string(j), std::to_string(traj),
                                         step == 0 ? "" : plan.ranges[d.moved[traj * d.k + step - 1]].name};
            for (double u : d.points[j]) row.push_back(fmt::format("{}", u));
            for (std::size_t i = 0; i < plan.ranges.size(); ++i)
                row.push_back(fmt::format("{}", numerics::from_unit(plan.ranges[i], d.points[j][i])));
            t.rows.push_back(std::move(row));
        }
    return t.str();
}

std::string runs_csv(const SensitivityPlan& plan, const SensitivityOutcome& o) {
    io::CsvRows t;
    t.comment = "tribo sensitivity: the figures of each design point's run per sample (NaN: no value, a failed run or an\n"
                "incomplete one: complete = false, a clogged or time-limited run, never part of an effect);\n"
                "points that differ only in inputs that cannot act on the sample share one run";
    t.columns = {"seed", "point", "sample"};
    for (const std::string& n : figure_names()) t.columns.push_back(n);
    t.columns.push_back("run_wall_s");
    t.columns.push_back("checks_passed");
    t.columns.push_back("complete");
    for (std::size_t d = 0; d < o.outputs.size(); ++d)
        for (std::size_t s = 0; s < o.outputs[d].size(); ++s)
            for (std::size_t j = 0; j < o.outputs[d][s].size(); ++j) {
                std::vector<std::string> row{std::to_string(plan.designs[d].seed), std::to_string(j), plan.samples[s].name};
                const auto& v = o.outputs[d][s][j];
                for (std::size_t q = 0; q < figure_names().size(); ++q) row.push_back(fmt::format("{:.9g}", v[q]));
                row.push_back(fmt::format("{:.3f}", v[figure_names().size()]));
                const double ok = v[figure_names().size() + 1];
                row.push_back(std::isnan(ok) ? "" : ok != 0.0 ? "true" : "false");
                const double complete = v[figure_names().size() + 2];
                row.push_back(std::isnan(complete) ? "" : complete != 0.0 ? "true" : "false");
                t.rows.push_back(std::move(row));
            }
    return t.str();
}

std::string effects_csv(const SensitivityPlan& plan, const SensitivityOutcome& o) {
    io::CsvRows t;
    t.comment = "tribo sensitivity: Morris effects per whole declared range (a unit step of the unit cube: high - low,\n"
                "or the factor high/low on a log scale), in the quantity's unit; rank 1: largest mu*";
    t.columns = {"seed", "sample", "quantity", "input", "acts", "mu", "mu_star", "sigma", "mu_star_ci95", "n", "rank"};
    for (std::size_t d = 0; d < o.effects.size(); ++d)
        for (std::size_t s = 0; s < o.effects[d].size(); ++s)
            for (std::size_t q = 0; q < figure_names().size(); ++q) {
                const auto& res = o.effects[d][s];
                const std::vector<int> order = numerics::morris_ranking(res, static_cast<int>(q));
                std::vector<int> rank(order.size());
                for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = static_cast<int>(k) + 1;
                for (std::size_t i = 0; i < plan.ranges.size(); ++i) {
                    const numerics::MorrisEffect& e = res.effects[q][i];
                    t.rows.push_back({std::to_string(plan.designs[d].seed), plan.samples[s].name, figure_names()[q],
                                      plan.ranges[i].name, plan.samples[s].acts[i] ? "true" : "false",
                                      fmt::format("{:.6g}", e.mu), fmt::format("{:.6g}", e.mu_star),
                                      fmt::format("{:.6g}", e.sigma), fmt::format("{:.6g}", e.mu_star_ci95),
                                      std::to_string(e.n), std::to_string(rank[i])});
                }
            }
    return t.str();
}

std::vector<std::vector<double>> seed_spearman(const SensitivityPlan& plan, const SensitivityOutcome& o) {
    if (o.effects.size() < 2) throw std::invalid_argument("seed_spearman: the study has no check design");
    const std::size_t k = plan.ranges.size();
    std::vector<std::vector<double>> rho(plan.samples.size(), std::vector<double>(figure_names().size(), nan));
    for (std::size_t s = 0; s < plan.samples.size(); ++s)
        for (std::size_t q = 0; q < figure_names().size(); ++q) {
            std::vector<double> a, b;
            for (std::size_t i = 0; i < k; ++i) {
                a.push_back(o.effects[0][s].effects[q][i].mu_star);
                b.push_back(o.effects[1][s].effects[q][i].mu_star);
            }
            const auto finite = [](const std::vector<double>& v) {
                return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
            };
            if (k < 2 || !finite(a) || !finite(b)) continue;
            std::vector<double> work(2 * k);
            rho[s][q] = gsl_stats_spearman(a.data(), 1, b.data(), 1, k, work.data());
        }
    return rho;
}

std::string seed_check_csv(const SensitivityPlan& plan, const SensitivityOutcome& o) {
    const auto rho = seed_spearman(plan, o);
    io::CsvRows t;
    t.comment = fmt::format("tribo sensitivity: Spearman rank correlation of mu* over the {} inputs between seeds {} and {};\n"
                            "nan: no ranking to compare (mu* all equal, e.g. all zero, or not finite)",
                            plan.ranges.size(), plan.designs[0].seed, plan.designs[1].seed);
    t.columns = {"sample", "quantity", "spearman_mu_star"};
    for (std::size_t s = 0; s < plan.samples.size(); ++s)
        for (std::size_t q = 0; q < figure_names().size(); ++q)
            t.rows.push_back({plan.samples[s].name, figure_names()[q],
                              std::isfinite(rho[s][q]) ? fmt::format("{:.4f}", rho[s][q]) : "nan"});
    return t.str();
}

std::vector<std::string> write_tornado_figures(const SensitivityPlan& plan, const SensitivityOutcome& o,
                                               const std::string& dir) {
    std::vector<std::string> written;
    std::vector<std::string> inputs;
    for (const auto& r : plan.ranges) inputs.push_back(r.name);
    for (std::size_t q = 0; q < figure_names().size(); ++q) {
        std::vector<TornadoSample> samples;
        for (std::size_t s = 0; s < plan.samples.size(); ++s) {
            TornadoSample t{plan.samples[s].name, {}, {}};
            for (const numerics::MorrisEffect& e : o.effects[0][s].effects[q]) {
                t.mu_star.push_back(e.mu_star);
                t.ci95.push_back(e.mu_star_ci95);
            }
            samples.push_back(std::move(t));
        }
        const std::string& quantity = figure_names()[q];
        const plots::Figure f = tornado_figure(
            "tornado-" + quantity,
            fmt::format("Morris screening of {} (seed {}, r = {}, p = {}): μ* ± 95% CI", quantity, plan.designs[0].seed,
                        plan.r, plan.p),
            fmt::format("μ* of {} per whole declared range", quantity), inputs, samples);
        if (f.series.empty()) continue;
        plots::write_figure(f, dir);
        written.push_back(f.name);
    }
    return written;
}

std::string sensitivity_provenance(const SensitivityPlan& plan, const SensitivityOutcome& o, const std::string& command_line,
                                   const std::string& cache_dir) {
    std::vector<std::string> samples, cases_used, inputs;
    for (const auto& s : plan.samples) {
        samples.push_back(s.name);
        cases_used.push_back(s.case_path);
    }
    for (const auto& r : plan.ranges) inputs.push_back(r.name);
    input::TomlLines t;
    t.add("program", "tribo")
        .add("version", program_version())
        .add("command_line", command_line)
        .add("method", "Morris elementary effects (numerics/morris.h), mu* with a between-trajectory 95% CI")
        .add("seed", plan.designs[0].seed);
    if (plan.designs.size() > 1) t.add("check_seed", plan.designs[1].seed);
    t.add("k", static_cast<int>(plan.ranges.size()))
        .add("r", plan.r)
        .add("p", plan.p)
        .add("points_per_design", static_cast<int>(plan.designs[0].points.size()))
        .add("samples", samples)
        .add("sample_cases", cases_used)
        .add("samples_note", "a named subset standing for all 15 samples (issue 15, item 4)")
        .add("declared_inputs_file", plan.declared_path)
        .add("inputs", inputs)
        .add("not_screened", plan.not_screened)
        .add("not_screened_note", "readings (choices) have no range to screen, and with all an input none of the samples records (a hold-up count of stream-fed samples) is left out: they keep the cases' values")
        .add("cache", cache_dir)
        .add("runs_needed", o.runs_needed)
        .add("runs_from_cache", o.runs_from_cache)
        .add("runs_evaluated", o.runs_evaluated)
        .add("runs_failed", o.runs_failed)
        .add("runs_incomplete", o.runs_incomplete)
        .add("runs_incomplete_note", "clogged, time-limited or otherwise incomplete runs: listed in runs.csv (complete = "
                                     "false), their figures NaN, never part of an effect")
        .add("wall_s", o.wall_s, 4)
        .add("mean_run_wall_s", o.runs_needed > o.runs_failed ? o.all_runs_wall_s / (o.runs_needed - o.runs_failed) : 0.0, 4)
        .add("mean_run_wall_s_note", "each distinct run's own wall time as measured when it ran (cached runs included), "
                                     "with --jobs runs sharing the cores");
    std::string s = t.str();
    for (std::size_t i = 0; i < plan.ranges.size(); ++i) {
        std::vector<std::string> acts_on;
        for (const auto& smp : plan.samples)
            if (smp.acts[i]) acts_on.push_back(smp.name);
        s += "\n[[input]]\n" + input::TomlLines()
                                   .add("name", plan.ranges[i].name)
                                   .add("unit", plan.units[i])
                                   .add("scale", plan.ranges[i].log_scale ? "log" : "linear")
                                   .add("low", plan.ranges[i].low)
                                   .add("high", plan.ranges[i].high)
                                   .add("acts_on", acts_on)
                                   .str();
    }
    return s;
}

std::string ranking_text(const SensitivityPlan& plan, const SensitivityOutcome& o, int top) {
    std::string s;
    for (std::size_t smp = 0; smp < plan.samples.size(); ++smp) {
        s += fmt::format("\nSample {}: top {} inputs by mu* (effect over the whole declared range, +- 95% CI)\n",
                         plan.samples[smp].name, top);
        io::TextTable t;
        t.header = {"quantity"};
        for (int k = 1; k <= top && k <= static_cast<int>(plan.ranges.size()); ++k) t.header.push_back(fmt::format("#{}", k));
        const auto& res = o.effects[0][smp];
        for (std::size_t q = 0; q < figure_names().size(); ++q) {
            std::vector<std::string> row{figure_names()[q]};
            const std::vector<int> order = numerics::morris_ranking(res, static_cast<int>(q));
            for (std::size_t k = 0; k + 1 < t.header.size(); ++k) {
                const numerics::MorrisEffect& e = res.effects[q][order[k]];
                row.push_back(std::isfinite(e.mu_star)
                                  ? fmt::format("{} {:.2e} +- {:.1e}", plan.ranges[order[k]].name, e.mu_star, e.mu_star_ci95)
                                  : "-");
            }
            t.rows.push_back(std::move(row));
        }
        s += t.str();
    }
    if (o.effects.size() > 1) {
        const auto rho = seed_spearman(plan, o);
        s += fmt::format("\nRanking stability: Spearman rank correlation of mu* between seeds {} and {}\n", plan.designs[0].seed,
                         plan.designs[1].seed);
        io::TextTable t;
        t.header = {"quantity"};
        for (const auto& smp : plan.samples) t.header.push_back(smp.name);
        for (std::size_t q = 0; q < figure_names().size(); ++q) {
            std::vector<std::string> row{figure_names()[q]};
            for (std::size_t smp = 0; smp < plan.samples.size(); ++smp)
                row.push_back(std::isfinite(rho[smp][q]) ? fmt::format("{:.3f}", rho[smp][q]) : "-");
            t.rows.push_back(std::move(row));
        }
        s += t.str();
    }
    return s;
}

}  // namespace tribo::study
