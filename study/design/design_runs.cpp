#include "study/design/design_runs.h"

#include "io/progress.h"
#include "model/input_error.h"
#include "numerics/evaluation_cache.h"
#include "study/core/parallel.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

namespace tribo::study {

namespace {

// Cache key: the variables' values in the spec's order, then the DEM seed.
std::vector<double> key_of(const model::DesignSpec& s, const DesignJob& j) {
    std::vector<double> k;
    for (const auto& v : s.variables) k.push_back(j.values.at(v.name));
    k.push_back(static_cast<double>(j.seed));
    return k;
}

std::string signature(const model::DesignSpec& s, const std::vector<std::string>& outcomes) {
    std::string vars, outs;
    for (const auto& v : s.variables) vars += (vars.empty() ? "" : ",") + v.name;
    for (const auto& o : outcomes) outs += (outs.empty() ? "" : ",") + o;
    return fmt::format("tribo design; sample {}; inputs {}; near_field {}; keys {},seed; outputs {},wall_s,complete", s.sample_case,
                       s.inputs_file.empty() ? "-" : s.inputs_file, s.near_field ? "on" : "off", vars, outs);
}

// A cache entry: the outcomes (NaN for an incomplete run: they cover only the particles that
// left), the wall time, and 1 for a complete run; the reason of an incomplete one is not stored
// (reported as "incomplete (a cached run)").
std::vector<double> stored(const RunOutcome& o) {
    std::vector<double> v = o.values;
    if (!o.incomplete.empty()) v.assign(v.size(), std::numeric_limits<double>::quiet_NaN());
    v.push_back(o.wall_s);
    v.push_back(o.incomplete.empty() ? 1.0 : 0.0);
    return v;
}

RunOutcome restored(const std::vector<double>& v, std::size_t n) {
    RunOutcome o;
    o.values.assign(v.begin(), v.begin() + static_cast<long>(n));
    o.wall_s = v.at(n);
    if (v.at(n + 1) == 0.0) o.incomplete = "incomplete (a cached run)";
    return o;
}

}  // namespace

std::uint64_t design_seed(const model::DesignSpec& s, int replicate) { return s.seed + static_cast<std::uint64_t>(replicate); }

std::uint64_t confirmation_seed(const model::DesignSpec& s, int replicate) {
    return s.seed + static_cast<std::uint64_t>(s.replicates) + static_cast<std::uint64_t>(replicate);
}

DesignRunsResult run_design_jobs(const std::vector<DesignJob>& jobs, const model::DemCase& base, const model::DesignSpec& spec,
                                 const std::vector<std::string>& outcome_names, const RunEvaluator& eval,
                                 const DesignRunSettings& settings) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    numerics::EvaluationCache cache = settings.cache_file.empty() ? numerics::EvaluationCache()
                                                                  : numerics::EvaluationCache(settings.cache_file, signature(spec, outcome_names));
    DesignRunsResult out;
    std::vector<std::size_t> todo;
    std::map<std::vector<double>, std::size_t> first_of_key;  // a (point, seed) asked twice runs once
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        const auto key = key_of(spec, jobs[j]);
        if (cache.find(key)) ++out.from_cache;
        else if (first_of_key.emplace(key, j).second) todo.push_back(j);
    }
    if (!settings.quiet)
        std::cerr << fmt::format("design: {} runs, {} from the cache, {} to run\n", jobs.size(), out.from_cache, todo.size());
    std::mutex lock;
    double done_wall = 0.0;
    parallel_for(
        todo.size(), settings.jobs,
        [&](std::size_t t) {
            const DesignJob& job = jobs[todo[t]];
            const model::DemCase c = case_at_point(base, spec, job.values, job.seed);
            RunOutcome o = eval(c, settings.stop);
            if (settings.stop && settings.stop->load()) return;  // possibly cut short: not kept
            if (o.values.size() != outcome_names.size()) throw std::logic_error("design: the evaluator's outcome count");
            std::lock_guard<std::mutex> g(lock);
            cache.insert(key_of(spec, job), {stored(o), {}});
            ++out.run_now;
            done_wall += o.wall_s;
        },
        settings.stop,
        [&](std::size_t, std::size_t n) {
            std::lock_guard<std::mutex> g(lock);
            if (!settings.quiet)
                std::cerr << io::progress_line(double(out.run_now) / double(n), elapsed(), fmt::format("{}/{} runs", out.run_now, n))
                          << std::flush;
        });
    if (!settings.quiet && !todo.empty()) std::cerr << "\n";
    out.stopped = settings.stop && settings.stop->load();
    for (const DesignJob& j : jobs)
        if (const numerics::Evaluation* e = cache.find(key_of(spec, j))) out.runs.push_back({j, restored(e->values, outcome_names.size())});
    out.wall_s = elapsed();
    return out;
}

}  // namespace tribo::study
