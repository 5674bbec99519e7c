#pragma once
// The DEM runs of a design study, each a (point, replicate) pair, run in parallel and kept in a
// cache file as each finishes (numerics/evaluation_cache.h), so that a stopped study resumes with
// the runs it had and a rerun of a finished one runs nothing. A run cut short by a signal is not
// kept; an incomplete run (clogged, time limit) is kept as an outcome with its reason.
#include "model/dem_case.h"
#include "model/design_spec.h"
#include "study/design/design_point.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tribo::study {

// What one run gives: outcome values in the order of the evaluator's names (NaN where a run has
// none), and "" or why it is incomplete.
struct RunOutcome {
    std::vector<double> values;
    std::string incomplete;
    double wall_s = 0.0;
};
using RunEvaluator = std::function<RunOutcome(const model::DemCase& c, const std::atomic<bool>* stop)>;

struct DesignJob {
    std::string role;   // "design", "confirm-chosen", "confirm-paper", ...
    int point = 0;      // index among the role's points
    int replicate = 0;
    std::uint64_t seed = 0;
    DesignPoint values;
};

struct DesignRun {
    DesignJob job;
    RunOutcome outcome;
    bool complete() const { return outcome.incomplete.empty(); }
};

struct DesignRunSettings {
    std::string cache_file;  // empty: in memory only
    int jobs = 0;            // threads (0: all cores)
    bool quiet = false;
    const std::atomic<bool>* stop = nullptr;
};

// Every job's run (from the cache, or run now), in the jobs' order. `outcome_names` name the
// evaluator's values (they and the variables are the cache's signature). A stop returns the runs
// done so far with `stopped` set.
struct DesignRunsResult {
    std::vector<DesignRun> runs;
    int from_cache = 0, run_now = 0;
    bool stopped = false;
    double wall_s = 0.0;
};
DesignRunsResult run_design_jobs(const std::vector<DesignJob>& jobs, const model::DemCase& base, const model::DesignSpec& spec,
                                 const std::vector<std::string>& outcome_names, const RunEvaluator& eval,
                                 const DesignRunSettings& settings);

// The seeds of a study: replicate r of the design uses seed + r at every point (common random
// numbers: the points' differences then carry less run-to-run noise), the confirmation runs
// fresh seeds after those.
std::uint64_t design_seed(const model::DesignSpec& s, int replicate);
std::uint64_t confirmation_seed(const model::DesignSpec& s, int replicate);

}  // namespace tribo::study
