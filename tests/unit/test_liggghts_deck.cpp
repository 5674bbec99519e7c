// The LIGGGHTS deck (dem/liggghts/deck.h) against our own contact tables: the per-type moduli
// and the per-pair restitution and friction it writes must give LIGGGHTS the same Y* (Eq. 4),
// G* (Eq. 10), e and mu per pair as our engine uses; and what LIGGGHTS cannot express is refused
// naming the key. Built and run with or without LIGGGHTS (the deck is pure).
#define BOOST_TEST_MODULE liggghts_deck
#include <boost/test/unit_test.hpp>

#include "dem/contact/effective.h"
#include "dem/liggghts/deck.h"
#include "dem/run/charger_setup.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/input_error.h"

#include <sstream>
#include <unistd.h>
#include <string>
#include <vector>

using namespace tribo;

namespace {
const std::string sample = std::string(TRIBO_TEST_CASES_DIR) + "/samples/msss-ptfe-pvc.toml";

// The numbers after `prefix` in the deck's command that starts with it.
std::vector<double> numbers_after(const liggghts::Deck& d, const std::string& prefix) {
    for (const std::string& c : d.commands)
        if (c.rfind(prefix, 0) == 0) {
            std::istringstream in(c.substr(prefix.size()));
            std::vector<double> v;
            double x;
            while (in >> x) v.push_back(x);
            return v;
        }
    BOOST_FAIL("no command " << prefix);
    return {};
}

liggghts::Deck deck_of(const model::DemCase& c) {
    const input::MaterialLibrary lib = input::case_library(c);
    const run::ChargerModel m = run::build_charger(c, lib);
    liggghts::DeckInput in;
    in.dt_s = 2e-6, in.skin_m = 8e-4, in.baffle_stl = "baffle.stl", in.channels = 3, in.wall_properties = 30;
    return liggghts::build_deck(c, m, lib, in);
}
}  // namespace

BOOST_AUTO_TEST_SUITE(liggghts_deck)

BOOST_AUTO_TEST_CASE(the_deck_gives_liggghts_our_pair_tables) {
    model::DemCase c = input::load_dem_case(sample);
    const input::MaterialLibrary lib = input::case_library(c);
    const run::ChargerModel m = run::build_charger(c, lib);
    const liggghts::Deck d = deck_of(c);
    const std::vector<double> E = numbers_after(d, "fix tribo_m1 all property/global youngsModulus peratomtype");
    const std::vector<double> nu = numbers_after(d, "fix tribo_m2 all property/global poissonsRatio peratomtype");
    const std::vector<double> e = numbers_after(d, "fix tribo_m3 all property/global coefficientRestitution peratomtypepair");
    const std::vector<double> mu = numbers_after(d, "fix tribo_m4 all property/global coefficientFriction peratomtypepair");
    const std::size_t n = m.species.size(), types = n + 1;
    BOOST_TEST(d.wall_type == static_cast<int>(types));
    BOOST_REQUIRE(E.size() == types);
    BOOST_REQUIRE(e.size() == 1 + types * types);  // the type count, then the matrix
    BOOST_REQUIRE(mu.size() == 1 + types * types);
    const auto material = [&](std::size_t t) {
        model::Material x;
        x.youngs_modulus_Pa = E[t], x.poisson_ratio = nu[t];
        return x;
    };
    // The values are printed in the shortest form that reads back exactly, so Eqs. 4 and 10 on
    // them reproduce our tables to the last bit but for the order of two additions: 1e-15.
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            const contact::PairParameters& p = m.pair_table[i * n + j];
            BOOST_TEST(contact::effective_youngs_modulus(material(i), material(j)) == p.Y_eff, boost::test_tools::tolerance(1e-15));
            BOOST_TEST(contact::effective_shear_modulus(material(i), material(j)) == p.G_eff, boost::test_tools::tolerance(1e-15));
            BOOST_TEST(mu[1 + i * types + j] == p.friction);
            BOOST_TEST(e[1 + i * types + j] == lib.pair(c.species[i].material, c.species[j].material).restitution);
        }
        const contact::PairParameters& w = m.wall_table[i];
        BOOST_TEST(contact::effective_youngs_modulus(material(i), material(n)) == w.Y_eff, boost::test_tools::tolerance(1e-15));
        BOOST_TEST(mu[1 + i * types + n] == w.friction);
        BOOST_TEST(mu[1 + n * types + i] == w.friction);  // symmetric
    }
}

