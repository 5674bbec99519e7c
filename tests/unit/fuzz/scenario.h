#pragma once
// The valid input sets the mutants start from, and one run of tribo on a set with one file
// replaced. Every run gets a fresh folder:
//   case.toml, materials.toml, species_params.csv, pair_params.csv   (paths relative to the case)
//   dem/{particles,contact_stats,dA_distribution,summary}.csv        (a tribo dem result folder)
//   out/ (written by the program), stdout.txt, stderr.txt
#include "child_process.h"
#include "mutant.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tribo::fuzz {

enum class Command {
    dem,      // tribo dem case.toml --out out: a tiny charged run (4 particles, at most 0.3 s simulated)
    reduced,  // tribo reduced case.toml --dem dem --out out: the shipped SSSS PTFE 1.59 mm statistics
};

struct RunOutcome {
    ChildResult child;
    std::filesystem::path dir;  // the run folder
    std::string out, err;       // the program's stdout and stderr
};

class Scenario {
public:
    // Base inputs from the source tree's cases/ (TRIBO_TEST_CASES_DIR), under a fresh temporary root.
    explicit Scenario(Command command);
    ~Scenario();
    Scenario(const Scenario&) = delete;
    Scenario& operator=(const Scenario&) = delete;

    const std::string& base(InputFile f) const { return base_.at(f); }
    static std::string relative_path(InputFile f);
    // Runs the program on the base set with `m` applied (nullptr: the base set unchanged); with
    // term_after_s >= 0, SIGTERM is sent that many seconds after the start (run_child).
    RunOutcome run(const Mutant* m, double timeout_s, double term_after_s = -1.0);

private:
    Command command_;
    std::filesystem::path root_;
    std::map<InputFile, std::string> base_;
    std::string base_summary_;  // dem/summary.csv (wall time of the DEM run), not mutated
    std::string base_dem_case_;  // dem/case.toml (the resolved case of the shipped run), not mutated
    int runs_ = 0;
};

}  // namespace tribo::fuzz
