#pragma once
// A small RAII wrapper over SUNDIALS 6.4 CVODE (Adams-Moulton, dense Newton) with root finding,
// for the single-contact models of verify/. The context is declared first, so it is destroyed last.
#include <sundials/sundials_context.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

struct _generic_N_Vector;
struct _generic_SUNMatrix;
struct _generic_SUNLinearSolver;

namespace tribo::numerics {

// CVODE could not integrate the model (flag < 0): carries CVODE's own message, so that callers
// can name the inputs that led to it.
class CvodeFailure : public std::runtime_error {
public:
    CvodeFailure(int flag, const std::string& what) : std::runtime_error(what), flag_(flag) {}
    int flag() const { return flag_; }

private:
    int flag_;
};

// CVODE's messages never go to the terminal: the solver installs its own error handler
// (CVodeSetErrHandlerFn), turns errors into CvodeFailure and keeps warnings in warnings().
class CvodeSolver {
public:
    using Rhs = std::function<void(double t, const double* y, double* ydot)>;
    using Roots = std::function<void(double t, const double* y, double* g)>;

    // n equations, relative tolerance, absolute tolerance per component; nroots root functions
    // with directions (+1 rising only, -1 falling only, 0 both).
    CvodeSolver(int n, Rhs rhs, Roots roots, std::vector<int> root_directions, double rtol,
                const std::vector<double>& atol);
    ~CvodeSolver();
    CvodeSolver(const CvodeSolver&) = delete;
    CvodeSolver& operator=(const CvodeSolver&) = delete;

    // (Re)starts the integration at (t0, y0): the first call initialises, later ones re-initialise
    // after a discontinuity of the right-hand side (a stick/slip transition).
    void start(double t0, const std::vector<double>& y0);
    void set_max_step(double h);

    struct Step {
        double t;
        bool root;                  // the step ended on a root
        std::vector<int> roots_found;  // per root function: +1 rising, -1 falling, 0 none
    };
    // One internal step towards t_out (CV_ONE_STEP); y receives the state at the returned time.
    Step step(double t_out, std::vector<double>& y);

    // Integrates to exactly t_out (CV_NORMAL with a stop time); for models without roots.
    void advance_to(double t_out, std::vector<double>& y);

    long steps_taken() const;
    // CVODE's warnings so far (e.g. a root function that stays zero), in order.
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    sundials::Context context_;
    int n_;
    int nroots_;
    Rhs rhs_;
    Roots roots_;
    std::vector<int> directions_;
    double rtol_;
    std::vector<double> atol_;
    void* mem_ = nullptr;
    _generic_N_Vector* y_ = nullptr;
    _generic_N_Vector* atol_vec_ = nullptr;
    _generic_SUNMatrix* matrix_ = nullptr;
    _generic_SUNLinearSolver* solver_ = nullptr;
    bool initialised_ = false;
    std::string last_error_;
    std::vector<std::string> warnings_;

    void check(int flag, const char* what);
    static void error_handler(int code, const char* module, const char* function, char* msg, void* user);

    static int rhs_callback(double t, _generic_N_Vector* y, _generic_N_Vector* ydot, void* user);
    static int root_callback(double t, _generic_N_Vector* y, double* g, void* user);
};

}  // namespace tribo::numerics
