#include "study/campaigns/bare_tube.h"

#include "input/unpublished.h"
#include "model/input_error.h"
#include "study/core/agreement.h"
#include "study/core/bulk_columns.h"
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
    t.columns = {Column("sample", "sample"),
                 Column("inlet_lateral_speed_m_s", "inlet lateral sd [m/s]", spec_format("{:.6g}"), spec_format("{:.3f}")),
                 Column("role", "role")};
    for (const Column& c : bulk_columns()) t.columns.push_back(c);
    t.columns.insert(t.columns.end(), {Column("experiment_avg_inside_range", "avg inside"),
                                       Column("pw_area_rate_m2_s", "PW area rate [m^2/s]", spec_format("{:.6e}"), sci_format(3))});
    AgreementCount at_report;
    for (const BareTubeRun& b : runs) {
        const auto q = bulk_by_set(b.s.r);
        const Agreement g = agreement(b.s.experiment_C, b.s.ci95_C, std::min(q[0], q[2]), std::max(q[0], q[2]));
        const bool report = b.role.rfind("report", 0) == 0;
        if (report && b.s.has_experiment) at_report.add(g);
        const double pw = b.s.r.summary.pw_area_rate_m2_s.mean;
        const bool has = b.s.has_experiment;
        std::vector<Cell> row{b.s.id, b.lateral_speed, b.role};
        for (const Cell& c : bulk_cells(q, has, b.s.experiment_C, b.s.ci95_C)) row.push_back(c);
        row.insert(row.end(), {has ? yes_no(g.inside) : differ("-", Cell()), pw});
        t.add(std::move(row));
    }
    t.notes.push_back(fmt::format("At the report value of the spread (the middle of its declared range, chosen before any run): "
                                  "experimental average inside the DEM range {} of {}. The ends are shown, not chosen.",
                                  at_report.inside, at_report.n));
    return t;
}

}  // namespace tribo::study
