#include "numerics/least_squares.h"

#include "numerics/sobol_design.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>

namespace tribo::numerics {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
// The start is kept this far inside the range: the logistic transform has no preimage of 0 or 1.
constexpr double edge = 1e-6;

using Matrix = std::vector<std::vector<double>>;

struct NlinearFree {
    void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct MatrixFree {
    void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
struct VectorFree {
    void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct EigenFree {
    void operator()(gsl_eigen_symmv_workspace* w) const { gsl_eigen_symmv_free(w); }
};
struct LinearFree {
    void operator()(gsl_multifit_linear_workspace* w) const { gsl_multifit_linear_free(w); }
};
using GslMatrix = std::unique_ptr<gsl_matrix, MatrixFree>;
using GslVector = std::unique_ptr<gsl_vector, VectorFree>;

double logistic(double z) { return 1.0 / (1.0 + std::exp(-z)); }
double logit(double u) { return std::log(u / (1.0 - u)); }

TargetResidual residual_of(const Target& t, double model, double sigma_model) {
    TargetResidual r;
    r.group = t.group;
    r.name = t.name;
    r.target = t.value;
    r.model = model;
    r.sigma = std::sqrt(t.sigma * t.sigma + sigma_model * sigma_model);
    r.raw = model - t.value;
    r.weighted = r.raw / r.sigma;
    return r;
}

// One problem's solver state: the evaluations so far, the targets in play, the frozen model
// standard errors. GSL calls back through the static functions; an exception thrown by the model
// is kept and rethrown once GSL has returned (it must not cross GSL's C frames).
class Solver {
public:
    Solver(const FitProblem& p, const FitOptions& o) : p_(p), o_(o), k_(p.inputs.size()) {}

    const Evaluation& evaluate_u(const std::vector<double>& u) {
        const Evaluation& e = memo_.evaluate(from_unit(p_.inputs, u), p_.model);
        if (e.values.size() != p_.targets.size())
            throw std::runtime_error("fit: the model returned " + std::to_string(e.values.size()) + " outputs for " +
                                     std::to_string(p_.targets.size()) + " targets");
        for (std::size_t i = 0; i < e.values.size(); ++i)
            if (!std::isfinite(e.values[i]) || (!e.std_errors.empty() && !std::isfinite(e.std_errors[i])))
                throw std::runtime_error("fit: the model returned a non-finite output for target '" + p_.targets[i].name + "'");
        return e;
    }
    std::vector<double> model_sigma_at(const std::vector<double>& u) {
        const Evaluation& e = evaluate_u(u);
        return e.std_errors.empty() ? std::vector<double>(p_.targets.size(), 0.0) : e.std_errors;
    }
    double total_sigma(std::size_t i) const {
        const double s = std::hypot(p_.targets[i].sigma, sigma_model_[i]);
        if (!(s > 0.0)) throw std::invalid_argument("fit: target '" + p_.targets[i].name + "' has no uncertainty (sigma = 0)");
        return s;
    }
    void set_sigma_model(std::vector<double> s) { sigma_model_ = std::move(s); }
    const std::vector<double>& sigma_model() const { return sigma_model_; }
    void set_active(std::vector<std::size_t> a) { active_ = std::move(a); }
    int model_calls() const { return memo_.model_calls(); }

    // Weighted residuals of the active targets at u.
    std::vector<double> residuals(const std::vector<double>& u) {
        const Evaluation& e = evaluate_u(u);
        std::vector<double> r(active_.size());
        for (std::size_t a = 0; a < active_.size(); ++a) {
            const std::size_t i = active_[a];
            r[a] = (e.values[i] - p_.targets[i].value) / total_sigma(i);
        }
        return r;
    }
    // d(weighted residual of active target a)/du_j by finite differences: J[a][j].
    Matrix jacobian_u(const std::vector<double>& u) {
        const std::vector<double> r0 = residuals(u);
        Matrix J(active_.size(), std::vector<double>(k_));
        for (std::size_t j = 0; j < k_; ++j) {
            const double h = o_.fd_step;
            std::vector<double> up = u, down = u;
            if (o_.central_differences && u[j] + h <= 1.0 && u[j] - h >= 0.0) {
                up[j] = u[j] + h;
                down[j] = u[j] - h;
                const std::vector<double> rp = residuals(up), rm = residuals(down);
                for (std::size_t a = 0; a < active_.size(); ++a) J[a][j] = (rp[a] - rm[a]) / (up[j] - down[j]);
            } else {
                // Forward, or backward where forward would leave the range.
                up[j] = u[j] + h <= 1.0 ? u[j] + h : u[j] - h;
                const std::vector<double> rp = residuals(up);
                for (std::size_t a = 0; a < active_.size(); ++a) J[a][j] = (rp[a] - r0[a]) / (up[j] - u[j]);
            }
        }
        return J;
    }

    struct Solved {
        std::vector<double> z;
        int iterations = 0;
        bool converged = false;
        std::string stop;
    };
    Solved solve(std::vector<double> z0) {
        gsl_multifit_nlinear_fdf fdf{};
        fdf.f = &Solver::f_callback;
        fdf.df = &Solver::df_callback;
        fdf.fvv = nullptr;
        fdf.n = active_.size();
        fdf.p = k_;
        fdf.params = this;
        gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
        params.solver = gsl_multifit_nlinear_solver_svd;  // robust to a rank-deficient Jacobian
        std::unique_ptr<gsl_multifit_nlinear_workspace, NlinearFree> w(
            gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, active_.size(), k_));
        if (!w) throw std::runtime_error("fit: gsl_multifit_nlinear_alloc failed");
        gsl_vector_view zv = gsl_vector_view_array(z0.data(), k_);
        error_ = nullptr;
        int status = gsl_multifit_nlinear_init(&zv.vector, &fdf, w.get());
        if (error_) std::rethrow_exception(error_);
        if (status != GSL_SUCCESS) throw std::runtime_error(std::string("fit: ") + gsl_strerror(status));
        Solved s;
        s.stop = "iteration limit";
        int small_steps = 0;  // consecutive steps below step_tol_u (FitOptions)
        std::vector<double> u_before = u_of_z(z0);
        for (int it = 0; it < o_.max_iterations; ++it) {
            status = gsl_multifit_nlinear_iterate(w.get());
            if (error_) std::rethrow_exception(error_);
            if (status == GSL_ENOPROG) {
                // The trust region found no step that lowers the cost: a minimum to rounding (or to noise).
                s.converged = true;
                s.stop = "no further progress";
                break;
            }
            if (status != GSL_SUCCESS) {
                s.stop = gsl_strerror(status);
                break;
            }
            if (o_.step_tol_u > 0.0) {
                const gsl_vector* zn = gsl_multifit_nlinear_position(w.get());
                std::vector<double> zs(k_);
                for (std::size_t j = 0; j < k_; ++j) zs[j] = gsl_vector_get(zn, j);
                const std::vector<double> u_now = u_of_z(zs);
                double step = 0.0;
                for (std::size_t j = 0; j < k_; ++j) step = std::max(step, std::abs(u_now[j] - u_before[j]));
                u_before = u_now;
                small_steps = step < o_.step_tol_u ? small_steps + 1 : 0;
                if (small_steps >= 2) {
                    s.converged = true;
                    s.stop = "small step (step_tol_u, twice)";
                    break;
                }
            }
            int info = 0;
            if (gsl_multifit_nlinear_test(o_.xtol, o_.gtol, o_.ftol, &info, w.get()) == GSL_SUCCESS) {
                s.converged = true;
                s.stop = info == 1 ? "small step (xtol)" : info == 2 ? "small gradient (gtol)" : "small cost change (ftol)";
                break;
            }
        }
        s.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w.get()));
        const gsl_vector* z = gsl_multifit_nlinear_position(w.get());
        s.z.assign(k_, 0.0);
        for (std::size_t j = 0; j < k_; ++j) s.z[j] = gsl_vector_get(z, j);
        return s;
    }

