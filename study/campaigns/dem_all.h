#pragma once
// `tribo dem --all`: every sample of Table 7 (cases/samples/*.toml) through the DEM in parallel,
// the bulk charge at the exit for the min/avg/max parameter sets beside the experiments of
// Tables 8-9, with both agreement criteria; and the no-baffle check of Table 8 (neutralised PTFE
// through the same tube without the baffle).
#include "input/unpublished.h"
#include "io/table.h"
#include "study/core/context.h"
#include "study/job/dem_job.h"

#include <array>
#include <string>
#include <vector>

namespace tribo::study {

struct SampleResult {
    std::string id;
    model::DemCase c;
    DemJobResult r;
    bool has_experiment = false;
    double experiment_C = 0.0, ci95_C = 0.0;
    std::string condition;  // baffle, no-baffle
};

struct AllOptions {
    std::string out;
    const input::InputOverlay* overlay = nullptr;  // declared input values for every sample (tribo fit's)
    bool near_field = true;                         // false: every run without Eq. 22's near field
    int jobs = 0;
    bool quiet = false;
    std::string command_line;
};

// The bulk charge at the exit of the min, avg and max parameter sets [C] (0 for a channel the run lacks).
std::array<double, 3> bulk_by_set(const DemJobResult& r);

// Refused (InputError naming both case files) before any run if two samples would share a result folder.
std::vector<SampleResult> run_all_samples(const std::string& cases_dir, const AllOptions& o, const std::atomic<bool>* stop);
io::Table comparison_table(const std::vector<SampleResult>& results);

// `tribo dem --all --out OUT`: every sample run into one staged folder with the comparison table
// (comparison.txt, comparison.csv) and run.toml; ChecksFailed when a run failed a physical check.
// near_field = false: every run without Eq. 22's near field (run.toml says which).
void write_all_samples(const Context& ctx, const std::string& out, int jobs, bool quiet, bool near_field = true);

// `tribo geometry --stl FILE`: the baffle (pitch [deg], thickness [mm], slices of step [deg]) and
// the tube (FILE with -tube before .stl) as ASCII STL in metres.
void write_geometry_stl(const std::string& stl, double pitch_deg, double thickness_mm, double step_deg, int segments = 1,
                        double segment_angle_deg = 0.0, double segment_gap_mm = 0.0);

}  // namespace tribo::study
