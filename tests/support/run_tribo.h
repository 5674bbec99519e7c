#pragma once
// Runs the tribo program built beside the tests (TRIBO_EXECUTABLE) and captures what it printed,
// for the tests that check an exit code and the file, key and value of an error.
#include <csignal>
#include <string>
#include <vector>

namespace tribo::test {

struct TriboRun {
    int exit_code = -1;  // 128 + signal if killed by one
    std::string output;  // stdout and stderr together
};

// `args` split by the shell (quotes and redirections as typed).
TriboRun run_tribo(const std::string& args);

// `args` passed as they are (no shell); if signal_after_s >= 0, `sig` is sent that long after the
// start. The output goes through a file in scratch_dir.
TriboRun run_tribo(const std::vector<std::string>& args, const std::string& scratch_dir, double signal_after_s = -1.0,
                   int sig = SIGTERM);

// A tribo started in the background (output to `log`), for tests of overlapping runs and kills.
struct Started {
    int pid = -1;
    std::string log;
};
Started start_tribo(const std::vector<std::string>& args, const std::string& log);
// The same for any program: argv[0] is the program (mpirun, for one).
Started start_program(const std::vector<std::string>& argv, const std::string& log);
// Waits for it (sending `sig` first if non-zero) and returns its exit code and output.
TriboRun finish_tribo(const Started& s, int sig = 0);
// Waits up to `delay_s` for it to end by itself, then sends `sig` if it still runs, and waits.
TriboRun finish_tribo_after(const Started& s, double delay_s, int sig);

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace tribo::test
