#pragma once
// Starting another program without a shell: the arguments go to execve as they are (posix_spawn),
// so that no path, file name or environment variable of ours is ever parsed as shell syntax.
#include <string>
#include <vector>

namespace tribo::io {

struct ChildFiles {
    std::string working_dir;  // the child's working directory; empty: ours
    std::string stdin_path;   // read as its standard input; empty: /dev/null
    std::string output_path;  // its standard output and standard error together; empty: /dev/null
};

// Runs argv[0] (a path, or a name looked up in PATH) with argv and waits for it. Returns its exit
// status, 128 + the signal that ended it, or 127 when it could not be started (not found, not
// executable, the working directory missing), as a shell would.
int run_child(const std::vector<std::string>& argv, const ChildFiles& files);

// The full path of an executable file `name` in the folders of PATH, or "" if none has it.
std::string find_in_path(const std::string& name);

}  // namespace tribo::io