    static std::vector<double> u_of_z(const std::vector<double>& z) {
        std::vector<double> u(z.size());
        for (std::size_t j = 0; j < z.size(); ++j) u[j] = logistic(z[j]);
        return u;
    }

private:
    static std::vector<double> z_of(const gsl_vector* z) {
        std::vector<double> v(z->size);
        for (std::size_t j = 0; j < z->size; ++j) v[j] = gsl_vector_get(z, j);
        return v;
    }
    static int f_callback(const gsl_vector* z, void* params, gsl_vector* f) {
        auto* s = static_cast<Solver*>(params);
        try {
            const std::vector<double> r = s->residuals(u_of_z(z_of(z)));
            for (std::size_t a = 0; a < r.size(); ++a) gsl_vector_set(f, a, r[a]);
            return GSL_SUCCESS;
        } catch (...) {
            s->error_ = std::current_exception();
            return GSL_EBADFUNC;
        }
    }
    static int df_callback(const gsl_vector* z, void* params, gsl_matrix* J) {
        auto* s = static_cast<Solver*>(params);
        try {
            const std::vector<double> u = u_of_z(z_of(z));
            const Matrix Ju = s->jacobian_u(u);
            for (std::size_t a = 0; a < Ju.size(); ++a)
                for (std::size_t j = 0; j < u.size(); ++j) gsl_matrix_set(J, a, j, Ju[a][j] * u[j] * (1.0 - u[j]));
            return GSL_SUCCESS;
        } catch (...) {
            s->error_ = std::current_exception();
            return GSL_EBADFUNC;
        }
    }

