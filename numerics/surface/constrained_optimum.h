#pragma once
// The best point of a box under inequality constraints: maximise f(x) subject to g_i(x) <= 0,
// lower <= x <= upper, with some coordinates held at given values (the caller enumerates its
// integer and choice variables and calls this once per combination).
//
// NLopt's COBYLA (Powell, in Advances in Optimization and Numerical Analysis, Kluwer 1994,
// 51-67: linear approximations of f and g on a simplex within a trust region; derivative-free,
// with inequality constraints of its own, so a response surface's f and g need no gradients)
// from several starts: `starts` Sobol' points of the free coordinates' box (numerics/
// sobol_design.h, skipping `seed` points) after the caller's own starts. Deterministic: the same
// problem and options give the same point bit for bit.
//
// Every evaluated point is judged, not only each run's end point: the result is the best
// feasible point seen (every g_i <= feasibility_tolerance), so a start that ends infeasible
// cannot displace a feasible one. When no point was feasible, the result is the point of the
// smallest largest violation, with feasible = false.
#include <Eigen/Core>

#include <functional>
#include <vector>

namespace tribo::numerics {

using PointFunction = std::function<double(const Eigen::VectorXd&)>;

struct FixedCoordinate {
    int index = 0;
    double value = 0.0;
};

struct ConstrainedProblem {
    int dimension = 0;
    PointFunction objective;                // maximised
    std::vector<PointFunction> constraints;  // feasible where each is <= 0
    Eigen::VectorXd lower, upper;           // empty: the unit cube
    std::vector<FixedCoordinate> fixed;     // held at their values (inside the box)
};

struct ConstrainedOptions {
    int starts = 16;
    int seed = 0;
    std::vector<Eigen::VectorXd> start_points;  // tried first (full points; fixed coordinates are overwritten)
    int max_evaluations = 4000;                 // per start
    double x_tolerance = 1e-10;                 // absolute, per coordinate (COBYLA's final trust radius)
    double feasibility_tolerance = 1e-9;        // in the constraints' unit
};

struct ConstrainedOptimum {
    Eigen::VectorXd x;
    double value = 0.0;          // f(x)
    bool feasible = false;       // some evaluated point satisfied every constraint
    double max_violation = 0.0;  // max_i g_i(x), <= the tolerance when feasible; -inf without constraints
    int evaluations = 0;         // of f, over all starts
};

// Throws std::invalid_argument for an ill-posed problem (no objective, bounds of the wrong size
// or crossed, a fixed coordinate out of range or outside its bounds) and rethrows what f or g throws.
ConstrainedOptimum maximise_constrained(const ConstrainedProblem& problem, const ConstrainedOptions& options = {});

}  // namespace tribo::numerics
