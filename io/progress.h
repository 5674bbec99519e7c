#pragma once
// A one-line progress bar with an ETA on stderr.
#include <string>

namespace tribo::io {
// fraction in [0, 1]; elapsed wall seconds; `what` describes the state ("135/300 out").
std::string progress_line(double fraction, double elapsed_s, const std::string& what);
}
