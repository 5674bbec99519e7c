#pragma once
// `tribo sensitivity`: Morris elementary-effects screening (numerics/morris.h)
// of the declared unpublished inputs (cases/unpublished.toml) over their declared ranges, on a
// named subset of the samples. Each design point is one DEM run per sample (case_at +
// run_figures, study/job/input_runs.h), run on a pool of threads and kept in a resumable
// EvaluationCache per sample, so that an interrupted study redoes only the runs it lacks.
//
// Inputs that cannot act on a sample (a material or a pair the sample does not hold, e.g. the
// PA66 moduli for ssms-ptfe) are left out of that sample's runs: points of a trajectory that
// differ only in such inputs are then the same run (evaluated once), and their effects are exactly
// zero by construction, not by a noisy difference of two runs.
//
// The evaluation is injectable (Evaluator), so tests run the whole machinery on analytic stand-ins.
#include "numerics/input_range.h"
#include "numerics/morris.h"
#include "study/core/context.h"
#include "study/job/input_runs.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tribo::study {

struct SensitivitySettings {
    std::vector<std::string> samples{"ssms-ptfe", "msss-ptfe-pvc"};  // case names in CASES/samples
    std::vector<std::string> inputs;  // empty or {"all"}: every numeric declared input
    int trajectories = 4;             // r
    int levels = 4;                   // p (even)
    std::uint64_t seed = 1;
    bool check = false;               // a second design with check_seed (the ranking's stability)
    std::uint64_t check_seed = 2;
    int jobs = 0;                     // 0: all cores
    bool quiet = false;
    bool near_field = true;           // false: the runs leave out Eq. 22's near field (input_runs.h)
};

struct SensitivitySample {
    std::string name, case_path;
    std::vector<bool> acts;  // per screened input: can it change this sample's run?
};

// Everything a study is a pure function of: validated inputs, samples and designs.
struct SensitivityPlan {
    std::string declared_path;                 // cases/unpublished.toml as used
    std::vector<numerics::InputRange> ranges;  // the screened inputs, in design order
    std::vector<std::string> units;            // their units, as declared
    std::vector<std::string> not_screened;     // the readings (choices); with "all", inputs no sample records
    std::vector<SensitivitySample> samples;
    int r = 0, p = 0;
    std::vector<numerics::MorrisDesign> designs;  // [0]: seed; [1]: the check seed (if asked)
};

// The plan of `s` with the samples of cases_dir/samples. Bad options are InputErrors naming the
// command-line option and value (--samples, --inputs, --trajectories, --levels); nothing is written.
SensitivityPlan plan_sensitivity(const std::string& cases_dir, const SensitivitySettings& s);

// The designs of a plan whose ranges and samples are set (seeds and r, p as given); used by
// plan_sensitivity and by tests.
void make_designs(SensitivityPlan& plan, int r, int p, std::uint64_t seed, bool check, std::uint64_t check_seed);

// One evaluation: the figures of `sample` at `values` (input name -> SI value; only the inputs
// that act on the sample). Must be deterministic. `stop` may cut it short: what it returns when
// the stop flag is set is discarded.
using Evaluator = std::function<RunFigures(const SensitivitySample& sample, const std::map<std::string, double>& values,
                                           const std::atomic<bool>* stop)>;

// The DEM evaluator: case_at(sample.case_path, values) and run_figures.
Evaluator dem_evaluator(bool near_field = true);

struct SensitivityOutcome {
    // outputs[d][s][j]: design d, sample s, point j: figure_values, then wall_s, checks (1/0), complete (1/0).
    std::vector<std::vector<std::vector<std::vector<double>>>> outputs;
    // effects[d][s]: the Morris analysis of the 8 figures (figure_names()).
    std::vector<std::vector<numerics::MorrisResult>> effects;
    int runs_needed = 0;      // distinct (sample, acting values) evaluations of the whole study
    int runs_from_cache = 0;  // of those, found in the caches
    int runs_evaluated = 0;   // evaluated now (and cached)
    int runs_failed = 0;      // evaluations that threw (figures NaN, not cached: retried next time)
    std::vector<std::string> failures;
    int runs_incomplete = 0;  // distinct runs that are incomplete (clogged, time limit): figures NaN
    std::vector<std::string> incomplete;  // each: sample, acting values and why
    double evaluated_wall_s = 0.0;  // sum of the evaluated runs' own wall times
    double all_runs_wall_s = 0.0;   // sum of the own wall times of every distinct run (cached ones as stored)
    double wall_s = 0.0;            // the study's wall time
    bool complete = false;          // false: stopped; outputs and effects are empty then
};

// Runs (or resumes) the study. cache_dir: a folder for one cache file per sample
// (<sample>.cache, created); empty: in memory only.
SensitivityOutcome run_sensitivity(const SensitivityPlan& plan, const Evaluator& eval, const std::string& cache_dir,
                                   int jobs, const std::atomic<bool>* stop, bool quiet);

// The text of the result files (docs/formats.md, "tribo sensitivity").
std::string design_csv(const SensitivityPlan& plan);
std::string runs_csv(const SensitivityPlan& plan, const SensitivityOutcome& o);
std::string effects_csv(const SensitivityPlan& plan, const SensitivityOutcome& o);
// Spearman rank correlation of mu* between the two seeds, per sample and quantity (NaN where
// a quantity has no finite mu* for some input); needs a plan with a check design.
std::vector<std::vector<double>> seed_spearman(const SensitivityPlan& plan, const SensitivityOutcome& o);
std::string seed_check_csv(const SensitivityPlan& plan, const SensitivityOutcome& o);
// One tornado plot per quantity (tornado-<quantity>.{png,svg,csv,gp} in dir, both samples side by
// side, seed design); quantities without a finite mu* are skipped. Returns the figure names written.
std::vector<std::string> write_tornado_figures(const SensitivityPlan& plan, const SensitivityOutcome& o,
                                               const std::string& dir);
// run.toml: program, version, command line, seeds, k, r, p, samples, the inputs with their ranges,
// the readings not screened, the declared file and the timing.
std::string sensitivity_provenance(const SensitivityPlan& plan, const SensitivityOutcome& o, const std::string& command_line,
                                   const std::string& cache_dir);
// The top `top` inputs per sample and quantity, and the seed check if there is one.
std::string ranking_text(const SensitivityPlan& plan, const SensitivityOutcome& o, int top = 5);

}  // namespace tribo::study
