#pragma once
// What every subcommand needs: where the data files are, and the command line for provenance.
#include "input/dem_case.h"
#include "io/result_folder.h"

#include <string>

namespace tribo::study {

struct Context {
    std::string cases_dir;       // folder with materials.toml and paper/ (--cases, TRIBO_CASES, or the source tree)
    std::string materials_file;  // --materials, default cases_dir/materials.toml
    bool cases_dir_given = false;  // --cases or TRIBO_CASES (else the source tree's)
    std::string command_line;    // as typed, for provenance files
    bool overwrite = false;      // --overwrite: a complete earlier result at --out may be replaced
    std::string materials_path() const { return materials_file.empty() ? cases_dir + "/materials.toml" : materials_file; }
    std::string paper_data(const std::string& file) const { return cases_dir + "/paper/" + file; }
    // The materials file of a case without a `materials =` line (input/dem_case.h).
    input::MaterialsDefault materials_default() const {
        return {materials_path(), !materials_file.empty() || cases_dir_given, materials_file.empty() ? "" : "--materials"};
    }
};

std::string program_version();

// --overwrite of the command line.
inline io::Replace replace_policy(const Context& ctx) {
    return ctx.overwrite ? io::Replace::overwrite : io::Replace::refuse_complete;
}

}  // namespace tribo::study
