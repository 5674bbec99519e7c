#include "bench/bench_near_field.h"

#include "input/dem_case.h"
#include "input/unpublished.h"
#include "io/table.h"
#include "study/campaigns/sweep.h"
#include "study/core/samples.h"
#include "study/job/dem_job.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

namespace tribo::bench {

namespace {
using Clock = std::chrono::steady_clock;

struct Workload {
    std::string name;
    model::DemCase c;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Sum of the avg set's exit charges (the middle channel when there are three) [C].
double bulk_charge(const study::DemJobResult& r) {
    if (r.charges.empty()) return std::nan("");
    return r.charges[r.charges.size() / 2].bulk_exit_C;
}

struct Run {
    double seconds, cpu_seconds;
    double bulk_C;
};

Run run_once(model::DemCase c, bool near_field) {
    c.charging.near_field = near_field;
    study::DemJobOptions o;
    o.quiet = true;  // no result folder: the run's figures only
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    const study::DemJobResult r = study::run_dem_job(c, o);
    return {std::chrono::duration<double>(Clock::now() - t0).count(), double(std::clock() - c0) / CLOCKS_PER_SEC,
            bulk_charge(r)};
}

std::vector<Workload> workloads(const study::Context& ctx, const BenchNearFieldOptions& o) {
    std::vector<Workload> all;
    for (const std::string& f : study::sample_case_files(ctx.cases_dir)) {
        model::DemCase c = input::load_dem_case(f, ctx.materials_default());
        all.push_back({std::filesystem::path(f).stem().string(), c});
    }
    const model::DemCase base = input::load_dem_case(ctx.cases_dir + "/samples/ssss-ptfe-1.59.toml", ctx.materials_default());
    for (double p : study::SweepSettings{}.pitches_deg) {
        model::DemCase c = base;
        c.charger.pitch_angle_deg = p;
        input::validate(c, input::case_library(c));
        all.push_back({fmt::format("ssss-ptfe-1.59 at {:g} deg", p), c});
    }
    std::vector<std::string> only = o.only;
    if (o.quick) only = {"ssss-ptfe-1.59", "msss-ptfe-pa66"};
    if (only.empty()) return all;
    std::vector<Workload> chosen;
    for (const Workload& w : all) {
        bool keep = false;
        for (const std::string& s : only) keep |= w.name.find(s) != std::string::npos;
        // --quick: the plain ssss-ptfe-1.59 and its 450 deg design only, of the pitches.
        if (o.quick && w.name.find(" at ") != std::string::npos && w.name.find("450") == std::string::npos) keep = false;
        if (keep) chosen.push_back(w);
    }
    return chosen;
}
}  // namespace

void run_bench_near_field(const study::Context& ctx, const BenchNearFieldOptions& o) {
    const std::vector<Workload> loads = workloads(ctx, o);
    io::TextTable t;
    t.header = {"workload", "with [s]", "without [s]", "with / without", "run by run (median)", "CPU with / without",
                "bulk charge change"};
    std::vector<double> ratios, cpu_ratios;
    for (const Workload& w : loads) {
        std::vector<double> with, without, pair, cpu_with, cpu_without;
        double q_with = 0.0, q_without = 0.0;
        bool same_with = true;
        for (int k = 0; k < o.repeats; ++k) {
            if (!o.quiet) std::cerr << fmt::format("\r  {}: run {}/{}   ", w.name, k + 1, o.repeats) << std::flush;
            const Run a = run_once(w.c, true), b = run_once(w.c, false);
            if (k > 0 && a.bulk_C != q_with) same_with = false;  // the runs are deterministic
            q_with = a.bulk_C;
            q_without = b.bulk_C;
            with.push_back(a.seconds);
            without.push_back(b.seconds);
            cpu_with.push_back(a.cpu_seconds);
            cpu_without.push_back(b.cpu_seconds);
            pair.push_back(a.seconds / b.seconds);
        }
        const double ratio = median(with) / median(without);
        const double cpu_ratio = median(cpu_with) / median(cpu_without);
        ratios.push_back(ratio);
        cpu_ratios.push_back(cpu_ratio);
        t.rows.push_back({w.name, fmt::format("{:.2f}", median(with)), fmt::format("{:.2f}", median(without)),
                          fmt::format("{:.2f}", ratio), fmt::format("{:.2f}", median(pair)), fmt::format("{:.2f}", cpu_ratio),
                          std::isnan(q_with) ? "no charging"
                                             : fmt::format("{:+.2f}%{}", 100.0 * (q_with / q_without - 1.0),
                                                           same_with ? "" : " (runs differ!)")});
    }
    if (!o.quiet) std::cerr << "\n";
    std::cout << fmt::format(
        "near field of Eq. 22: wall time of tribo dem with it and without it (--no-near-field), alternating, median of {} "
        "each, one core (and the ratio of the medians of their CPU times, less disturbed by other work on the host); "
        "bulk charge change: avg set, with against without\n",
        o.repeats);
    std::cout << t.str();
    if (!ratios.empty())
        std::cout << fmt::format("largest with / without: wall {:.2f}, CPU {:.2f}; median wall {:.2f}, CPU {:.2f} (target: at most 1.3)\n",
                                 *std::max_element(ratios.begin(), ratios.end()),
                                 *std::max_element(cpu_ratios.begin(), cpu_ratios.end()), median(ratios), median(cpu_ratios));
}

}  // namespace tribo::bench
