#include "study/campaigns/sweep.h"

#include "input/dem_case.h"
#include "input/toml_lines.h"
#include "input/unpublished.h"
#include "study/job/input_runs.h"

#include "io/progress.h"
#include "io/table.h"
#include "numerics/statistics.h"
#include "study/core/parallel.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace {
using numerics::MeanCI;

struct Metric {
    const char* name;
    const char* unit;
    double (*get)(const records::RunSummary&);
};
const Metric metrics[] = {
    {"pw_area_rate", "m2_s", [](const records::RunSummary& s) { return s.pw_area_rate_m2_s.mean; }},
    {"pp_area_rate", "m2_s", [](const records::RunSummary& s) { return s.pp_area_rate_m2_s.mean; }},
    {"pw_over_pp", "1", [](const records::RunSummary& s) { return s.pw_over_pp; }},
    {"residence", "s", [](const records::RunSummary& s) { return s.residence_s.mean; }},
};

// The metric over the design's complete runs only: an incomplete run's figures cover only the
// particles that left before it stopped.
std::vector<double> values(const DesignResult& d, const Metric& m) {
    std::vector<double> v;
    for (const auto& r : d.runs)
        if (r.incomplete.empty()) v.push_back(m.get(r));
    return v;
}

// A number for a table cell; "-" where there is none (no complete run, or one: no CI).
std::string cell_sci(double v, int digits) { return std::isfinite(v) ? sci(v, digits) : "-"; }
std::string cell_fixed(double v, int digits) { return std::isfinite(v) ? fixed(v, digits) : "-"; }
std::string csv_number(double v, const char* spec) { return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : ""; }
}  // namespace

int DesignResult::complete_runs() const {
    int n = 0;
    for (const auto& r : runs) n += r.incomplete.empty() ? 1 : 0;
    return n;
}

int DesignResult::clogged_runs() const {
    int n = 0;
    for (const auto& r : runs) n += r.clogged ? 1 : 0;
    return n;
}

model::DemCase sweep_base_case(const std::string& path, std::map<std::string, double> values, const std::string& source,
                               const std::string& sweep_feed_file) {
    const bool calibrated_feed = values.count("feed_rate") || values.count("feed_mode") || values.count("target_holdup");
    for (const char* name : {"feed_rate", "feed_mode", "target_holdup"}) values.erase(name);
    model::DemCase c = case_at(path, values, source);
    if (!calibrated_feed) return c;
    const model::DeclaredInputs decl = input::load_declared_inputs(c.unpublished_path);  // case_at checked it is named
    for (const auto& [name, v] : input::load_input_overlay(sweep_feed_file, decl).values)
        input::set_input(c, decl, name, v, sweep_feed_file);
    input::validate(c, input::case_library(c));
    return c;
}

std::vector<DesignResult> run_sweep(const model::DemCase& base, const SweepSettings& s, const std::atomic<bool>* stop) {
    struct Job {
        std::size_t design;
        int replicate;
    };
    std::vector<Job> jobs;
    std::vector<DesignResult> out(s.pitches_deg.size());
    for (std::size_t d = 0; d < s.pitches_deg.size(); ++d) {
        out[d].pitch_deg = s.pitches_deg[d];
        out[d].runs.resize(s.replicates);
        out[d].wall_seconds.resize(s.replicates);
        out[d].outcomes.resize(s.replicates);
        for (int r = 0; r < s.replicates; ++r) out[d].seeds.push_back(base.seed + static_cast<std::uint64_t>(r));
    }
    // Replicate by replicate, every pitch in each: the runs' lengths grow with the pitch (the
    // residence does), so this order makes the progress below advance at the sweep's mean pace
    // and its ETA hold from the start; a stopped sweep keeps runs of every pitch.
    for (int r = 0; r < s.replicates; ++r)
        for (std::size_t d = 0; d < s.pitches_deg.size(); ++d) jobs.push_back({d, r});
    const int threads = worker_count(s.jobs);
    // The sweep's progress as tribo dem shows a run's (io/progress.h): the fraction of all the
    // sweep's particles out, each running run's counted as it goes, so the ETA is there from the
    // first exits of the first runs rather than after the first whole run.
    std::mutex progress_mutex;
    std::vector<double> fraction(jobs.size(), 0.0);
    std::size_t finished = 0;
    const auto start = std::chrono::steady_clock::now();
    auto report_progress = [&](std::size_t k, double f, bool done) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        fraction[k] = f;
        finished += done ? 1 : 0;
        if (s.quiet) return;
        double sum = 0.0;
        for (double x : fraction) sum += x;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cerr << progress_line(sum / static_cast<double>(jobs.size()), elapsed,
                                   fmt::format("sweep: {}/{} runs done ({} threads)", finished, jobs.size(), threads))
                  << std::flush;
    };
    parallel_for(
        jobs.size(), s.jobs,
        [&](std::size_t k) {
            const Job& j = jobs[k];
            model::DemCase c = base;
            c.charger.pitch_angle_deg = s.pitches_deg[j.design];
            c.seed = base.seed + static_cast<std::uint64_t>(j.replicate);
            c.name = fmt::format("{} at {} deg, seed {}", base.name, c.charger.pitch_angle_deg, c.seed);
            DemJobOptions o;
            o.quiet = true;
            o.stop = stop;
            o.command_line = s.command_line;
            if (!s.out.empty()) o.out = fmt::format("{}/runs/pitch-{}-seed-{}", s.out, c.charger.pitch_angle_deg, c.seed);
            o.on_progress = [&, k](const run::RunProgress& p) {
                report_progress(k, static_cast<double>(p.exited) / std::max(1, p.total), false);
            };
            const DemJobResult r = run_dem_job(c, o);
            out[j.design].runs[j.replicate] = r.summary;
            out[j.design].wall_seconds[j.replicate] = r.run.wall_seconds;
            out[j.design].outcomes[j.replicate] = run_outcomes(records_of(c, r));
            report_progress(k, 1.0, true);
        },
        stop);
    if (!s.quiet) std::cerr << "\n";
    return out;
}

