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
};

// argv[0] is the program's path. Throws std::runtime_error if the child cannot be started.
ChildResult run_child(const std::vector<std::string>& argv, const std::string& stdout_path,
                      const std::string& stderr_path, double timeout_s);

}  // namespace tribo::fuzz
