#pragma once
// The paper's own agreement counts, worked out from what it publishes with the same criteria and
// the same code as ours (agreement.h), so that a count set beside ours compares like with like:
//   - its simulated ranges where Table 9 prints them (the released rows of
//     PAPER/simulation_calibration.csv) against the experiments of PAPER/experiments.csv;
//   - its count on the samples with a published experiment: those rows' misses and the misses its
//     text names (Sec. 5.1), set against the count its conclusion gives (Sec. 6, "12 of the 15").
// Nothing withheld is used. The Table 9 ranges that are not released are unknown here, so the
// counts on all samples are bounds, and the two bounds meet on the intersects criterion.
// Charges in C.
#include "study/core/agreement.h"
#include "study/core/experiments.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace tribo::study {

// A sample that the paper's text says its model misses.
struct TextMiss {
    std::string id;
    bool ci_misses;     // the experiment's CI misses the range too (else only the average is outside)
    std::string where;  // the section and its words
};
const std::vector<TextMiss>& paper_text_misses();

// One released Table 9 range with its experiment.
struct PaperRange {
    std::string id;
    double end_a_C = 0.0, end_b_C = 0.0;
    Experiment experiment;
    Agreement paper;
};

// Simulated ranges by sample: {min set, avg set, max set} (DemComparison::baffle_range).
using SampleRanges = std::map<std::string, std::array<double, 3>>;

struct PaperAgreement {
    // The conclusion (Sec. 6): "Good agreement ... in 12 of the 15 cases".
    static constexpr int stated_agree = 12, stated_of = 15;

    std::vector<PaperRange> released;              // the Table 9 ranges printed, with an experiment
    AgreementCount on_released;                    // the paper's own ranges on them
    std::map<std::string, Experiment> experiments;  // the samples with a published experiment (with baffle)
    int samples = 0;                               // the samples of Table 7 (cases.csv; not the five-part mixture)
    // The paper's known misses among the samples with an experiment, on each criterion: the
    // released ranges that miss and the misses its text names.
    std::vector<std::string> misses_inside, misses_intersects;

    int with_experiment() const { return static_cast<int>(experiments.size()); }
    int figure_only() const { return samples - with_experiment(); }  // experiments shown only in figures
    // On the samples with an experiment: every sample not known to miss agrees at most; the
    // stated count, less the figure-only samples all agreeing, is the least on the criterion it counts.
    int inside_at_most() const { return with_experiment() - static_cast<int>(misses_inside.size()); }
    int intersects_at_most() const { return with_experiment() - static_cast<int>(misses_intersects.size()); }
    int stated_at_least() const { return stated_agree - figure_only(); }
    // Whether the stated count can be each criterion's (its most over all samples reaches it).
    bool stated_can_be_inside() const { return inside_at_most() + figure_only() >= stated_agree; }
    bool stated_can_be_intersects() const { return intersects_at_most() + figure_only() >= stated_agree; }
};

// Reads PAPER/simulation_calibration.csv, experiments.csv and cases.csv.
PaperAgreement paper_agreement(const std::string& paper_dir);

// Our ranges on the paper's released rows, and on every sample with an experiment, with the same
// criteria. A sample without a range of ours is not counted.
AgreementCount ours_on_released(const PaperAgreement& p, const SampleRanges& ours);
AgreementCount ours_on_all(const PaperAgreement& p, const SampleRanges& ours);

// The samples with an experiment whose CI misses our range and is not known to miss the paper's:
// where our intersects count falls short of the paper's.
std::vector<std::string> missed_where_paper_agrees(const PaperAgreement& p, const SampleRanges& ours);

// "-2.30 : -0.84 nC", a sample's range sorted low : high ("-" without one).
std::string range_text(const SampleRanges& ours, const std::string& id);
// "experiment -9.17 +- 1.21 nC, its CI 5.66 nC beyond the range -2.30 : -0.84 nC": how far a
// sample's CI lies from the range of `ours`.
std::string miss_text(const PaperAgreement& p, const std::string& id, const SampleRanges& ours);
// The same without the experiment: "its CI 5.66 nC beyond the range -2.30 : -0.84 nC".
std::string gap_text(const PaperAgreement& p, const std::string& id, const SampleRanges& ours);

// The paragraph that says which criterion the stated count is, and why, from the rows.
std::string stated_count_note(const PaperAgreement& p);

// "8 of 11" when the bounds meet, else "between 7 and 8 of 11"; "at most 7 of 11" for a bound alone.
std::string paper_count_text(const PaperAgreement& p, bool intersects);

// The rows of the report's agreement counts that set ours beside the paper's (markdown, "| what |
// count |"): our DEM with literature inputs on each criterion; with calibrated inputs (nullptr:
// none shipped) on the paper's criterion, naming the samples that make the difference; and both on
// the paper's released ranges beside the paper's own count there.
std::string count_rows_literature(const PaperAgreement& p, const SampleRanges& literature);
std::string count_rows_calibrated(const PaperAgreement& p, const SampleRanges& literature, const SampleRanges* calibrated);

}  // namespace tribo::study