BOOST_AUTO_TEST_CASE(the_box_reaches_below_the_exit_and_the_tube_is_our_tube) {
    model::DemCase c = input::load_dem_case(sample);
    const input::MaterialLibrary lib = input::case_library(c);
    const run::ChargerModel m = run::build_charger(c, lib);
    const liggghts::Deck d = deck_of(c);
    BOOST_TEST(d.z_low < m.z_exit - 2.0 * c.species[0].radius_m);  // a particle that left is deleted before it reaches it
    const std::vector<double> tube =
        numbers_after(d, "fix tribo_tube all wall/gran model hertz tangential history primitive type " +
                             std::to_string(d.wall_type) + " zcylinder");
    BOOST_REQUIRE(tube.size() == 3);
    BOOST_TEST(tube[0] == m.tube_radius);
}

BOOST_AUTO_TEST_CASE(what_liggghts_cannot_express_is_refused_by_name) {
    const auto refused_key = [](const model::DemCase& c) -> std::string {
        try {
            liggghts::check_liggghts_case(c, input::case_library(c));
        } catch (const InputError& e) {
            return e.key();
        }
        return "";
    };
    model::DemCase c = input::load_dem_case(sample);
    BOOST_TEST(refused_key(c) == "charging.near_field");  // the sample's default: on
    c.charging.near_field = false;
    BOOST_TEST(refused_key(c) == "");
    model::DemCase d = c;
    d.contact.shear_dashpot = "always";
    BOOST_TEST(refused_key(d) == "contact.shear_dashpot");
    d = c;
    d.contact.wall_curvature = "curved";
    BOOST_TEST(refused_key(d) == "contact.wall_curvature");
    d = c;
    d.charging.electrostatic_forces = true;
    BOOST_TEST(refused_key(d) == "charging.electrostatic_forces");
}

BOOST_AUTO_TEST_SUITE_END()

// The program refuses such a case before it writes or starts anything (exit 2, the file, the
// key and the value named); a build without LIGGGHTS refuses the engine itself.
#include "study/job/dem_job.h"
#include "tests/support/run_tribo.h"

#include <csignal>
#include <filesystem>
#include <fstream>

BOOST_AUTO_TEST_SUITE(liggghts_command_line)

BOOST_AUTO_TEST_CASE(an_inexpressible_case_is_refused_by_name_and_nothing_is_written) {
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / ("tribo-liggghts-refused-" + std::to_string(::getpid()));
    fs::remove_all(out);
    const test::TriboRun r = test::run_tribo("dem " + sample + " --engine liggghts --quiet --out " + out.string());
    BOOST_TEST(r.exit_code == 2);
    if (study::liggghts_available())
        BOOST_TEST(test::contains(r.output, sample + ": charging.near_field = 'true'"), r.output);
    else
        BOOST_TEST(test::contains(r.output, "command line: --engine = 'liggghts'"), r.output);
    BOOST_TEST(!fs::exists(out));
    for (const auto& e : fs::directory_iterator(out.parent_path()))  // no staging folder left either
        BOOST_TEST(e.path().filename().string().rfind(out.filename().string(), 0) != 0, e.path());
}