    const FitProblem& p_;
    const FitOptions& o_;
    std::size_t k_;
    EvaluationCache memo_;
    std::vector<std::size_t> active_;
    std::vector<double> sigma_model_;
    std::exception_ptr error_;
};

void check_problem(const FitProblem& p) {
    if (p.inputs.empty()) throw std::invalid_argument("fit: no inputs to fit");
    for (const InputRange& r : p.inputs) check_range(r);
    if (p.targets.size() < p.inputs.size())
        throw std::invalid_argument("fit: " + std::to_string(p.targets.size()) + " targets cannot fix " +
                                    std::to_string(p.inputs.size()) + " inputs");
    for (const Target& t : p.targets)
        if (!std::isfinite(t.value) || !(t.sigma >= 0.0) || !std::isfinite(t.sigma))
            throw std::invalid_argument("fit: target '" + t.name + "' needs a finite value and sigma >= 0");
    if (!p.start.empty() && p.start.size() != p.inputs.size())
        throw std::invalid_argument("fit: the start has " + std::to_string(p.start.size()) + " values for " +
                                    std::to_string(p.inputs.size()) + " inputs");
    for (std::size_t j = 0; j < p.start.size(); ++j)
        if (!(p.start[j] >= p.inputs[j].low && p.start[j] <= p.inputs[j].high))
            throw std::invalid_argument("fit: the start of '" + p.inputs[j].name + "' lies outside its range");
    if (!p.model) throw std::invalid_argument("fit: no model");
}

}  // namespace

