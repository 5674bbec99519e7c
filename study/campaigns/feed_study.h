#pragma once
// `tribo feed CASE --dem DIR...`: bulk charge versus feed rate for one sample from DEM runs of it
// at several feed rates (reduced/feed_rate.h): the runs, the fitted rates versus hold-up, and the
// population balance's prediction over a range of feed rates, with the two the paper discusses
// (46 and 107 particles/s for 0.794 mm PTFE) beside the experiment.
#include "input/dem_case.h"
#include "io/table.h"
#include "reduced/feed_rate.h"
#include "reduced/sample_prediction.h"

#include <string>
#include <vector>

namespace tribo::study {

struct FeedStudyOptions {
    std::string cases_dir;
    input::MaterialsDefault materials;        // of a case without a materials = line (input/dem_case.h)
    std::vector<std::string> dem_dirs;
    std::vector<double> feeds_per_s;          // prediction points (the runs' feeds and 46, 107 are added)
    int replicates = 8;
    long seed = 1;
};

struct FeedPoint {
    double feed_per_s = 0.0, holdup = 0.0;
    std::vector<double> mean_C, se_C;         // per set (min, avg, max)
};

struct FeedStudyResult {
    std::vector<reduced::FeedRun> runs;
    reduced::FeedModel model;
    std::vector<FeedPoint> points;
    io::Table runs_table, fit_table, prediction_table;
    double experiment_C = 0.0, experiment_ci95_C = 0.0, measured_feed_per_s = 0.0;
    bool has_experiment = false;
};

FeedStudyResult feed_study(const std::string& case_file, const FeedStudyOptions& o);

}  // namespace tribo::study
