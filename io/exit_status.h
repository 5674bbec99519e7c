#pragma once
// Exit codes of tribo (README, "Exit codes"): 0 done; 1 a failure that is not the input's fault
// (a result that cannot be written); 2 bad input; 3 a run that finished and wrote its records but
// failed a physical check (escaped particles, energy residual, overlap bound); 4 a run (or a
// study's run) that wrote its records but is incomplete: clogged, stopped by its time limit, or
// with particles never fed or still inside (run::incomplete_reason), so its figures cover only
// the particles that left; 128 + signal when stopped by SIGINT, SIGTERM or SIGHUP
// (io/interrupt.h). When both 3 and 4 apply, 3.
#include <stdexcept>
#include <string>

namespace tribo::io {

inline constexpr int exit_checks_failed = 3;
inline constexpr int exit_run_incomplete = 4;

// Thrown after a run's records are written when its physical checks failed; main() prints it
// and exits with exit_checks_failed.
class ChecksFailed : public std::runtime_error {
public:
    explicit ChecksFailed(const std::string& what) : std::runtime_error(what) {}
};

// Thrown after the records are written when a run is incomplete (clogged, time limit, particles
// left inside or never fed); main() prints it and exits with exit_run_incomplete.
class RunIncomplete : public std::runtime_error {
public:
    explicit RunIncomplete(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tribo::io
