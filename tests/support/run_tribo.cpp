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

Started start_tribo(const std::vector<std::string>& args, const std::string& log) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<char*> argv;
        std::string exe = TRIBO_EXECUTABLE;
        argv.push_back(exe.data());
        std::vector<std::string> copy = args;
        for (std::string& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    return {static_cast<int>(pid), log};
}

TriboRun finish_tribo(const Started& s, int sig) {
    if (sig != 0) ::kill(s.pid, sig);
    int status = 0;
    ::waitpid(s.pid, &status, 0);
    std::ifstream in(s.log, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str()};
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
