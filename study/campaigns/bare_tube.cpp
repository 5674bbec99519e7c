#include "study/campaigns/bare_tube.h"

#include "input/unpublished.h"
#include "model/input_error.h"
#include "study/core/agreement.h"
#include "study/core/parallel.h"
#include "study/core/samples.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <iostream>

namespace tribo::study {

using namespace tribo::io;  // tables

namespace {
constexpr const char* kInput = "inlet_lateral_speed";
}  // namespace

std::vector<BareTubeRun> run_bare_tube(const std::vector<SampleResult>& samples, const std::string& out, int jobs, bool quiet,
                                       const std::atomic<bool>* stop) {
    std::vector<BareTubeRun> runs;
    for (const SampleResult& s : samples) {
        if (s.condition != "no-baffle") continue;
        const model::DeclaredInputs decl = input::load_declared_inputs(s.c.unpublished_path);
        const model::DeclaredInput* d = input::find_input(decl, kInput);
        if (!d) throw InputError(s.c.unpublished_path, "input", kInput, "the bare-tube study needs this declared input");
        const std::array<std::pair<double, const char*>, 3> at{
            {{d->low, "low end"}, {0.5 * (d->low + d->high), "report value (middle)"}, {d->high, "high end"}}};
        for (const auto& [v, role] : at) {
            BareTubeRun b{s, v, role};
            input::set_input(b.s.c, decl, kInput, v, "the bare-tube study (its declared range)");
            runs.push_back(b);
        }
    }
    parallel_for(
        runs.size(), jobs,
        [&](std::size_t k) {
            DemJobOptions jo;
            jo.quiet = true;
            jo.stop = stop;
            if (!out.empty())
                jo.out = fmt::format("{}/{}-lateral-{:.0f}mm_s", out, sample_folder_name(runs[k].s.id, runs[k].s.condition),
                                     1e3 * runs[k].lateral_speed);
            runs[k].s.r = run_dem_job(runs[k].s.c, jo);
        },
        stop,
        [&](std::size_t done, std::size_t n) {
            if (!quiet) std::cerr << fmt::format("\r  bare tube: {}/{} runs (inlet spread at its range's ends and middle)   ", done, n)
                                  << std::flush;
        });
    if (!quiet) std::cerr << "\n";
    return runs;
}

Table bare_tube_table(const std::vector<BareTubeRun>& runs) {
    Table t;
    t.title = "The bare tube (Table 8, neutralised PTFE, no baffle) with the inlet's lateral spread across its declared range";
    t.text.header = {"sample", "inlet lateral sd [m/s]", "role", "DEM min [C]", "DEM avg [C]", "DEM max [C]", "experiment [C]",
                     "+- 95% CI [C]", "avg inside", "PW area rate [m^2/s]"};
    t.csv.columns = {"sample", "inlet_lateral_speed_m_s", "role", "dem_min_C", "dem_avg_C", "dem_max_C", "experiment_C",
                     "experiment_ci95_C", "experiment_avg_inside_range", "pw_area_rate_m2_s"};
    AgreementCount at_report;
    for (const BareTubeRun& b : runs) {
        const auto q = bulk_by_set(b.s.r);
        const Agreement g = agreement(b.s.experiment_C, b.s.ci95_C, std::min(q[0], q[2]), std::max(q[0], q[2]));
        const bool report = b.role.rfind("report", 0) == 0;
        if (report && b.s.has_experiment) at_report.add(g);
        const double pw = b.s.r.summary.pw_area_rate_m2_s.mean;
        const std::string in = b.s.has_experiment ? (g.inside ? "yes" : "no") : "-";
        t.text.rows.push_back({b.s.id, fmt::format("{:.3f}", b.lateral_speed), b.role, sci(q[0], 3), sci(q[1], 3), sci(q[2], 3),
                               b.s.has_experiment ? sci(b.s.experiment_C, 3) : "not published",
                               b.s.has_experiment ? sci(b.s.ci95_C, 2) : "-", in, sci(pw, 3)});
        t.csv.rows.push_back({b.s.id, fmt::format("{:.6g}", b.lateral_speed), b.role, fmt::format("{:.6e}", q[0]),
                              fmt::format("{:.6e}", q[1]), fmt::format("{:.6e}", q[2]),
                              b.s.has_experiment ? fmt::format("{:.6e}", b.s.experiment_C) : "",
                              b.s.has_experiment ? fmt::format("{:.6e}", b.s.ci95_C) : "",
                              b.s.has_experiment ? (g.inside ? "1" : "0") : "", fmt::format("{:.6e}", pw)});
    }
    t.notes.push_back(fmt::format("At the report value of the spread (the middle of its declared range, chosen before any run): "
                                  "experimental average inside the DEM range {} of {}. The ends are shown, not chosen.",
                                  at_report.inside, at_report.n));
    return t;
}

}  // namespace tribo::study
