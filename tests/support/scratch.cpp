#include "tests/support/scratch.h"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace tribo::test {

fs::path scratch_dir(const std::string& prefix) {
    const fs::path d = fs::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::invalid_argument("replaced: '" + from + "' is not in the text");
    return text.replace(at, from.size(), to);
}

}  // namespace tribo::test