FitResult fit_least_squares(const FitProblem& p, const FitOptions& o) {
    check_problem(p);
    const std::size_t k = p.inputs.size(), n = p.targets.size();
    Solver solver(p, o);
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    solver.set_active(all);

    std::vector<double> u(k, 0.5);
    if (!p.start.empty()) u = to_unit(p.inputs, p.start);
    std::vector<double> z(k);
    for (std::size_t j = 0; j < k; ++j) z[j] = logit(std::clamp(u[j], edge, 1.0 - edge));

    FitResult res;
    solver.set_sigma_model(solver.model_sigma_at(Solver::u_of_z(z)));
    for (int pass = 1; pass <= std::max(1, o.reweight_passes); ++pass) {
        const Solver::Solved s = solver.solve(z);
        z = s.z;
        res.iterations += s.iterations;
        res.passes = pass;
        res.converged = s.converged;
        res.stop = s.stop;
        // sigma_model refreshed at the solution; another pass if a weight moved by more than 1%.
        std::vector<double> before_total(n);
        for (std::size_t i = 0; i < n; ++i) before_total[i] = solver.total_sigma(i);
        solver.set_sigma_model(solver.model_sigma_at(Solver::u_of_z(z)));
        double change = 0.0;
        for (std::size_t i = 0; i < n; ++i) change = std::max(change, std::abs(solver.total_sigma(i) / before_total[i] - 1.0));
        if (change <= 0.01) break;
    }
    u = Solver::u_of_z(z);

    // Residuals and the Gauss-Newton covariance at the solution.
    res.names.reserve(k);
    for (const InputRange& r : p.inputs) res.names.push_back(r.name);
    res.values = from_unit(p.inputs, u);
    {
        const Evaluation& e = solver.evaluate_u(u);
        for (std::size_t i = 0; i < n; ++i) {
            res.residuals.push_back(residual_of(p.targets[i], e.values[i], solver.sigma_model()[i]));
            res.chi2 += res.residuals.back().weighted * res.residuals.back().weighted;
        }
    }
    res.dof = static_cast<int>(n) - static_cast<int>(k);
    const Matrix J = solver.jacobian_u(u);
    GslMatrix jtj(gsl_matrix_alloc(k, k)), vec(gsl_matrix_alloc(k, k));
    GslVector eval(gsl_vector_alloc(k));
    for (std::size_t a = 0; a < k; ++a)
        for (std::size_t b = 0; b < k; ++b) {
            double s = 0.0;
            for (std::size_t i = 0; i < n; ++i) s += J[i][a] * J[i][b];
            gsl_matrix_set(jtj.get(), a, b, s);
        }
    {
        std::unique_ptr<gsl_eigen_symmv_workspace, EigenFree> ew(gsl_eigen_symmv_alloc(k));
        gsl_eigen_symmv(jtj.get(), eval.get(), vec.get(), ew.get());  // destroys jtj's lower triangle
        gsl_eigen_symmv_sort(eval.get(), vec.get(), GSL_EIGEN_SORT_VAL_ASC);
    }
    const double lmax = gsl_vector_get(eval.get(), k - 1);
    const double floor = o.rcond * lmax;
    Matrix cu(k, std::vector<double>(k, 0.0));
    for (std::size_t m = 0; m < k; ++m) {
        const double l = gsl_vector_get(eval.get(), m);
        res.eigenvalues.push_back(l);
        if (!(l >= floor) || !(lmax > 0.0)) {
            std::vector<double> v(k);
            for (std::size_t a = 0; a < k; ++a) v[a] = gsl_matrix_get(vec.get(), a, m);
            res.unidentified.push_back(v);
        }
        const double inv = lmax > 0.0 ? 1.0 / std::max(l, floor) : inf;
        for (std::size_t a = 0; a < k; ++a)
            for (std::size_t b = 0; b < k; ++b)
                cu[a][b] += gsl_matrix_get(vec.get(), a, m) * inv * gsl_matrix_get(vec.get(), b, m);
    }
    res.quantile = gsl_cdf_ugaussian_Pinv(0.975);
    if (o.scale_covariance && res.dof > 0) {
        const double birge2 = std::max(1.0, res.chi2 / res.dof);
        for (auto& row : cu)
            for (double& c : row) c *= birge2;
        res.quantile = gsl_cdf_tdist_Pinv(0.975, res.dof);
    }
    res.covariance.assign(k, std::vector<double>(k));
    res.correlation.assign(k, std::vector<double>(k));
    for (std::size_t a = 0; a < k; ++a) {
        const double da = unit_scale(p.inputs[a], u[a]);
        for (std::size_t b = 0; b < k; ++b) {
            res.covariance[a][b] = da * unit_scale(p.inputs[b], u[b]) * cu[a][b];
            res.correlation[a][b] = a == b ? 1.0 : cu[a][b] / std::sqrt(cu[a][a] * cu[b][b]);
        }
        const double su = std::sqrt(cu[a][a]);
        res.std_errors.push_back(std::abs(da) * su);
        res.ci95_low.push_back(from_unit(p.inputs[a], std::max(0.0, u[a] - res.quantile * su)));
        res.ci95_high.push_back(from_unit(p.inputs[a], std::min(1.0, u[a] + res.quantile * su)));
        res.at_bound.push_back(u[a] < edge || u[a] > 1.0 - edge);
    }

    if (o.leave_one_group_out) {
        std::vector<std::string> groups;
        for (const Target& t : p.targets)
            if (std::find(groups.begin(), groups.end(), t.group) == groups.end()) groups.push_back(t.group);
        const std::vector<double> full_sigma = solver.sigma_model();
        for (const std::string& g : groups) {
            LeaveOneOut l;
            l.group = g;
            std::vector<std::size_t> kept, out;
            for (std::size_t i = 0; i < n; ++i) (p.targets[i].group == g ? out : kept).push_back(i);
            if (kept.size() >= k) {
                solver.set_active(kept);
                solver.set_sigma_model(full_sigma);
                const std::vector<double> ul = Solver::u_of_z(solver.solve(z).z);
                l.refitted = true;
                l.values = from_unit(p.inputs, ul);
                const Evaluation& e = solver.evaluate_u(ul);
                for (std::size_t i : out) {
                    const double sm = e.std_errors.empty() ? 0.0 : e.std_errors[i];
                    l.predicted.push_back(residual_of(p.targets[i], e.values[i], sm));
                    l.predicted_chi2 += l.predicted.back().weighted * l.predicted.back().weighted;
                }
                for (std::size_t j = 0; j < k; ++j) {
                    l.shift.push_back(l.values[j] - res.values[j]);
                    l.shift_in_sigma.push_back(l.shift[j] / res.std_errors[j]);
                }
            }
            res.leave_one_out.push_back(std::move(l));
        }
    }
    res.model_calls = solver.model_calls();
    return res;
}

