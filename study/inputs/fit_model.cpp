#include "study/inputs/fit_model.h"

#include "io/exit_status.h"
#include "study/core/parallel.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace tribo::study {

namespace fs = std::filesystem;

numerics::Evaluation case_outputs(const RunFigures& f) {
    numerics::Evaluation e;
    const bool min_is_low = f.bulk_min_C <= f.bulk_max_C;
    e.values = {std::min(f.bulk_min_C, f.bulk_max_C), std::max(f.bulk_min_C, f.bulk_max_C), f.pp_over_pw};
    e.std_errors = {min_is_low ? f.bulk_min_se_C : f.bulk_max_se_C, min_is_low ? f.bulk_max_se_C : f.bulk_min_se_C,
                    f.pp_over_pw_se};
    for (double& s : e.std_errors)
        if (!std::isfinite(s)) s = 0.0;
    // An incomplete run (clogged, time limit) has no outputs: its figures cover only the particles
    // that left before it stopped. NaN keeps it out of a response surface (and out of the cache's use).
    if (!f.incomplete.empty()) e.values.assign(e.values.size(), std::numeric_limits<double>::quiet_NaN());
    return e;
}

CaseCaches::CaseCaches(const std::vector<std::string>& cases, const std::vector<std::string>& inputs, const std::string& dir,
                       const std::string& fingerprint) {
    std::string names;
    for (const auto& n : inputs) names += n + ",";
    for (const std::string& c : cases) {
        if (dir.empty()) {
            caches_[c] = std::make_unique<numerics::EvaluationCache>();
        } else {
            fs::create_directories(dir);
            caches_[c] = std::make_unique<numerics::EvaluationCache>(
                dir + "/" + c + ".cache", fmt::format("tribo fit v1; case {}; inputs {}; {}", c, names, fingerprint));
        }
    }
}

numerics::Evaluation CaseCaches::get(const std::string& c, const std::vector<double>& x,
                                     const std::function<numerics::Evaluation()>& run) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (const numerics::Evaluation* e = caches_.at(c)->find(x)) return *e;
    }
    numerics::Evaluation e = run();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!caches_.at(c)->find(x)) {
        caches_.at(c)->insert(x, e);
        ++runs_;
    }
    return e;
}

FitModel::FitModel(const CaseModel& model, CaseCaches& caches, const std::vector<numerics::InputRange>& ranges,
                   std::map<std::string, double> fixed, std::vector<std::string> case_ids, int jobs, const std::atomic<bool>* stop)
    : model_(model), caches_(caches), ranges_(ranges), fixed_(std::move(fixed)), case_ids_(std::move(case_ids)), jobs_(jobs),
      stop_(stop) {}

numerics::Evaluation FitModel::case_eval(const std::string& c, const std::vector<double>& x) {
    numerics::Evaluation e = caches_.get(c, x, [&] {
        const RunFigures f = model_(c, values_of(x));
        if (!f.incomplete.empty()) {
            std::lock_guard<std::mutex> g(incomplete_mutex_);
            incomplete_[point_text(c, x)] = f.incomplete;
        }
        return case_outputs(f);
    });
    if (!e.values.empty() && !std::isfinite(e.values.front())) {  // incomplete, made now or cached
        std::lock_guard<std::mutex> g(incomplete_mutex_);
        incomplete_.emplace(point_text(c, x), "incomplete (a cached run)");
    }
    return e;
}

numerics::Evaluation FitModel::full(const std::vector<double>& x) {
    std::vector<numerics::Evaluation> per(case_ids_.size());
    parallel_for(case_ids_.size(), jobs_, [&](std::size_t c) { per[c] = case_eval(case_ids_[c], x); }, stop_);
    numerics::Evaluation e;
    for (std::size_t c = 0; c < per.size(); ++c) {
        const auto& p = per[c];
        if (!design_stage && !p.values.empty() && !std::isfinite(p.values.front())) {
            std::lock_guard<std::mutex> g(incomplete_mutex_);
            throw io::RunIncomplete(fmt::format("fit: the run of {} is {}; a fit is never made from an incomplete run",
                                                point_text(case_ids_[c], x), incomplete_.at(point_text(case_ids_[c], x))));
        }
        e.values.insert(e.values.end(), p.values.begin(), p.values.end());
        e.std_errors.insert(e.std_errors.end(), p.std_errors.begin(), p.std_errors.end());
    }
    return e;
}

std::map<std::string, double> FitModel::values_of(const std::vector<double>& x) const {
    std::map<std::string, double> v = fixed_;
    for (std::size_t i = 0; i < ranges_.size(); ++i) v[ranges_[i].name] = x[i];
    return v;
}

std::string FitModel::point_text(const std::string& c, const std::vector<double>& x) const {
    std::string t = c + " at";
    for (std::size_t i = 0; i < ranges_.size(); ++i) t += fmt::format(" {} = {:.6g}", ranges_[i].name, x[i]);
    return t;
}

}  // namespace tribo::study