std::string sweep_report(const std::vector<DesignResult>& d) {
    TextTable t;
    t.header = {"pitch [deg]", "runs", "clogged", "left out", "PW area rate [m2/s]", "PP area rate [m2/s]", "PW/PP",
                "residence [s]"};
    auto ci = [](const MeanCI& m, int digits) { return cell_sci(m.mean, digits) + " +- " + cell_sci(m.half_width, 1); };
    std::vector<MeanCI> pw, ratio;
    std::string left_out;
    int incomplete = 0, total = 0;
    for (const DesignResult& r : d) {
        const MeanCI a = numerics::mean_ci95(values(r, metrics[0])), b = numerics::mean_ci95(values(r, metrics[1]));
        const MeanCI c = numerics::mean_ci95(values(r, metrics[2])), e = numerics::mean_ci95(values(r, metrics[3]));
        pw.push_back(a);
        ratio.push_back(c);
        const int out = static_cast<int>(r.runs.size()) - r.complete_runs();
        incomplete += out;
        total += static_cast<int>(r.runs.size());
        t.rows.push_back({fixed(r.pitch_deg, 0), std::to_string(r.runs.size()), std::to_string(r.clogged_runs()),
                          std::to_string(out), ci(a, 3), ci(b, 3), cell_fixed(c.mean, 2) + " +- " + cell_fixed(c.half_width, 2),
                          cell_fixed(e.mean, 4) + " +- " + cell_fixed(e.half_width, 4)});
        for (std::size_t k = 0; k < r.runs.size(); ++k)
            if (!r.runs[k].incomplete.empty())
                left_out += fmt::format("  {} deg, seed {}: {}\n", fixed(r.pitch_deg, 0),
                                        k < r.seeds.size() ? std::to_string(r.seeds[k]) : "?", r.runs[k].incomplete);
    }
    std::string s = "Pitch sweep (Fig. 6): means over replicate runs of each run's per-particle means, +- 95% CI over runs.\n"
                    "Only complete runs are averaged: a clogged, time-limited or otherwise incomplete run (\"left out\") is\n"
                    "counted and listed, never part of a mean, CI or test.\n";
    s += t.str();
    s += incomplete == 0 ? fmt::format("\nEvery run of the {} is complete.\n", total)
                         : fmt::format("\nLeft out: {} of {} runs, incomplete:\n{}", incomplete, total, left_out);
    for (int m = 0; m < 4; ++m) {
        s += fmt::format("\nWelch t-tests, {} (two-sided p; * p < 0.05; - without two complete runs):\n", metrics[m].name);
        TextTable w;
        w.header = {"pitch [deg]"};
        for (const auto& r : d) w.header.push_back(fixed(r.pitch_deg, 0));
        for (const auto& a : d) {
            std::vector<std::string> row{fixed(a.pitch_deg, 0)};
            for (const auto& b : d) {
                if (&a == &b) {
                    row.push_back("-");
                    continue;
                }
                const auto test = numerics::welch_t_test(values(a, metrics[m]), values(b, metrics[m]));
                row.push_back(std::isfinite(test.p_value) ? fmt::format("{:.3f}{}", test.p_value, test.p_value < 0.05 ? "*" : "")
                                                          : "-");
            }
            w.rows.push_back(row);
        }
        s += w.str();
    }
    auto best = [&](const std::vector<MeanCI>& m, const Metric& metric) {
        // Only designs with at least two complete runs have a mean to compare.
        std::vector<std::size_t> usable;
        for (std::size_t i = 0; i < m.size(); ++i)
            if (std::isfinite(m[i].mean) && m[i].n >= 2) usable.push_back(i);
        if (usable.empty()) return std::string("none (no design has two complete runs)");
        std::size_t k = usable.front();
        for (std::size_t i : usable)
            if (m[i].mean > m[k].mean) k = i;
        std::string tied, without;
        for (std::size_t i = 0; i < m.size(); ++i) {
            if (i == k) continue;
            if (std::find(usable.begin(), usable.end(), i) == usable.end()) {
                without += (without.empty() ? "" : ", ") + fixed(d[i].pitch_deg, 0);
                continue;
            }
            if (numerics::welch_t_test(values(d[k], metric), values(d[i], metric)).p_value >= 0.05)
                tied += (tied.empty() ? "" : ", ") + fixed(d[i].pitch_deg, 0);
        }
        std::string line = fmt::format("{} deg{}", fixed(d[k].pitch_deg, 0),
                                       tied.empty() ? " (significantly above every other design at p < 0.05)"
                                                    : " (not significantly different at p < 0.05 from: " + tied + " deg)");
        if (!without.empty()) line += "; not compared, fewer than two complete runs: " + without + " deg";
        return line;
    };
    s += "\nLargest particle-wall contact area per particle per second: " + best(pw, metrics[0]) + "\n";
    s += "Largest PW/PP ratio: " + best(ratio, metrics[2]) + "\n";
    return s;
}