int quadratic_terms(int k) { return 1 + k + k * (k + 1) / 2; }

namespace {
// The regressors of the quadratic at u: 1, v_i, v_i v_j (i <= j), v = u - 1/2.
std::vector<double> quadratic_row(const std::vector<double>& u) {
    const std::size_t k = u.size();
    std::vector<double> row;
    row.reserve(static_cast<std::size_t>(quadratic_terms(static_cast<int>(k))));
    row.push_back(1.0);
    for (std::size_t i = 0; i < k; ++i) row.push_back(u[i] - 0.5);
    for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = i; j < k; ++j) row.push_back((u[i] - 0.5) * (u[j] - 0.5));
    return row;
}
}  // namespace

std::vector<double> QuadraticSurface::evaluate(const std::vector<double>& u) const {
    if (static_cast<int>(u.size()) != k) throw std::invalid_argument("QuadraticSurface: point of the wrong dimension");
    const std::vector<double> row = quadratic_row(u);
    std::vector<double> y;
    for (const auto& c : coefficients) {
        double s = 0.0;
        for (std::size_t t = 0; t < row.size(); ++t) s += c[t] * row[t];
        y.push_back(s);
    }
    return y;
}

QuadraticSurface fit_quadratic_surface(const std::vector<std::vector<double>>& u, const std::vector<std::vector<double>>& outputs) {
    if (u.empty() || outputs.size() != u.size()) throw std::invalid_argument("fit_quadratic_surface: points and outputs differ in count");
    const int k = static_cast<int>(u.front().size());
    const std::size_t terms = static_cast<std::size_t>(quadratic_terms(k)), n = u.size(), nq = outputs.front().size();
    if (n < terms)
        throw std::invalid_argument("fit_quadratic_surface: " + std::to_string(n) + " points for " + std::to_string(terms) + " terms");
    GslMatrix X(gsl_matrix_alloc(n, terms)), cov(gsl_matrix_alloc(terms, terms));
    GslVector y(gsl_vector_alloc(n)), c(gsl_vector_alloc(terms));
    for (std::size_t j = 0; j < n; ++j) {
        if (static_cast<int>(u[j].size()) != k || outputs[j].size() != nq)
            throw std::invalid_argument("fit_quadratic_surface: points differ in dimension or count of outputs");
        const std::vector<double> row = quadratic_row(u[j]);
        for (std::size_t t = 0; t < terms; ++t) gsl_matrix_set(X.get(), j, t, row[t]);
    }
    // Leverages h_jj = sum_t U_jt^2 over the singular values above rounding (X = U S V^T, thin SVD;
    // the same cut-off as gsl_multifit_linear's, epsilon times the largest).
    std::vector<double> leverage(n, 0.0);
    {
        GslMatrix U(gsl_matrix_alloc(n, terms)), V(gsl_matrix_alloc(terms, terms));
        GslVector S(gsl_vector_alloc(terms)), work(gsl_vector_alloc(terms));
        gsl_matrix_memcpy(U.get(), X.get());
        gsl_linalg_SV_decomp(U.get(), V.get(), S.get(), work.get());
        const double cut = std::numeric_limits<double>::epsilon() * gsl_vector_get(S.get(), 0);
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t t = 0; t < terms; ++t)
                if (gsl_vector_get(S.get(), t) > cut) leverage[j] += gsl_matrix_get(U.get(), j, t) * gsl_matrix_get(U.get(), j, t);
    }
    std::unique_ptr<gsl_multifit_linear_workspace, LinearFree> w(gsl_multifit_linear_alloc(n, terms));
    QuadraticSurface s;
    s.k = k;
    for (std::size_t q = 0; q < nq; ++q) {
        double mean = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            gsl_vector_set(y.get(), j, outputs[j][q]);
            mean += outputs[j][q] / n;
        }
        double ssr = 0.0, sst = 0.0;
        gsl_multifit_linear(X.get(), y.get(), c.get(), cov.get(), &ssr, w.get());  // SVD least squares
        for (std::size_t j = 0; j < n; ++j) sst += (outputs[j][q] - mean) * (outputs[j][q] - mean);
        std::vector<double> coef(terms);
        for (std::size_t t = 0; t < terms; ++t) coef[t] = gsl_vector_get(c.get(), t);
        double press = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            double fitted = 0.0;
            for (std::size_t t = 0; t < terms; ++t) fitted += gsl_matrix_get(X.get(), j, t) * coef[t];
            const double e = outputs[j][q] - fitted, one_minus_h = 1.0 - leverage[j];
            // A point that alone fixes a term predicts nothing when left out (h_jj = 1 to rounding).
            press += one_minus_h > 1e-10 ? (e / one_minus_h) * (e / one_minus_h) : inf;
        }
        s.loo_rms.push_back(std::sqrt(press / static_cast<double>(n)));
        s.coefficients.push_back(std::move(coef));
        s.rms_residual.push_back(n > terms ? std::sqrt(ssr / static_cast<double>(n - terms)) : 0.0);
        s.r_squared.push_back(sst > 0.0 ? 1.0 - ssr / sst : (ssr == 0.0 ? 1.0 : nan));
    }
    return s;
}

