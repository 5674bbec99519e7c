#include "numerics/cvode_solver.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace tribo::numerics {

namespace {
bool all_finite(const double* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}
}  // namespace

void CvodeSolver::error_handler(int code, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<CvodeSolver*>(user);
    const std::string text = std::string(module) + " " + function + ": " + msg;
    if (code == CV_WARNING) self->warnings_.push_back(text);
    else self->last_error_ = text;
}

void CvodeSolver::check(int flag, const char* what) {
    if (flag >= 0) return;
    char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by CVODE
    std::string text = std::string("CVODE: ") + what + " failed (" + name + ")";
    std::free(name);
    if (!last_error_.empty()) text += ": " + last_error_;
    throw CvodeFailure(flag, text);
}

CvodeSolver::CvodeSolver(int n, Rhs rhs, Roots roots, std::vector<int> root_directions, double rtol,
                         const std::vector<double>& atol)
    : n_(n), nroots_(static_cast<int>(root_directions.size())), rhs_(std::move(rhs)), roots_(std::move(roots)),
      directions_(std::move(root_directions)), rtol_(rtol), atol_(atol) {
    if (static_cast<int>(atol_.size()) != n_) throw std::invalid_argument("CvodeSolver: one atol per component");
    y_ = N_VNew_Serial(n_, context_);
    atol_vec_ = N_VNew_Serial(n_, context_);
    for (int i = 0; i < n_; ++i) NV_Ith_S(atol_vec_, i) = atol_[i];
    mem_ = CVodeCreate(CV_ADAMS, context_);
    if (!y_ || !atol_vec_ || !mem_) throw std::runtime_error("CVODE: allocation failed");
    check(CVodeSetErrHandlerFn(mem_, error_handler, this), "CVodeSetErrHandlerFn");
}

CvodeSolver::~CvodeSolver() {
    if (mem_) CVodeFree(&mem_);
    if (solver_) SUNLinSolFree(solver_);
    if (matrix_) SUNMatDestroy(matrix_);
    if (atol_vec_) N_VDestroy(atol_vec_);
    if (y_) N_VDestroy(y_);
}

int CvodeSolver::rhs_callback(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeSolver*>(user);
    self->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    // A non-finite derivative is recoverable for CVODE (it retries with a smaller step) and
    // becomes a CvodeFailure if it persists.
    return all_finite(N_VGetArrayPointer(ydot), self->n_) ? 0 : 1;
}

int CvodeSolver::root_callback(double t, N_Vector y, double* g, void* user) {
    auto* self = static_cast<CvodeSolver*>(user);
    self->roots_(t, N_VGetArrayPointer(y), g);
    return all_finite(g, self->nroots_) ? 0 : -1;  // a non-finite root function is unrecoverable
}

void CvodeSolver::start(double t0, const std::vector<double>& y0) {
    for (int i = 0; i < n_; ++i) NV_Ith_S(y_, i) = y0[i];
    if (!initialised_) {
        check(CVodeInit(mem_, rhs_callback, t0, y_), "CVodeInit");
        check(CVodeSVtolerances(mem_, rtol_, atol_vec_), "CVodeSVtolerances");
        check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
        matrix_ = SUNDenseMatrix(n_, n_, context_);
        solver_ = SUNLinSol_Dense(y_, matrix_, context_);
        check(CVodeSetLinearSolver(mem_, solver_, matrix_), "CVodeSetLinearSolver");
        check(CVodeSetMaxNumSteps(mem_, 1000000), "CVodeSetMaxNumSteps");
        if (nroots_ > 0) {
            check(CVodeRootInit(mem_, nroots_, root_callback), "CVodeRootInit");
            check(CVodeSetRootDirection(mem_, directions_.data()), "CVodeSetRootDirection");
        }
        initialised_ = true;
    } else {
        check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
    }
}

void CvodeSolver::set_max_step(double h) { check(CVodeSetMaxStep(mem_, h), "CVodeSetMaxStep"); }

CvodeSolver::Step CvodeSolver::step(double t_out, std::vector<double>& y) {
    double t = 0.0;
    const int flag = CVode(mem_, t_out, y_, &t, CV_ONE_STEP);
    check(flag, "CVode");
    Step s{t, flag == CV_ROOT_RETURN, std::vector<int>(nroots_, 0)};
    if (s.root) check(CVodeGetRootInfo(mem_, s.roots_found.data()), "CVodeGetRootInfo");
    y.assign(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_);
    return s;
}

void CvodeSolver::advance_to(double t_out, std::vector<double>& y) {
    check(CVodeSetStopTime(mem_, t_out), "CVodeSetStopTime");
    double t = 0.0;
    check(CVode(mem_, t_out, y_, &t, CV_NORMAL), "CVode");
    y.assign(N_VGetArrayPointer(y_), N_VGetArrayPointer(y_) + n_);
}

long CvodeSolver::steps_taken() const {
    long n = 0;
    CVodeGetNumSteps(mem_, &n);
    return n;
}

}  // namespace tribo::numerics
