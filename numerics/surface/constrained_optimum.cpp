#include "numerics/surface/constrained_optimum.h"

#include "numerics/sobol_design.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

namespace tribo::numerics {

namespace {

// What the NLopt callbacks share: the full point built from the free coordinates, the best
// feasible and the least infeasible points seen, and an exception thrown by f or g.
struct Search {
    const ConstrainedProblem& problem;
    double tolerance;
    std::vector<int> free;  // indices of the free coordinates
    Eigen::VectorXd full;   // fixed coordinates in place
    Eigen::VectorXd last_free;
    std::vector<double> last_g;
    double last_f = 0.0;
    int evaluations = 0;
    ConstrainedOptimum best;        // feasible
    ConstrainedOptimum least_bad;   // smallest largest violation
    std::exception_ptr error;

    // f and every g at one point (once per point: NLopt asks for f and each g_i separately).
    void evaluate(const double* x) {
        const Eigen::Map<const Eigen::VectorXd> xf(x, static_cast<Eigen::Index>(free.size()));
        if (evaluations > 0 && xf == last_free) return;
        for (std::size_t k = 0; k < free.size(); ++k) full(free[k]) = x[k];
        last_free = xf;
        last_f = problem.objective(full);
        double violation = -std::numeric_limits<double>::infinity();
        last_g.resize(problem.constraints.size());
        for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
            last_g[i] = problem.constraints[i](full);
            violation = std::max(violation, std::isnan(last_g[i]) ? std::numeric_limits<double>::infinity() : last_g[i]);
        }
        ++evaluations;
        if (std::isnan(last_f)) return;
        if (violation <= tolerance && (!best.feasible || last_f > best.value)) best = {full, last_f, true, violation, 0};
        if (least_bad.x.size() == 0 || violation < least_bad.max_violation ||
            (violation == least_bad.max_violation && last_f > least_bad.value))
            least_bad = {full, last_f, false, violation, 0};
    }
};

struct ConstraintData {
    Search* search;
    std::size_t index;
};

double objective_callback(unsigned, const double* x, double*, void* data) {
    auto* s = static_cast<Search*>(data);
    try {
        s->evaluate(x);
    } catch (...) {
        s->error = std::current_exception();
        throw nlopt::forced_stop();
    }
    return s->last_f;
}

double constraint_callback(unsigned, const double* x, double*, void* data) {
    auto* c = static_cast<ConstraintData*>(data);
    try {
        c->search->evaluate(x);
    } catch (...) {
        c->search->error = std::current_exception();
        throw nlopt::forced_stop();
    }
    return c->search->last_g[c->index];
}

void check_problem(const ConstrainedProblem& p, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
    const auto bad = [](const std::string& what) { throw std::invalid_argument("maximise_constrained: " + what); };
    if (p.dimension < 1) bad("the dimension must be >= 1");
    if (!p.objective) bad("no objective");
    for (const auto& g : p.constraints)
        if (!g) bad("an empty constraint");
    if (lo.size() != p.dimension || hi.size() != p.dimension) bad("bounds of the wrong size");
    for (int k = 0; k < p.dimension; ++k)
        if (!(lo(k) <= hi(k))) bad("bounds crossed at coordinate " + std::to_string(k));
    for (const auto& f : p.fixed)
        if (f.index < 0 || f.index >= p.dimension || !(f.value >= lo(f.index) && f.value <= hi(f.index)))
            bad("fixed coordinate " + std::to_string(f.index) + " = " + std::to_string(f.value) +
                " is not a coordinate inside its bounds");
}

}  // namespace

ConstrainedOptimum maximise_constrained(const ConstrainedProblem& problem, const ConstrainedOptions& options) {
    const int d = problem.dimension;
    const Eigen::VectorXd lo = problem.lower.size() ? problem.lower : Eigen::VectorXd::Zero(std::max(d, 0));
    const Eigen::VectorXd hi = problem.upper.size() ? problem.upper : Eigen::VectorXd::Ones(std::max(d, 0));
    check_problem(problem, lo, hi);
    if (options.starts < 0 || options.seed < 0 || options.max_evaluations < 1)
        throw std::invalid_argument("maximise_constrained: starts, seed >= 0 and max_evaluations >= 1 are needed");

    Search search{problem, options.feasibility_tolerance, {}, (lo + hi) / 2.0, {}, {}, 0.0, 0, {}, {}, nullptr};
    std::vector<bool> is_fixed(d, false);
    for (const auto& f : problem.fixed) {
        is_fixed[f.index] = true;
        search.full(f.index) = f.value;
    }
    for (int k = 0; k < d; ++k)
        if (!is_fixed[k]) search.free.push_back(k);
    const int m = static_cast<int>(search.free.size());

    std::vector<std::vector<double>> starts;
    for (const auto& s : options.start_points) {
        if (s.size() != d) throw std::invalid_argument("maximise_constrained: a start point of the wrong dimension");
        std::vector<double> x(m);
        for (int k = 0; k < m; ++k) x[k] = std::clamp(s(search.free[k]), lo(search.free[k]), hi(search.free[k]));
        starts.push_back(x);
    }
    if (m > 0 && options.starts > 0)
        for (const auto& u : sobol_design(m, options.starts, options.seed)) {
            std::vector<double> x(m);
            for (int k = 0; k < m; ++k) x[k] = lo(search.free[k]) + u[k] * (hi(search.free[k]) - lo(search.free[k]));
            starts.push_back(x);
        }

    if (m == 0) {
        search.evaluate(nullptr);  // everything fixed: the one point there is
    } else {
        std::vector<ConstraintData> constraint_data(problem.constraints.size());
        for (std::size_t i = 0; i < constraint_data.size(); ++i) constraint_data[i] = {&search, i};
        std::vector<double> lower(m), upper(m);
        for (int k = 0; k < m; ++k) {
            lower[k] = lo(search.free[k]);
            upper[k] = hi(search.free[k]);
        }
        for (auto x : starts) {
            nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(m));
            opt.set_lower_bounds(lower);
            opt.set_upper_bounds(upper);
            opt.set_max_objective(objective_callback, &search);
            for (auto& c : constraint_data) opt.add_inequality_constraint(constraint_callback, &c, options.feasibility_tolerance);
            opt.set_xtol_abs(options.x_tolerance);
            opt.set_maxeval(options.max_evaluations);
            double value = 0.0;
            try {
                opt.optimize(x, value);
            } catch (const std::exception&) {
                // A stop for round-off or an evaluation limit keeps the points seen; f's or g's
                // own exception is rethrown below.
            }
            if (search.error) std::rethrow_exception(search.error);
        }
    }
    ConstrainedOptimum result = search.best.feasible ? search.best : search.least_bad;
    result.evaluations = search.evaluations;
    return result;
}

}  // namespace tribo::numerics
