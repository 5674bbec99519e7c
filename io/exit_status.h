#pragma once
// Exit codes of tribo (README, "Exit codes"): 0 done; 1 a failure that is not the input's fault
// (a result that cannot be written); 2 bad input; 3 a run that finished and wrote its records but
// failed a physical check (escaped particles, energy residual, overlap bound); 128 + signal when
// stopped by SIGINT, SIGTERM or SIGHUP (app/interrupt.h).
#include <stdexcept>
#include <string>

namespace tribo::io {

inline constexpr int exit_checks_failed = 3;

// Thrown after a run's records are written when its physical checks failed; main() prints it
// and exits with exit_checks_failed.
class ChecksFailed : public std::runtime_error {
public:
    explicit ChecksFailed(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tribo::io
