#include "io/progress.h"

#include <fmt/format.h>

#include <algorithm>

namespace tribo::io {

std::string progress_line(double fraction, double elapsed_s, const std::string& what) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int width = 24, filled = static_cast<int>(fraction * width + 0.5);
    const std::string eta = fraction > 0.0 ? fmt::format("{:.0f} s", elapsed_s * (1.0 - fraction) / fraction) : "?";
    return fmt::format("\r{:3.0f}% [{}{}] {}, wall {:.0f} s, ETA {}   ", 100.0 * fraction, std::string(filled, '#'),
                       std::string(width - filled, '.'), what, elapsed_s, eta);
}

}  // namespace tribo::io
