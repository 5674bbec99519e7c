// The paper's own agreement counts (study/core/paper_agreement.h): worked out from its released Table 9
// rows by the same criteria and code as ours, they follow those rows (a row moved across its
// experiment's CI changes them), and they say which criterion the paper's "12 of 15" is.
// Counts are whole numbers: every comparison here is exact.
#define BOOST_TEST_MODULE paper_agreement
#include <boost/test/unit_test.hpp>

#include "study/core/paper_agreement.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace tribo;
namespace fs = std::filesystem;

namespace {
const std::string paper_dir = std::string(TRIBO_TEST_CASES_DIR) + "/paper";

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A copy of the paper's tables in which one line of simulation_calibration.csv is replaced.
fs::path paper_copy_with(const std::string& old_line, const std::string& new_line) {
    const fs::path d = fs::temp_directory_path() / ("tribo-paper-agreement-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    for (const char* f : {"experiments.csv", "cases.csv"}) fs::copy_file(fs::path(paper_dir) / f, d / f);
    std::string sim = read(fs::path(paper_dir) / "simulation_calibration.csv");
    const std::size_t at = sim.find(old_line);
    BOOST_TEST_REQUIRE(at != std::string::npos, "the released row " << old_line);
    sim.replace(at, old_line.size(), new_line);
    std::ofstream(d / "simulation_calibration.csv") << sim;
    return d;
}

// The paper's released ranges as a SampleRanges, the form our DEM's ranges take.
study::SampleRanges released_as_ranges(const study::PaperAgreement& p) {
    study::SampleRanges r;
    for (const auto& row : p.released) r[row.id] = {row.end_a_C, 0.5 * (row.end_a_C + row.end_b_C), row.end_b_C};
    return r;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(paper_counts)

BOOST_AUTO_TEST_CASE(the_stated_count_is_the_intersects_criterion) {
    const study::PaperAgreement p = study::paper_agreement(paper_dir);
    // Table 7 has the fifteen samples the conclusion counts.
    BOOST_TEST(p.samples == study::PaperAgreement::stated_of);
    BOOST_TEST(!p.released.empty());
    // The paper's count on its rows is the one our code gives for the same ranges.
    const study::AgreementCount same = study::ours_on_released(p, released_as_ranges(p));
    BOOST_TEST(same.n == p.on_released.n);
    BOOST_TEST(same.inside == p.on_released.inside);
    BOOST_TEST(same.intersects == p.on_released.intersects);
    // Its rows and its text leave room for its stated count on the intersects criterion, exactly,
    // and not on the average-inside one.
    BOOST_TEST(p.stated_can_be_intersects());
    BOOST_TEST(p.intersects_at_most() == p.stated_at_least());
    BOOST_TEST(!p.stated_can_be_inside());
    // A criterion that is looser never has more misses.
    BOOST_TEST(p.misses_intersects.size() <= p.misses_inside.size());
}

BOOST_AUTO_TEST_CASE(a_released_row_moved_across_the_ci_changes_the_count) {
    const study::PaperAgreement before = study::paper_agreement(paper_dir);
    // ssms-pa66: experiment 9.21 +- 5.93 nC (CI from 3.28 nC), the paper's range 1.15 : 1.50 nC.
    // Its upper end moved to 4.0 nC reaches 0.72 nC into the CI and stays below the average.
    const fs::path d = paper_copy_with("ssms-pa66,1.50e-9,1.15e-9,", "ssms-pa66,4.0e-9,1.15e-9,");
    const study::PaperAgreement after = study::paper_agreement(d.string());
    BOOST_TEST(after.on_released.n == before.on_released.n);
    BOOST_TEST(after.on_released.intersects == before.on_released.intersects + 1);
    BOOST_TEST(after.on_released.inside == before.on_released.inside);
    BOOST_TEST(after.intersects_at_most() == before.intersects_at_most() + 1);
    BOOST_TEST(after.inside_at_most() == before.inside_at_most());
    BOOST_TEST(study::paper_count_text(after, true) != study::paper_count_text(before, true));
    // Our code on the moved row counts it the same way.
    const study::AgreementCount ours = study::ours_on_released(after, released_as_ranges(after));
    BOOST_TEST(ours.intersects == after.on_released.intersects);
    fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(our_shortfall_names_the_samples_the_paper_does_not_miss) {
    const study::PaperAgreement p = study::paper_agreement(paper_dir);
    // Ranges of zero width at each experiment agree with every one on both criteria.
    study::SampleRanges ours;
    for (const auto& [id, e] : p.experiments) ours[id] = {e.value_C, e.value_C, e.value_C};
    BOOST_TEST(study::ours_on_all(p, ours).intersects == p.with_experiment());
    BOOST_TEST(study::missed_where_paper_agrees(p, ours).empty());
    // Move one sample the paper is not known to miss, and one it misses, beyond their CIs
    // (one CI half-width and 1 nC past the far end).
    std::string agreeing, missed = p.misses_intersects.front();
    for (const auto& [id, e] : p.experiments)
        if (std::find(p.misses_intersects.begin(), p.misses_intersects.end(), id) == p.misses_intersects.end()) agreeing = id;
    BOOST_TEST_REQUIRE(!agreeing.empty());
    for (const std::string& id : {agreeing, missed}) {
        const double far = p.experiments.at(id).value_C + 2.0 * p.experiments.at(id).ci95_C + 1e-9;
        ours[id] = {far, far, far};
    }
    BOOST_TEST(study::ours_on_all(p, ours).intersects == p.with_experiment() - 2);
    const std::vector<std::string> short_of = study::missed_where_paper_agrees(p, ours);
    BOOST_TEST(short_of.size() == 1u);
    BOOST_TEST(short_of.front() == agreeing);
}

BOOST_AUTO_TEST_SUITE_END()