BOOST_AUTO_TEST_CASE(a_signal_stops_a_liggghts_run_and_keeps_what_was_computed) {
    // As our engine's runs (test_reliability): SIGTERM during the run gives exit 128 + 15, no
    // folder under the final name, what was computed under OUT.interrupted, no staging debris.
    if (!study::liggghts_available()) return;  // the sanitizer tree: refused above instead
    namespace fs = std::filesystem;
    const fs::path scratch = fs::temp_directory_path() / ("tribo-liggghts-signal-" + std::to_string(::getpid()));
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    const fs::path out = scratch / "run";
    // 300 particles at 46/s: minutes on LIGGGHTS, so still running 4 s after the start.
    const test::TriboRun r = test::run_tribo(
        {"dem", std::string(TRIBO_TEST_CASES_DIR) + "/samples/ssss-ptfe-1.59.toml", "--engine", "liggghts", "--no-near-field",
         "--quiet", "--out", out.string()},
        scratch.string(), 4.0, SIGTERM);
    BOOST_TEST(r.exit_code == 128 + SIGTERM, r.output);
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(fs::exists(out.string() + ".interrupted/summary.csv"));
    BOOST_TEST(fs::exists(out.string() + ".interrupted/liggghts.log"));
    for (const auto& e : fs::directory_iterator(scratch))
        BOOST_TEST(e.path().filename().string().find(".partial") == std::string::npos, e.path());
    fs::remove_all(scratch);
}

BOOST_AUTO_TEST_CASE(a_liggghts_run_stopped_with_a_checkpoint_resumes_to_a_complete_result) {
    // As our engine's runs (test_reliability): a signal with --checkpoint-every-s leaves
    // OUT.checkpoint (with LIGGGHTS' restart file beside it); --resume completes the run into OUT
    // and removes both. Resuming on the other engine is refused by name, writing nothing.
    if (!study::liggghts_available()) return;  // the sanitizer tree: refused above instead
    namespace fs = std::filesystem;
    const fs::path scratch = fs::temp_directory_path() / ("tribo-liggghts-resume-" + std::to_string(::getpid()));
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    const std::string cases = TRIBO_TEST_CASES_DIR;
    const fs::path case_file = scratch / "case.toml";
    // 12 PTFE spheres at the measured 46/s: about half a simulated second, tens of seconds on
    // LIGGGHTS, so still running when the signal comes 4 s after the start.
    std::ofstream(case_file) << "[case]\nname = \"resume\"\nseed = 5\nmaterials = \"" << cases << "/materials.toml\"\n"
                             << "unpublished = \"" << cases << "/unpublished.toml\"\n"
                             << "[[species]]\nname = \"PTFE-1.59\"\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 12\n"
                             << "[feed]\nrate_per_s = 46\n[charging]\nspecies_parameters = \"" << cases
                             << "/paper/species_params.csv\"\npair_parameters = \"" << cases
                             << "/paper/pair_params.csv\"\nchannels = [\"avg\"]\nnear_field = false\n";
    const fs::path out = scratch / "run";
    const test::TriboRun first = test::run_tribo({"dem", case_file.string(), "--engine", "liggghts", "--quiet", "--out",
                                                  out.string(), "--checkpoint-every-s", "1000"},
                                                 scratch.string(), 4.0, SIGTERM);
    BOOST_TEST(first.exit_code == 128 + SIGTERM, first.output);
    BOOST_TEST(fs::exists(out.string() + ".checkpoint"));
    int liggghts_files = 0;
    for (const auto& e : fs::directory_iterator(scratch))
        liggghts_files += e.path().filename().string().rfind("run.checkpoint.liggghts-", 0) == 0;
    BOOST_TEST(liggghts_files == 1);  // the one the checkpoint names
    const test::TriboRun wrong = test::run_tribo({"dem", "--resume", out.string(), "--quiet"}, scratch.string());
    BOOST_TEST(wrong.exit_code != 0);
    BOOST_TEST(test::contains(wrong.output, "--engine liggghts"), wrong.output);
    BOOST_TEST(!fs::exists(out));
    const test::TriboRun resumed =
        test::run_tribo({"dem", "--resume", out.string(), "--engine", "liggghts", "--quiet"}, scratch.string());
    BOOST_TEST(resumed.exit_code == 0, resumed.output);
    BOOST_TEST(fs::exists(out / "summary.csv"));
    BOOST_TEST(test::contains(resumed.output, "12 inserted, 12 left through the bottom"), resumed.output);
    for (const auto& e : fs::directory_iterator(scratch)) {
        const std::string name = e.path().filename().string();
        BOOST_TEST(name.find(".checkpoint") == std::string::npos, name);  // complete: nothing to resume
        BOOST_TEST(name.find(".partial") == std::string::npos, name);
    }
    fs::remove_all(scratch);
}

BOOST_AUTO_TEST_SUITE_END()
