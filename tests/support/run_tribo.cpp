#include "tests/support/run_tribo.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace tribo::test {

TriboRun run_tribo(const std::string& args) {
    const std::string cmd = std::string(TRIBO_EXECUTABLE) + " " + args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (pipe && std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    const int status = pipe ? ::pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

Started start_program(const std::vector<std::string>& argv, const std::string& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<std::string> copy = argv;
        std::vector<char*> args;
        for (std::string& a : copy) args.push_back(a.data());
        args.push_back(nullptr);
        ::execvp(args[0], args.data());
        ::_exit(127);
    }
    return {static_cast<int>(pid), log};
}

Started start_tribo(const std::vector<std::string>& args, const std::string& log) {
    std::vector<std::string> argv{TRIBO_EXECUTABLE};
    argv.insert(argv.end(), args.begin(), args.end());
    return start_program(argv, log);
}

namespace {
TriboRun ended(const Started& s, int status) {
    std::ifstream in(s.log, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str()};
}
}  // namespace

TriboRun finish_tribo_after(const Started& s, double delay_s, int sig) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(delay_s);
    int status = 0;
    while (std::chrono::steady_clock::now() < until)
        if (::waitpid(s.pid, &status, WNOHANG) == s.pid) return ended(s, status);
        else std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(s.pid, sig);
    ::waitpid(s.pid, &status, 0);
    return ended(s, status);
}

TriboRun finish_tribo(const Started& s, int sig) {
    if (sig != 0) ::kill(s.pid, sig);
    int status = 0;
    ::waitpid(s.pid, &status, 0);
    return ended(s, status);
}

TriboRun run_tribo(const std::vector<std::string>& args, const std::string& scratch_dir, double signal_after_s, int sig) {
    const Started s = start_tribo(args, scratch_dir + "/child-output.txt");
    if (signal_after_s >= 0.0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(signal_after_s));
        ::kill(s.pid, sig);
    }
    return finish_tribo(s);
}

}  // namespace tribo::test
