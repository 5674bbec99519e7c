// The shipped sample cases: they load, their charging parameters resolve, the predictor-only
// case is refused by the DEM with a clear error, and the comparison counts the criteria right.
#define BOOST_TEST_MODULE samples
#include <boost/test/unit_test.hpp>

#include "dem/charging/charging_setup.h"
#include "input/dem_case.h"
#include "model/input_error.h"
#include "study/campaigns/dem_all.h"

#include <filesystem>

using namespace tribo;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_SUITE(sample_cases)

BOOST_AUTO_TEST_CASE(all_fifteen_samples_load_with_their_parameters) {
    int n = 0;
    for (const auto& f : fs::directory_iterator(fs::path(TRIBO_TEST_CASES_DIR) / "samples")) {
        const model::DemCase c = input::load_dem_case(f.path().string());
        const auto channels = charging::load_channels(c);
        BOOST_TEST(channels.size() == 3u);
        for (const auto& ch : channels)
            for (const auto& s : ch.species) {
                BOOST_TEST(s.kappa_pw > 0.0);
                BOOST_TEST(s.kappa_pp_self > 0.0);
            }
        ++n;
    }
    BOOST_TEST(n == 15);  // Table 7: 7 SSSS, 2 SSMS, 4 MSSS, 2 MSMS
}

BOOST_AUTO_TEST_CASE(five_part_mixture_is_predictor_only) {
    const model::DemCase c = input::load_dem_case(std::string(TRIBO_TEST_CASES_DIR) + "/predictor/five-part.toml");
    try {
        charging::load_channels(c);
        BOOST_FAIL("the five-part mixture has pairs without parameters");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("no particle-particle parameters") != std::string::npos);
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(comparison)

BOOST_AUTO_TEST_CASE(criteria_are_counted_as_defined) {
    // Range [-3, -1] nC. Experiment -2 +- 0.1 (inside), -0.5 +- 0.6 (CI intersects only),
    // +1 +- 0.5 (neither), and one without a number (not counted).
    auto sample = [](double exp, double ci, bool has) {
        study::SampleResult s;
        s.id = "x";
        s.condition = "baffle";
        s.has_experiment = has;
        s.experiment_C = exp;
        s.ci95_C = ci;
        s.r.charges = {{"min", -1e-9, {}, {}}, {"avg", -2e-9, {}, {}}, {"max", -3e-9, {}, {}}};
        return s;
    };
    const io::Table t = study::comparison_table(
        {sample(-2e-9, 0.1e-9, true), sample(-0.5e-9, 0.6e-9, true), sample(1e-9, 0.5e-9, true), sample(0, 0, false)});
    BOOST_TEST(t.notes[0].find("published number: 3.") != std::string::npos);
    BOOST_TEST(t.notes[0].find("criterion): 1 of 3") != std::string::npos);
    BOOST_TEST(t.notes[0].find("beside it): 2 of 3") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
