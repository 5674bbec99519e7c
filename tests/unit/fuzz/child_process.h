#pragma once
// Runs a program as a child process with a wall-clock limit: stdout and stderr go to files, the
// child gets its own process group, and on timeout the whole group is killed (SIGKILL), so that a
// hanging run neither blocks the test nor outlives it.
#include <string>
#include <vector>

namespace tribo::fuzz {

struct ChildResult {
    bool exited = false;     // normal exit; exit_code is valid
    int exit_code = -1;
    bool signaled = false;   // killed by a signal (a crash, or our SIGKILL on timeout)
    int signal = 0;
    bool timed_out = false;  // we killed it after the limit
    double seconds = 0.0;
    double term_sent_s = -1.0;  // when SIGTERM was sent (term_after_s), or -1
};

// argv[0] is the program's path. Throws std::runtime_error if the child cannot be started.
// With term_after_s >= 0 the child is sent SIGTERM (what a batch scheduler sends) that many
// seconds after its start.
ChildResult run_child(const std::vector<std::string>& argv, const std::string& stdout_path,
                      const std::string& stderr_path, double timeout_s, double term_after_s = -1.0);

}  // namespace tribo::fuzz
