#pragma once
// One DEM run of a case into a result folder, as `tribo dem` does it; shared by `tribo sweep`.
#include "cases/dem_case.h"
#include "dem/records/run_summary.h"

#include <atomic>
#include <string>

namespace tribo::app {

struct DemJobOptions {
    std::string out;              // result folder; empty: write nothing (the run's figures only)
    bool quiet = false;
    long vtk_every = -1;          // <0: the case's value
    double dt_s = -1.0;           // <0: the case's value (0 there: the default rule)
    std::string command_line;
    const std::atomic<bool>* stop = nullptr;
    std::string progress_label;   // prefix of the progress line
};

struct DemJobResult {
    run::RunResult run;
    records::RunSummary summary;
    std::string dt_rule;
};

DemJobResult run_dem_job(const cases::DemCase& c, const DemJobOptions& o);

}  // namespace tribo::app
