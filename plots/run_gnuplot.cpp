#include "plots/run_gnuplot.h"

#include "plots/text.h"
#include "plots/validate.h"

#include <fmt/format.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace tribo::plots::detail {

namespace {

std::string read_all(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
    std::size_t b = 0;
    while (b < s.size() && (s[b] == '\n' || s[b] == ' ')) ++b;
    return s.substr(b);
}

// Starts `program -d` without a shell (the program and the paths go to execve as they are),
// its standard input read from `commands`, its standard output and error written to `err`.
// Returns its exit status, 128 + signal, or 127 if it could not be started (as a shell would).
int spawn_gnuplot(const std::string& program, const std::filesystem::path& commands, const std::filesystem::path& err) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, commands.c_str(), O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::string prog = program, flag = "-d";
    char* argv[] = {prog.data(), flag.data(), nullptr};
    pid_t pid = -1;
    const int rc = program.find('/') != std::string::npos ? posix_spawn(&pid, argv[0], &actions, nullptr, argv, environ)
                                                          : posix_spawnp(&pid, argv[0], &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return 127;
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return 127;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

}  // namespace

void run_gnuplot(const GnuplotRun& run) {
    {
        // The commands go through a file, not a pipe: a gnuplot that is missing or stops early
        // can never leave our writes facing a closed pipe (SIGPIPE).
        std::ofstream gp(run.commands, std::ios::binary | std::ios::trunc);
        gp << "png_file = " << gnuplot_string(run.png.string()) << "\n";
        gp << "svg_file = " << gnuplot_string(run.svg.string()) << "\n";
        gp << "load " << gnuplot_string(run.script.string()) << "\n";
        gp << "exit" << std::endl;
        if (!gp) throw std::runtime_error(fmt::format("cannot write gnuplot's commands to {}", run.commands.string()));
    }
    const int status = spawn_gnuplot(run.program, run.commands, run.err);
    std::string err = trimmed(read_all(run.err));
    if (err.size() > 2000) err = err.substr(0, 2000) + " ...";  // the first error is what matters
    if (status == 127) throw std::runtime_error(fmt::format("gnuplot program '{}' not found ({})", run.program, err));
    if (status != 0)
        throw std::runtime_error(fmt::format("gnuplot ('{}') failed with exit status {}: {}", run.program, status,
                                             err.empty() ? "(no message)" : err));
    if (!is_png(run.png)) throw std::runtime_error(fmt::format("gnuplot did not write a complete PNG {}", run.png.string()));
    if (!is_svg(run.svg)) throw std::runtime_error(fmt::format("gnuplot did not write a complete SVG {}", run.svg.string()));
}

}  // namespace tribo::plots::detail
