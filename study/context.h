#pragma once
// What every subcommand needs: where the data files are, and the command line for provenance.
#include "io/output.h"

#include <string>

namespace tribo::study {

struct Context {
    std::string cases_dir;       // folder with materials.toml and paper/ (--cases, TRIBO_CASES, or the source tree)
    std::string materials_file;  // --materials, default cases_dir/materials.toml
    std::string command_line;    // as typed, for provenance files
    bool overwrite = false;      // --overwrite: a complete earlier result at --out may be replaced
    std::string materials_path() const { return materials_file.empty() ? cases_dir + "/materials.toml" : materials_file; }
    std::string paper_data(const std::string& file) const { return cases_dir + "/paper/" + file; }
};

std::string program_version();

// --overwrite of the command line.
inline io::Replace replace_policy(const Context& ctx) {
    return ctx.overwrite ? io::Replace::overwrite : io::Replace::refuse_complete;
}

}  // namespace tribo::study
