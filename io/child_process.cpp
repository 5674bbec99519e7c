#include "io/child_process.h"

#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

extern char** environ;

namespace tribo::io {

namespace {
// posix_spawn's attributes and file actions, released on every path out.
struct SpawnSetup {
    posix_spawn_file_actions_t actions{};
    SpawnSetup() { posix_spawn_file_actions_init(&actions); }
    ~SpawnSetup() { posix_spawn_file_actions_destroy(&actions); }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;
};
}  // namespace

int run_child(const std::vector<std::string>& argv, const ChildFiles& files) {
    if (argv.empty()) return 127;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    SpawnSetup s;
    const std::string in = files.stdin_path.empty() ? "/dev/null" : files.stdin_path;
    const std::string out = files.output_path.empty() ? "/dev/null" : files.output_path;
    // The redirections are opened before the change of folder: relative paths are ours.
    posix_spawn_file_actions_addopen(&s.actions, STDIN_FILENO, in.c_str(), O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&s.actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&s.actions, STDOUT_FILENO, STDERR_FILENO);
    if (!files.working_dir.empty()) posix_spawn_file_actions_addchdir_np(&s.actions, files.working_dir.c_str());
    pid_t pid = -1;
    const bool has_slash = argv[0].find('/') != std::string::npos;
    const int rc = has_slash ? posix_spawn(&pid, args[0], &s.actions, nullptr, args.data(), environ)
                             : posix_spawnp(&pid, args[0], &s.actions, nullptr, args.data(), environ);
    if (rc != 0) return 127;
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return 127;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return 127;
}

std::string find_in_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string full = (dir.empty() ? std::string(".") : dir) + "/" + name;
        struct stat st {};
        if (::stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(full.c_str(), X_OK) == 0) return full;
    }
    return "";
}

}  // namespace tribo::io
