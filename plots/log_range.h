#pragma once
// The range and ticks of a log axis. The range is the data's span padded by 5% of its decades on
// each side (at least a tenth of a decade), so that no point sits on the frame. With two or more
// powers of ten inside, gnuplot's decade ticks are labelled 10^k; with fewer, gnuplot would
// label at most one tick, so explicit ticks at 1, 2, 5 x 10^k are given (1..9 x 10^k when that
// still leaves fewer than three).
#include <vector>

namespace tribo::plots::detail {

struct LogRange {
    double lo = 0.0, hi = 0.0;
    std::vector<double> ticks;  // empty: decade ticks labelled 10^k
};

LogRange log_range(const std::vector<double>& positive_values);  // not empty, every value > 0

}  // namespace tribo::plots::detail
