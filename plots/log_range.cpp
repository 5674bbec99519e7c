#include "plots/log_range.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace tribo::plots::detail {

namespace {
std::vector<double> ticks_inside(double lo, double hi, std::initializer_list<int> mantissas) {
    std::vector<double> t;
    for (int k = static_cast<int>(std::floor(std::log10(lo))); k <= static_cast<int>(std::ceil(std::log10(hi))); ++k)
        for (const int m : mantissas) {
            // m / 10^-k rather than m * 10^k: 10^n is exact for the n that occur, so the
            // division is correctly rounded and prints as m e k, without noise digits.
            const double v = k < 0 ? m / std::pow(10.0, -k) : m * std::pow(10.0, k);
            if (v >= lo && v <= hi) t.push_back(v);
        }
    return t;
}
}  // namespace

LogRange log_range(const std::vector<double>& values) {
    const auto [min, max] = std::minmax_element(values.begin(), values.end());
    const double a = std::log10(*min), b = std::log10(*max);
    const double pad = std::max(0.05 * (b - a), 0.1);  // decades
    LogRange r;
    r.lo = std::pow(10.0, a - pad);
    r.hi = std::pow(10.0, b + pad);
    if (ticks_inside(r.lo, r.hi, {1}).size() >= 2) return r;
    r.ticks = ticks_inside(r.lo, r.hi, {1, 2, 5});
    if (r.ticks.size() < 3) r.ticks = ticks_inside(r.lo, r.hi, {1, 2, 3, 4, 5, 6, 7, 8, 9});
    return r;
}

}  // namespace tribo::plots::detail
