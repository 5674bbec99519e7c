#pragma once
// The model `tribo fit` fits: per target case and point of the fitted inputs, one DEM run (a
// CaseModel) reduced to three outputs, the sorted ends of [bulk(min set), bulk(max set)] and
// PP/PW with their standard errors. Every (case, point) runs once: the runs are cached per case
// (in memory, or in DIR.cache/ so that an interrupted fit resumes), and the incomplete ones are
// noted, never fitted.
#include "numerics/evaluation_cache.h"
#include "numerics/input_range.h"
#include "study/inputs/fit_study.h"
#include "study/job/input_runs.h"

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace tribo::study {

// The three outputs of a case at one point: sorted range ends and PP/PW, with standard errors.
numerics::Evaluation case_outputs(const RunFigures& f);

// Per-case caches of runs, safe to use from the worker threads.
class CaseCaches {
public:
    // `dir` empty: in memory only. `fingerprint` names what the runs depend on beyond the case and
    // the point; a cache file made under another one is not used.
    CaseCaches(const std::vector<std::string>& cases, const std::vector<std::string>& inputs, const std::string& dir,
               const std::string& fingerprint);
    // The cached outputs of case c at x, or the model's (run outside the lock).
    numerics::Evaluation get(const std::string& c, const std::vector<double>& x, const std::function<numerics::Evaluation()>& run);
    int runs() const { return runs_; }

private:
    std::map<std::string, std::unique_ptr<numerics::EvaluationCache>> caches_;
    std::mutex mutex_;
    int runs_ = 0;
};

// The fit's model over the DEM: every target case at a point of the fitted inputs (with the
// --fixed values), each (case, point) run once through the caches; the incomplete runs are noted.
class FitModel {
public:
    FitModel(const CaseModel& model, CaseCaches& caches, const std::vector<numerics::InputRange>& ranges,
             std::map<std::string, double> fixed, std::vector<std::string> case_ids, int jobs, const std::atomic<bool>* stop);

    // Case c at x: its three outputs (NaN when the run is incomplete).
    numerics::Evaluation case_eval(const std::string& c, const std::vector<double>& x);
    // The model of the numerics: every case at x, in the targets' order (the cases in parallel);
    // io::RunIncomplete if a case's run is incomplete, unless design_stage.
    numerics::Evaluation full(const std::vector<double>& x);

    const std::vector<std::string>& case_ids() const { return case_ids_; }
    // "case at values" -> why, for the runs made or found incomplete by this fit.
    const std::map<std::string, std::string>& incomplete() const { return incomplete_; }

    // Only the surface's design may hold an incomplete point (it is left out of the surface); the
    // direct method and the check at the fitted values need every case's outputs there.
    bool design_stage = false;

private:
    std::map<std::string, double> values_of(const std::vector<double>& x) const;
    std::string point_text(const std::string& c, const std::vector<double>& x) const;

    const CaseModel& model_;
    CaseCaches& caches_;
    const std::vector<numerics::InputRange>& ranges_;
    const std::map<std::string, double> fixed_;
    const std::vector<std::string> case_ids_;
    const int jobs_;
    const std::atomic<bool>* stop_;
    std::mutex incomplete_mutex_;
    std::map<std::string, std::string> incomplete_;
};

}  // namespace tribo::study
