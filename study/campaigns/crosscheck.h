#pragma once
// The cross-check of our whole DEM by LIGGGHTS: the same case in three series
// over seeds (ours on the exact helicoid, LIGGGHTS on its baffle mesh, ours on the same mesh),
// until every quantity's 95% CI half-width is under the target fraction of its mean (or the seed
// limit), then per quantity the means and three differences with their combined half-widths
// sqrt(h_a^2 + h_b^2): the engines as used (LIGGGHTS - ours), the engines alone on one surface
// (LIGGGHTS - ours on the mesh) and the mesh alone (ours on the mesh - ours). A wall contact that
// slides over the facets books their bumps (up to about 8 um at 3 deg against sub-micrometre
// sliding overlaps), so the mesh moves the PW area by itself. The five quantities per case: the particle-wall and
// particle-particle area rates, the residence time, the hold-up (means over a run's particles or
// samples) and the avg-set bulk charge; each seed gives one value of each, so the CIs are over
// seeds (Student t), never over the correlated particles of one run.
// Under `mpiexec -n N` the seeds are shared out over the ranks (each runs its own on one core);
// rank 0 writes. Both engines run without the near field (the LIGGGHTS engine has none).
#include "io/table.h"
#include "study/core/context.h"

#include <atomic>
#include <string>
#include <vector>

namespace tribo::study {

struct CrosscheckSettings {
    std::vector<std::string> cases;   // case files (default: ssss-ptfe-1.59 and msss-ptfe-pvc)
    int min_seeds = 4;                // per case and engine before the CIs are looked at
    int max_seeds = 40;
    double target_fraction = 0.05;    // CI half-width over |mean|
    double mesh_step_deg = 3.0;       // the baffle mesh of LIGGGHTS and tribo-mesh (charger.baffle_mesh_step_deg)
    // Also each case without its baffle (no mesh anywhere), with the inlet's lateral spread at the
    // middle of its declared range (the bare-tube report value): a charger both engines hold exactly.
    bool bare_tube = false;
    std::string out;
    std::string command_line;
    bool quiet = false;
};

// One series' mean of a quantity over seeds, its 95% CI half-width (Student t) and its seeds.
struct SeriesMean {
    double mean = 0.0, half = 0.0;
    int n = 0;
};

// b - a with the combined half-width sqrt(h_a^2 + h_b^2); they agree when |b - a| is within it.
struct Difference {
    double value = 0.0, half = 0.0;
    bool agree() const;
};
Difference difference(const SeriesMean& a, const SeriesMean& b);

// One quantity of one case in the three series: ours on the exact helicoid, LIGGGHTS on its
// baffle mesh, ours on that same mesh.
struct CrosscheckRow {
    std::string case_name, quantity, unit;
    bool baffle = true;  // false: the bare tube (no mesh: tribo_mesh is tribo)
    SeriesMean tribo, liggghts, tribo_mesh;
    bool comparable() const;  // false when no series has any (PP contacts in the bare tube)
    Difference engines() const { return difference(tribo, liggghts); }               // the headline
    Difference same_surface() const { return difference(tribo_mesh, liggghts); }     // engine alone
    Difference mesh_effect() const { return difference(tribo, tribo_mesh); }         // mesh alone
};

// The counts a cross-check is judged by (its acceptance: at least 9 of 10 agree, every half-width
// under the target), over the comparable rows of the cases with (or without) a baffle: agreeing
// quantities for the headline and on the same surface, and quantities whose every series is
// under the target fraction.
struct CrosscheckCounts {
    int quantities = 0, agree = 0, agree_same_surface = 0, narrow = 0, min_seeds = 0;
};
CrosscheckCounts count(const std::vector<CrosscheckRow>& rows, double target_fraction, bool baffle);
// The counts as one line, e.g. "with the baffle: ... 6 of 10 ...".
std::string counts_line(const CrosscheckCounts& n, bool baffle, double mesh_step_deg, double target_fraction);

// The table (text) and the CSV of the rows, one layout for the command and the report.
io::TextTable crosscheck_table(const std::vector<CrosscheckRow>& rows);
std::string crosscheck_csv(const std::vector<CrosscheckRow>& rows);
// The rows back from crosscheck_csv's file (the report reads the shipped one).
std::vector<CrosscheckRow> read_crosscheck_csv(const std::string& path);

// Runs the cross-check and writes OUT/crosscheck.{csv,txt}, OUT/runs.csv and OUT/run.toml
// (rank 0); the runs so far are cached in OUT.cache/runs.csv after every round, and a restart with
// the same OUT resumes from them. Returns the rows (rank 0; empty on the other ranks).
std::vector<CrosscheckRow> write_crosscheck(const Context& ctx, const CrosscheckSettings& s, const std::atomic<bool>* stop);

}  // namespace tribo::study
