#pragma once
// An input screened or fitted by the numerics of `tribo sensitivity` and `tribo fit`: its name and
// declared range, and whether the range is explored on a log scale. The numerics work in the unit
// hypercube u in [0, 1]^k; these map u to the input's own units and back:
//   linear: x = low + u (high - low)             log: x = low (high / low)^u   (low > 0)
// so one unit step is the whole declared range (a factor high/low on a log scale).
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace tribo::numerics {

struct InputRange {
    std::string name;
    double low = 0.0, high = 1.0;
    bool log_scale = false;
};

// Throws std::invalid_argument unless low < high are finite (and low > 0 on a log scale).
inline void check_range(const InputRange& r) {
    if (!(std::isfinite(r.low) && std::isfinite(r.high) && r.low < r.high))
        throw std::invalid_argument("input '" + r.name + "': needs finite low < high");
    if (r.log_scale && !(r.low > 0.0)) throw std::invalid_argument("input '" + r.name + "': a log scale needs low > 0");
}

// The value at unit coordinate u (u outside [0, 1] extrapolates).
inline double from_unit(const InputRange& r, double u) {
    if (r.log_scale) return r.low * std::pow(r.high / r.low, u);
    return r.low + u * (r.high - r.low);
}

// The unit coordinate of x.
inline double to_unit(const InputRange& r, double x) {
    if (r.log_scale) return std::log(x / r.low) / std::log(r.high / r.low);
    return (x - r.low) / (r.high - r.low);
}

// dx/du at u: the factor between a derivative per unit step and one per unit of the input.
inline double unit_scale(const InputRange& r, double u) {
    if (r.log_scale) return from_unit(r, u) * std::log(r.high / r.low);
    return r.high - r.low;
}

// A point of the unit cube in the inputs' units (sizes must agree).
inline std::vector<double> from_unit(const std::vector<InputRange>& ranges, const std::vector<double>& u) {
    if (ranges.size() != u.size()) throw std::invalid_argument("from_unit: point and ranges differ in size");
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) x[i] = from_unit(ranges[i], u[i]);
    return x;
}

inline std::vector<double> to_unit(const std::vector<InputRange>& ranges, const std::vector<double>& x) {
    if (ranges.size() != x.size()) throw std::invalid_argument("to_unit: point and ranges differ in size");
    std::vector<double> u(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) u[i] = to_unit(ranges[i], x[i]);
    return u;
}

}  // namespace tribo::numerics
