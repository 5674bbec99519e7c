#pragma once
// `tribo design FILE --out DIR`: a charge-aware, clog-aware design study of a charger (the
// method). Runs: a quasi-random design of the variables (Sobol), each point with replicates
// (common seeds across points); a Kriging surface per outcome with its leave-one-out error
// against the replicate scatter, and one of the clog fraction; the first objective's best
// designs under the constraints (NLopt's COBYLA over the continuous variables, each combination
// of the discrete ones); with two objectives the predicted Pareto front. Then confirmation:
// fresh replicates at the best candidate and at the paper's design (270 deg, 19 mm, 45 mm, one
// segment), Welch's test between them; a candidate any of whose confirmation replicates clogs
// (or stops at the time limit) is rejected and the next one confirmed.
// The runs are cached in OUT.cache/runs.cache as they finish: a stopped study resumes.
#include "study/core/context.h"

#include <atomic>
#include <string>

namespace tribo::study {

struct DesignStudyOptions {
    std::string design_file, out;
    int jobs = 0;
    bool quiet = false;
    int max_candidates = 3;  // confirmed in turn until one has no clogged replicate
};

// Writes OUT (design.csv, points.csv, surface.csv, candidates.csv, pareto.csv with two
// objectives, confirmation.csv, design.txt, chosen/case.toml, run.toml). InputError for a bad
// design file; io::Interrupted on a stop (the finished runs stay in the cache).
void run_design_study(const Context& ctx, const DesignStudyOptions& o, const std::atomic<bool>* stop);

}  // namespace tribo::study
