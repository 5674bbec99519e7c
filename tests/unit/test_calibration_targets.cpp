// The loader of the paper's simulation outputs used as calibration targets
// (simulation_calibration.csv format): the shipped table's content reads with its range ends
// sorted; each refusal is asserted on the InputError's file, key (row and column) and value.
#include <boost/test/unit_test.hpp>

#include "input/calibration_targets.h"
#include "model/input_error.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

using namespace tribo;
namespace fs = std::filesystem;

namespace {

// The paper's four calibration cases (a copy of /work/shared/paper-data/simulation_calibration.csv
// as the issue gives it, comments shortened).
const std::string header = "case_id,sim_range_end_a_C,sim_range_end_b_C,pp_over_pw,pp_over_pw_ci95,source\n";
const std::string table =
    "# The paper's own DEM outputs for four of the eight mixtures of Table 9.\n"
    "# Table 9 prints each range as \"A : B\" in nC without saying which end is the min set.\n" +
    header +
    "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,0.0163,Table 9\n"
    "ssms-pa66,1.50e-9,1.15e-9,0.2981,0.0303,Table 9\n"
    "msss-ptfe-pvc,-1.19e-9,-4.90e-9,0.3347,0.0245,Table 9\n"
    "msms-lpa66-sptfe,-1.55e-9,-2.87e-9,0.1934,0.0122,Table 9\n";
const std::vector<std::string> known{"ssms-ptfe", "ssms-pa66", "msss-ptfe-pvc", "msms-lpa66-sptfe", "ssss-ptfe"};

struct TempFile {
    fs::path p;
    explicit TempFile(const std::string& text) : p(fs::temp_directory_path() / ("tribo-targets-" + std::to_string(::getpid()) + ".csv")) {
        std::ofstream(p, std::ios::binary) << text;
    }
    ~TempFile() { fs::remove(p); }
    std::string path() const { return p.string(); }
};

InputError error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    BOOST_FAIL("expected an InputError");
    throw;  // not reached
}

// The error the loader gives for `text`, checked to name the file, a key with every part given, and the value.
void check_refused(const std::string& text, const std::vector<std::string>& key_parts, const std::string& value) {
    const TempFile f(text);
    const InputError e = error_of([&] { input::load_calibration_targets(f.path(), known); });
    BOOST_TEST(e.source() == f.path());
    for (const auto& k : key_parts) BOOST_TEST(e.key().find(k) != std::string::npos, "key '" << e.key() << "' lacks '" << k << "'");
    BOOST_TEST(e.value() == value);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(calibration_targets)

BOOST_AUTO_TEST_CASE(the_papers_table_reads_with_sorted_range_ends) {
    const TempFile f(table);
    const auto t = input::load_calibration_targets(f.path(), known);
    BOOST_REQUIRE(t.size() == 4u);
    BOOST_TEST(t[0].case_id == "ssms-ptfe");
    BOOST_TEST(t[0].sim_range_low_C == -6.32e-9);  // the file's second end: sorted
    BOOST_TEST(t[0].sim_range_high_C == -1.70e-9);
    BOOST_TEST(t[1].sim_range_low_C == 1.15e-9);
    BOOST_TEST(t[1].sim_range_high_C == 1.50e-9);
    BOOST_TEST(t[3].pp_over_pw == 0.1934);
    BOOST_TEST(t[3].pp_over_pw_ci95 == 0.0122);
    BOOST_TEST(t[2].source == "Table 9");
    for (const auto& c : t) BOOST_TEST(c.sim_range_low_C <= c.sim_range_high_C);
}

BOOST_AUTO_TEST_CASE(bad_tables_are_refused_naming_file_key_and_value) {
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,0.0163,Table 9\nssss-pa66,1e-9,2e-9,0.3,0.01,Table 9\n",
                  {"row 2", "line 3", "case_id"}, "ssss-pa66");  // unknown case
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,0.0163,Table 9\nssms-ptfe,1e-9,2e-9,0.3,0.01,Table 9\n",
                  {"row 2", "case_id"}, "ssms-ptfe");  // given twice
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,0,Table 9\n", {"row 1", "pp_over_pw_ci95"}, "0");
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,-0.01,Table 9\n", {"pp_over_pw_ci95"}, "-0.01");
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,nan,Table 9\n", {"pp_over_pw_ci95"}, "nan");
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,inf,Table 9\n", {"pp_over_pw_ci95"}, "inf");
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0,0.0163,Table 9\n", {"pp_over_pw"}, "0");
    check_refused(header + "ssms-ptfe,-1.70e-9,x,0.2240,0.0163,Table 9\n", {"sim_range_end_b_C"}, "x");
    check_refused(header + "ssms-ptfe,-1.70e-9,-6.32e-9,0.2240,0.0163,\n", {"source"}, "");
    check_refused("case_id,sim_range_end_a_C,sim_range_end_b_C,pp_over_pw,source\nssms-ptfe,-1.70e-9,-6.32e-9,0.2240,Table 9\n",
                  {"column pp_over_pw_ci95"}, "");  // a missing column
    check_refused("# only comments\n" + header, {"(rows)"}, "");
}

BOOST_AUTO_TEST_SUITE_END()
