// `tribo separate CASE --dem DIR --separator FILE`: bad separator files refused by file, key and
// value with exit 2 and nothing written; a shipped PTFE/PA66 run separated with its mass balance
// exact per species, and the same bytes from the same seed.
#define BOOST_TEST_MODULE separate
#include <boost/test/unit_test.hpp>

#include "input/csv_table.h"
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include <filesystem>
#include <map>
#include <string>

using namespace tribo;
using namespace tribo::test;
namespace fs = std::filesystem;

namespace {

const std::string cases = TRIBO_TEST_CASES_DIR;
const std::string sample = cases + "/samples/msss-ptfe-pa66.toml";
const std::string dem = cases + "/dem-results/samples/msss-ptfe-pa66-baffle";

std::string good_file() { return read_file(cases + "/separator/bench-plates.toml"); }

TriboRun separate(const std::string& file, const fs::path& out) {
    return run_tribo({"separate", sample, "--dem", dem, "--separator", file, "--out", out.string()}, scratch_dir("tribo-separate").string());
}

}  // namespace

BOOST_AUTO_TEST_SUITE(separator_files)

BOOST_AUTO_TEST_CASE(bad_values_named) {
    const fs::path dir = scratch_dir("tribo-separate");
    struct Bad { std::string from, to, key, value; };
    const std::vector<Bad> bad{
        {"gap_mm = 100", "gap_mm = 0.1", "plates.gap_mm", "0.1"},            // a unit slip: metres written as mm
        {"voltage_kV = 30", "voltage_kV = -30", "plates.voltage_kV", "-30"},
        {"count = 10", "count = 2.5", "bins.count", "2.5"},
        {"width_mm = 19", "width_mm = 150", "inlet.width_mm", "150"},        // wider than the gap
        {"drag = \"schiller_naumann\"", "drag = \"newton\"", "air.drag", "newton"},
        {"seed = 1", "seed = 1\nsped_m_s = 2", "inlet.sped_m_s", ""},         // a misspelt key
    };
    for (const Bad& b : bad) {
        const fs::path file = dir / "bad.toml", out = dir / "bad-out";
        write_file(file, replaced(good_file(), b.from, b.to));
        const TriboRun r = separate(file.string(), out);
        BOOST_TEST_CONTEXT(b.key) {
            BOOST_TEST(r.exit_code == 2);
            BOOST_TEST(contains(r.output, file.string()));
            BOOST_TEST(contains(r.output, b.key));
            BOOST_TEST(contains(r.output, b.value));
            BOOST_TEST(!fs::exists(out));
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(separation)

// Every particle's mass is in a bin, on a plate or outside the bins: the products, the plates and
// the outside sum to the mass fed of each species and set (mass conservation, to the rounding of
// the file's digits). The shipped run's PTFE charges negatively and PA66 positively (Table 4's
// sign), so PTFE's recovery on the positive electrode's side exceeds PA66's. A second run with the
// same seed writes the same bytes.
BOOST_AUTO_TEST_CASE(mass_balance_and_seed) {
    const fs::path dir = scratch_dir("tribo-separate");
    const std::string file = cases + "/separator/bench-plates.toml";
    fs::remove_all(dir / "a");
    fs::remove_all(dir / "b");
    BOOST_REQUIRE(separate(file, dir / "a").exit_code == 0);
    BOOST_REQUIRE(separate(file, dir / "b").exit_code == 0);
    for (const char* f : {"landings.csv", "grade_recovery.csv", "bins.csv"})
        BOOST_TEST(read_file(dir / "a" / f) == read_file(dir / "b" / f));
    const auto t = input::CsvTable::load((dir / "a" / "grade_recovery.csv").string());
    std::map<std::string, double> rec_pos;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        const double fed = t.number(k, "fed_kg");
        const double sum = t.number(k, "positive_side_kg") + t.number(k, "negative_side_kg") + t.number(k, "on_plates_kg") +
                           t.number(k, "outside_bins_kg");
        // An even bin count: no bin is centred on x = 0. The file's 10 significant digits round each of
        // the four terms by at most 5e-10 of itself: 2e-9 relative.
        BOOST_TEST(sum == fed, boost::test_tools::tolerance(2e-9));
        if (t.text(k, "set") == "avg") rec_pos[t.text(k, "species")] = t.number(k, "recovery_positive_side");
    }
    BOOST_TEST(rec_pos.at("PTFE-1.59") > rec_pos.at("PA66-1.59"));
}

BOOST_AUTO_TEST_SUITE_END()
