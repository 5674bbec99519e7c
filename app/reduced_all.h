#pragma once
// `tribo reduced --all --dem DIR`: the population balance for every sample beside the DEM
// (DIR: the folder written by `tribo dem --all`), the linear-combination predictor of Section 5.2
// for every mixture (and the five-part mixture) from the DEM's SSSS results, beside Table 9.
#include "app/output.h"

#include <string>
#include <vector>

namespace tribo::app {

struct ReducedAllResult {
    Table surrogate;      // population balance against the DEM and the experiment
    Table predictor;      // linear combination against the experiment
    double surrogate_wall_s = 0.0;   // all samples, three sets, one replicate each, one thread
    double dem_wall_s = 0.0;         // the DEM runs' recorded wall times for the same samples
    int samples = 0;
};

ReducedAllResult reduced_all(const std::string& cases_dir, const std::string& dem_dir, int replicates, long seed);

}  // namespace tribo::app
