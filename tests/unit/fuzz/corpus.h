#pragma once
// The fuzz corpus of each input family, from fixed seeds: the same mutants on every run.
#include "mutant.h"
#include "scenario.h"

#include <vector>

namespace tribo::fuzz {

struct Family {
    const char* name;
    Command command;
    std::vector<InputFile> files;
    unsigned long long seed;
};

// case files; the materials file; the charging parameter tables; the DEM statistics read by
// tribo reduced.
const std::vector<Family>& families();
std::vector<Mutant> corpus(const Family& family, const Scenario& scenario);

}  // namespace tribo::fuzz