SurfaceFit fit_via_surface(const FitProblem& p, const SurfaceOptions& so, const FitOptions& o) {
    check_problem(p);
    const int k = static_cast<int>(p.inputs.size());
    const int n = so.points > 0 ? so.points : 3 * quadratic_terms(k);
    SurfaceFit sf;
    std::vector<std::vector<double>> design;
    for (auto& pt : sobol_design(k, n, so.skip)) design.push_back(std::move(pt));
    // GSL's Sobol' sequence starts at the centre: with skip = 0 it is there already.
    const std::vector<double> centre(k, 0.5);
    if (so.centre && std::find(design.begin(), design.end(), centre) == design.end()) design.insert(design.begin(), centre);
    EvaluationCache memo;
    std::vector<std::vector<double>> outputs;
    for (const auto& u : design) {
        const Evaluation& e = memo.evaluate(from_unit(p.inputs, u), p.model);
        if (e.values.size() != p.targets.size())
            throw std::runtime_error("fit: the model returned " + std::to_string(e.values.size()) + " outputs for " +
                                     std::to_string(p.targets.size()) + " targets");
        // A failed evaluation (a non-finite output) is left out of the surface.
        if (std::all_of(e.values.begin(), e.values.end(), [](double v) { return std::isfinite(v); })) {
            sf.design.push_back(u);
            outputs.push_back(e.values);
        }
    }
    sf.surface = fit_quadratic_surface(sf.design, outputs);
    FitProblem on_surface = p;
    on_surface.model = [surface = sf.surface, inputs = p.inputs](const std::vector<double>& x) {
        Evaluation e;
        e.values = surface.evaluate(to_unit(inputs, x));
        e.std_errors = surface.rms_residual;  // lack of fit and the model's noise at the design points
        return e;
    };
    sf.fit = fit_least_squares(on_surface, o);
    const Evaluation& e = memo.evaluate(sf.fit.values, p.model);
    if (e.values.size() == p.targets.size())
        for (std::size_t i = 0; i < p.targets.size(); ++i)
            sf.check.push_back(residual_of(p.targets[i], e.values[i], e.std_errors.empty() ? 0.0 : e.std_errors[i]));
    sf.model_calls = memo.model_calls();
    return sf;
}

}  // namespace tribo::numerics