std::string sweep_csv(const std::vector<DesignResult>& d) {
    std::string s = "# pitch sweep: per design, mean over its complete runs and 95% CI half-width over them (runs_averaged; "
                    "clogged and other incomplete runs are counted, never averaged)\n"
                    "pitch_deg,runs,pw_area_rate_mean_m2_s,pw_area_rate_ci95_m2_s,pp_area_rate_mean_m2_s,"
                    "pp_area_rate_ci95_m2_s,pw_over_pp_mean,pw_over_pp_ci95,residence_mean_s,residence_ci95_s,"
                    "wall_time_mean_s,clogged_runs,runs_averaged,incomplete_runs\n";
    for (const DesignResult& r : d) {
        s += fmt::format("{},{}", r.pitch_deg, r.runs.size());
        for (const Metric& m : metrics) {
            const MeanCI c = numerics::mean_ci95(values(r, m));
            s += fmt::format(",{},{}", csv_number(c.mean, "{:.6e}"), csv_number(c.half_width, "{:.6e}"));
        }
        double w = 0;
        for (double x : r.wall_seconds) w += x;
        s += fmt::format(",{:.3f},{},{},{}\n", w / std::max<std::size_t>(1, r.wall_seconds.size()), r.clogged_runs(),
                         r.complete_runs(), static_cast<int>(r.runs.size()) - r.complete_runs());
    }
    return s;
}

std::string welch_csv(const std::vector<DesignResult>& d) {
    std::string s = "# Welch t-tests between designs on the means of their complete runs (empty: fewer than two)\n"
                    "metric,pitch_a_deg,pitch_b_deg,t,dof,p_value\n";
    for (const Metric& m : metrics)
        for (std::size_t a = 0; a < d.size(); ++a)
            for (std::size_t b = a + 1; b < d.size(); ++b) {
                const auto t = numerics::welch_t_test(values(d[a], m), values(d[b], m));
                s += fmt::format("{},{},{},{},{},{}\n", m.name, d[a].pitch_deg, d[b].pitch_deg, csv_number(t.t, "{:.6f}"),
                                 csv_number(t.dof, "{:.3f}"), csv_number(t.p_value, "{:.6g}"));
            }
    return s;
}

namespace {
// "-" or the mean +- CI of an outcome in a unit for people (scale: SI -> that unit).
std::string cell_ci(const MeanCI& m, double scale, int digits) {
    if (!std::isfinite(m.mean)) return "-";
    return fixed(m.mean * scale, digits) + (std::isfinite(m.half_width) ? " +- " + fixed(m.half_width * scale, digits) : "");
}

std::vector<ReplicateOutcomes> design_outcomes(const std::vector<DesignResult>& d) {
    std::vector<ReplicateOutcomes> out;
    for (const DesignResult& r : d) out.push_back(aggregate_replicates(r.outcomes));
    return out;
}
}  // namespace

