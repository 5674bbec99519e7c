#include "study/campaigns/ci_widened_range.h"

#include "study/core/agreement.h"
#include "study/core/parallel.h"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

namespace tribo::study {

using namespace tribo::io;  // tables

namespace {
void widen(CiWidenedRange& h, const DemJobResult& r) {
    const auto q = bulk_by_set(r);
    h.widened_low_C = std::min({h.widened_low_C, q[0], q[2]});
    h.widened_high_C = std::max({h.widened_high_C, q[0], q[2]});
    ++h.runs;
}
}  // namespace

std::vector<CiWidenedRange> ci_widened_ranges(const std::vector<SampleResult>& samples, const input::InputOverlay& overlay, int jobs,
                                       bool quiet, const std::atomic<bool>* stop) {
    std::vector<CiWidenedRange> out;
    for (const SampleResult& s : samples) {
        CiWidenedRange h;
        h.id = s.id, h.condition = s.condition, h.has_experiment = s.has_experiment;
        h.experiment_C = s.experiment_C, h.ci95_C = s.ci95_C;
        const auto q = bulk_by_set(s.r);
        const double lo = q[0], hi = q[2];  // the interval spans the min and max sets only
        h.narrow_low_C = h.widened_low_C = std::min(lo, hi);
        h.narrow_high_C = h.widened_high_C = std::max(lo, hi);
        h.runs = 1;
        out.push_back(h);
    }
    struct Job {
        std::size_t sample;
        std::string input;
        double value;
    };
    std::vector<Job> jobs_list;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        if (!samples[k].has_experiment) continue;  // the interval is for the comparison with experiments
        for (const auto& [name, v] : overlay.ci95_low) jobs_list.push_back({k, name, v});
        for (const auto& [name, v] : overlay.ci95_high) jobs_list.push_back({k, name, v});
    }
    std::vector<DemJobResult> results(jobs_list.size());
    parallel_for(
        jobs_list.size(), jobs,
        [&](std::size_t j) {
            const Job& job = jobs_list[j];
            model::DemCase c = samples[job.sample].c;
            input::set_input(c, input::load_declared_inputs(c.unpublished_path), job.input, job.value,
                             overlay.path + " (95% CI end)");
            DemJobOptions o;
            o.quiet = true;
            o.stop = stop;
            results[j] = run_dem_job(c, o);
        },
        stop,
        [&](std::size_t done, std::size_t n) {
            if (!quiet) std::cerr << fmt::format("\r  honest interval: {}/{} runs at the CI ends   ", done, n) << std::flush;
        });
    if (!quiet) std::cerr << "\n";
    for (std::size_t j = 0; j < jobs_list.size(); ++j) widen(out[jobs_list[j].sample], results[j]);
    return out;
}

Table ci_widened_table(const std::vector<CiWidenedRange>& r) {
    Table t;
    t.title = "Bulk charge at the exit with calibrated inputs: the paper's narrow range (min/max sets) and the honest one "
              "(also over the 95% CIs of the calibrated inputs)";
    const Format e6 = spec_format("{:.6e}");
    t.columns = {Column("sample", "sample"),
                 Column("condition", "condition"),
                 Column("narrow_low_C", "narrow low [C]", e6, sci_format(3)),
                 Column("narrow_high_C", "narrow high [C]", e6, sci_format(3)),
                 Column("honest_low_C", "honest low [C]", e6, sci_format(3)),
                 Column("honest_high_C", "honest high [C]", e6, sci_format(3)),
                 Column("runs", "runs"),
                 Column("experiment_C", "experiment [C]", e6, sci_format(3)),
                 Column("experiment_ci95_C", "", e6).csv_only(),
                 Column("avg_inside_narrow", "avg inside narrow"),
                 Column("avg_inside_honest", "avg inside honest"),
                 Column("ci_intersects_honest", "CI intersects honest")};
    AgreementCount narrow, honest;
    for (const CiWidenedRange& h : r) {
        if (!h.has_experiment) continue;
        const Agreement n = agreement(h.experiment_C, h.ci95_C, h.narrow_low_C, h.narrow_high_C);
        const Agreement w = agreement(h.experiment_C, h.ci95_C, h.widened_low_C, h.widened_high_C);
        if (h.condition == "baffle") narrow.add(n), honest.add(w);
        t.add({h.id, h.condition, h.narrow_low_C, h.narrow_high_C, h.widened_low_C, h.widened_high_C, h.runs,
               h.experiment_C, h.ci95_C, yes_no(n.inside), yes_no(w.inside), yes_no(w.intersects)});
    }
    t.notes.push_back(fmt::format("With baffle: experimental average inside the narrow range {} of {}, inside the honest range "
                                  "{} of {} (average inside: stricter than the paper's criterion, CI intersecting).",
                                  narrow.inside, narrow.n, honest.inside, honest.n));
    return t;
}

}  // namespace tribo::study
