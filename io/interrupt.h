#pragma once
// Stopping a long run cleanly: SIGINT (Ctrl-C), SIGTERM (batch schedulers, `timeout`) and SIGHUP
// (a closed terminal) ask the run to stop after the current step; what was computed is then kept
// only under a name that says so (FOLDER.interrupted), and tribo exits 128 + the signal's number
// (130, 143, 129). A second signal ends the program at once; its staging folder is removed by the
// next run writing to the same name. SIGXFSZ is ignored, so that a file-size limit makes the
// write fail with an error instead of killing the program half-way.
// The flags are the one process-wide state tribo has, because a signal handler can reach nothing else.
#include <atomic>
#include <stdexcept>
#include <string>

namespace tribo::io {

// Installs the handlers (once; later calls return the same flag) and returns the stop flag.
const std::atomic<bool>& install_interrupt_handler();

// The signal that set the stop flag, or 0.
int interrupting_signal();

// Thrown where an interrupted command stops; main() turns it into exit code 128 + signal.
class Interrupted : public std::runtime_error {
public:
    explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

// Throws Interrupted with `what` if a signal asked to stop.
void throw_if_interrupted(const std::string& what);

}  // namespace tribo::io