std::string sweep_outcomes_report(const std::vector<DesignResult>& d) {
    const std::vector<ReplicateOutcomes> a = design_outcomes(d);
    const RunOutcomes* first = nullptr;
    for (const DesignResult& r : d)
        if (!r.outcomes.empty()) first = &r.outcomes.front();
    if (!first) return "";
    std::string s = "Charge and throughput per design (study/job/run_outcomes.h): means over the complete runs, +- 95% CI over\n"
                    "runs; clogged and other incomplete runs counted, never averaged. Throughput and hold-up in steady state\n"
                    "(the first and last 10% of exits left out); q/m = charge / mass of the particle.\n";
    std::vector<std::string> sets;
    for (const ChargeOutcome& c : first->charges) sets.push_back(c.channel);
    if (sets.empty()) sets.push_back("");  // no charging: the flow columns only
    for (const std::string& set : sets) {
        const std::string title = set.empty() ? "Without charging" : "Parameter set " + set;
        TextTable t;  // text only: the CSV is sweep_outcomes_csv, in SI units
        t.header = {"pitch [deg]", "runs", "clogged", "averaged"};
        if (!set.empty()) {
            t.header.push_back("bulk charge [nC]");
            for (const std::string& sp : first->species) t.header.push_back(sp + " q/m [uC/kg]");
            if (first->species.size() == 2) t.header.insert(t.header.end(), {"q/m contrast [uC/kg]", "q/m overlap"});
        }
        t.header.insert(t.header.end(), {"throughput [1/s]", "throughput [kg/h]", "hold-up"});
        for (std::size_t k = 0; k < d.size(); ++k) {
            const ReplicateOutcomes& o = a[k];
            std::vector<std::string> row{fixed(d[k].pitch_deg, 0), std::to_string(o.runs), std::to_string(o.clogged),
                                         std::to_string(o.complete)};
            if (!set.empty()) {
                row.push_back(cell_ci(o.of(set + "_bulk_charge"), 1e9, 3));
                for (const std::string& sp : first->species)
                    row.push_back(cell_ci(o.of(set + "_" + outcome_token(sp) + "_mean_charge_to_mass"), 1e6, 3));
                if (first->species.size() == 2) {
                    row.push_back(cell_ci(o.of(set + "_charge_to_mass_contrast"), 1e6, 3));
                    row.push_back(cell_ci(o.of(set + "_charge_to_mass_overlap"), 1.0, 3));
                }
            }
            row.push_back(cell_ci(o.of("throughput"), 1.0, 1));
            row.push_back(cell_ci(o.of("mass_throughput"), 1.0, 3));
            row.push_back(cell_ci(o.of("holdup"), 1.0, 1));
            t.rows.push_back(row);
        }
        s += "\n" + title + "\n" + t.str();
    }
    return s;
}

std::string sweep_outcomes_csv(const std::vector<DesignResult>& d) {
    const std::vector<ReplicateOutcomes> a = design_outcomes(d);
    CsvRows csv;
    csv.comment = "pitch sweep outcomes (study/job/run_outcomes.h): per design, mean over its complete runs and 95% CI "
                  "half-width over them; clogged and other incomplete runs counted (clog_fraction = clogged_runs / runs), "
                  "never averaged; SI units except kg_h";
    csv.columns = {"pitch_deg", "runs", "runs_averaged", "clogged_runs", "incomplete_runs", "clog_fraction"};
    std::vector<std::string> names, units;
    for (const ReplicateOutcomes& o : a)
        if (names.empty()) names = o.names, units = o.units;
    for (std::size_t k = 0; k < names.size(); ++k) {
        const std::string u = units[k] == "1" ? "" : "_" + units[k];
        csv.columns.push_back(names[k] + "_mean" + u);
        csv.columns.push_back(names[k] + "_ci95" + u);
    }
    for (std::size_t i = 0; i < d.size(); ++i) {
        const ReplicateOutcomes& o = a[i];
        std::vector<std::string> row{fmt::format("{}", d[i].pitch_deg), std::to_string(o.runs), std::to_string(o.complete),
                                     std::to_string(o.clogged), std::to_string(o.runs - o.complete),
                                     csv_number(o.clog_fraction, "{:.6g}")};
        for (const std::string& n : names) {
            const MeanCI m = o.of(n);
            row.push_back(csv_number(m.mean, "{:.6e}"));
            row.push_back(csv_number(m.half_width, "{:.6e}"));
        }
        csv.rows.push_back(row);
    }
    return csv.str();
}

std::string sweep_provenance(const Context& ctx, std::uint64_t first_seed, int replicates) {
    return input::TomlLines()
        .add("program", "tribo")
        .add("version", program_version())
        .add("command_line", ctx.command_line)
        .add("seeds", fmt::format("{} to {}", first_seed, first_seed + static_cast<std::uint64_t>(replicates) - 1))
        .str();
}

}  // namespace tribo::study
