// What a run or a check may be asked, refused before any work with the file or option, the key,
// the value as given and the reason (exit 2): the step budget of a DEM run (study/core/run_limits.h),
// the physical ranges of a case's geometry and particle materials (input/dem_case.cpp), the
// options of `tribo verify`, and the materials file of a case without a `materials =` line.
// Every shipped case and sample stays inside all of them, with its budget checked as a run's is.
#define BOOST_TEST_MODULE limits
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"

#include "dem/run/charger_setup.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/input_error.h"
#include "study/core/run_limits.h"
#include "study/core/samples.h"
#include "study/job/dem_job_steps.h"
#include "study/job/input_runs.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tribo;
using tribo::test::contains;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;
const std::string shipped_materials = cases_dir + "/materials.toml";

fs::path scratch() {
    static const fs::path p = fs::temp_directory_path() / ("tribo-limits-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
}
std::string write_file(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
}

// A small valid case: ten 1.59 mm PTFE spheres through the default charger. `materials_line`
// is the [case] line naming the materials file ("" for none); `extra` is appended.
std::string small_case(const std::string& materials_line, const std::string& extra = "",
                       const std::string& species = "radius_mm = 1.59\n") {
    return "[case]\nname = \"t\"\nseed = 1\n" + materials_line + "\n[[species]]\nname = \"P\"\nmaterial = \"PTFE\"\n" +
           species + "count = 10\n" + extra;
}
std::string shipped_line() { return "materials = \"" + shipped_materials + "\""; }

// The InputError of loading `path`, or none (the test then fails on the missing source).
InputError refusal(const std::function<void()>& load) {
    try {
        load();
    } catch (const InputError& e) {
        return e;
    }
    return InputError("(loaded)", "(none)", "", "was accepted");
}

// The program, killed after 120 s: a refusal comes within seconds, a run that never ends does not.
test::TriboRun run_bounded(const std::string& env, const std::string& args) {
    const std::string cmd = env + " timeout -s KILL 120 " + std::string(TRIBO_EXECUTABLE) + " " + args + " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (pipe && std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    const int status = pipe ? ::pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// Refused as bad input: exit 2 and "SOURCE: KEY = 'VALUE'" with the value as the user gave it.
void refused(const std::string& args, const std::string& source, const std::string& key, const std::string& value,
             const std::string& env = "") {
    const test::TriboRun r = run_bounded(env, args);
    BOOST_TEST_CONTEXT("tribo " << args << "\n" << r.output) {
        BOOST_TEST(r.exit_code == 2);
        BOOST_TEST(contains(r.output, source + ": " + key + " = '" + value + "'"));
    }
}
void refused_option(const std::string& args, const std::string& option, const std::string& value) {
    refused(args, "command line", option, value);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(step_budget)

BOOST_AUTO_TEST_CASE(the_estimate_is_max_time_over_dt_and_the_limit_is_a_bound) {
    // 60 s at 1 us: 6e7 steps; one division, so exact to an ulp.
    BOOST_TEST(study::estimated_steps(60.0, 1e-6) == 6e7, boost::test_tools::tolerance(1e-15));
    BOOST_TEST(std::isinf(study::estimated_steps(60.0, 0.0)));
    // At the limit a run is allowed; a step past it is not.
    BOOST_CHECK_NO_THROW(study::check_step_budget({1.0, 1.0 / study::max_run_steps, "c.toml", "run.dt_s", true, false}));
    const InputError e = refusal([] { study::check_step_budget({60.0, 1e-300, "c.toml", "run.dt_s", true, false}); });
    BOOST_TEST(e.source() == "c.toml");
    BOOST_TEST(e.key() == "run.dt_s");
    BOOST_TEST(e.value() == "1e-300");
    const InputError cli = refusal([] { study::check_step_budget({60.0, 1e-300, "c.toml", "--dt-s", true, false}); });
    BOOST_TEST(cli.source() == "command line");
    BOOST_TEST(cli.key() == "--dt-s");
    // The default rule's dt (a radius in um instead of mm gives 4.65e-9 s): the case's time limit is named.
    const InputError rule =
        refusal([] { study::check_step_budget({60.0, 4.65e-9, "c.toml", "0.2 Rayleigh time of P", false, false}); });
    BOOST_TEST(rule.key() == "run.max_time_s");
    BOOST_TEST(rule.value() == "60");
    // --force-dt: the user insists.
    BOOST_CHECK_NO_THROW(study::check_step_budget({60.0, 1e-300, "c.toml", "run.dt_s", true, true}));
}

BOOST_AUTO_TEST_CASE(a_run_with_an_endless_time_step_is_refused_before_it_starts) {
    const std::string file = write_file(scratch() / "budget/tiny-dt.toml", small_case(shipped_line(), "[run]\nmax_time_s = 5\ndt_s = 1e-300\n"));
    const fs::path out = scratch() / "budget/out";
    refused("dem " + file + " --out " + out.string() + " --quiet", file, "run.dt_s", "1e-300");
    BOOST_TEST(!fs::exists(out));  // nothing written
    const std::string good = write_file(scratch() / "budget/good.toml", small_case(shipped_line(), "[run]\nmax_time_s = 5\n"));
    refused_option("dem " + good + " --out " + out.string() + " --quiet --dt-s 1e-300", "--dt-s", "1e-300");
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(case_ranges)

BOOST_AUTO_TEST_CASE(geometry_below_its_physical_range_is_refused) {
    // 3.18 um (a radius typed in mm meaning um): below the 10 um the model can describe.
    const std::string slip = write_file(scratch() / "geo/slip.toml", small_case(shipped_line(), "", "radius_mm = 0.00318\n"));
    const InputError r = refusal([&] { input::load_dem_case(slip); });
    BOOST_TEST(r.source() == slip);
    BOOST_TEST(r.key() == "species[0].radius_mm");
    BOOST_TEST(std::stod(r.value()) == 0.00318, boost::test_tools::tolerance(1e-12));  // mm -> m -> mm round trip
    // A baffle section shorter than one particle diameter (3.18 mm here).
    for (const char* h : {"1e-9", "3.1"}) {
        const std::string f = write_file(scratch() / "geo/baffle.toml", small_case(shipped_line(), std::string("[charger]\nbaffle_height_mm = ") + h + "\n"));
        const InputError b = refusal([&] { input::load_dem_case(f); });
        BOOST_TEST(b.key() == "charger.baffle_height_mm", h);
    }
    const std::string ok = write_file(scratch() / "geo/ok.toml", small_case(shipped_line(), "[charger]\nbaffle_height_mm = 3.2\n"));
    BOOST_CHECK_NO_THROW(input::load_dem_case(ok));
    const std::string thin = write_file(scratch() / "geo/thin.toml", small_case(shipped_line(), "[charger]\nbaffle_thickness_mm = 1e-9\n"));
    BOOST_TEST(refusal([&] { input::load_dem_case(thin); }).key() == "charger.baffle_thickness_mm");
}

BOOST_AUTO_TEST_CASE(a_rigid_particle_is_refused_at_load_by_its_materials_file_and_key) {
    std::ifstream in(shipped_materials);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string key = "[material.PTFE]";
    const std::size_t at = text.find("youngs_modulus_Pa", text.find(key));
    BOOST_REQUIRE(at != std::string::npos);
    text.replace(at, text.find('\n', at) - at, "youngs_modulus_Pa = inf");
    const std::string mats = write_file(scratch() / "rigid/materials.toml", text);
    const std::string file = write_file(scratch() / "rigid/case.toml", small_case("materials = \"materials.toml\""));
    const InputError e = refusal([&] { input::load_dem_case(file); });
    BOOST_TEST(e.source() == mats);
    BOOST_TEST(e.key() == "material.PTFE.youngs_modulus_Pa");
    BOOST_TEST(e.value() == "inf");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(case_materials)

BOOST_AUTO_TEST_CASE(a_case_without_materials_names_itself_and_the_key) {
    // A sample copied into a folder with no materials.toml beside it (or above it).
    const std::string file = write_file(scratch() / "copy/samples/mine.toml", small_case(""));
    const InputError e = refusal([&] { input::load_dem_case(file); });
    BOOST_TEST(e.source() == file);
    BOOST_TEST(e.key() == "case.materials");
    // The command's materials file, chosen by the user, is the one it reads.
    const model::DemCase c = input::load_dem_case(file, {shipped_materials, true, "--materials"});
    BOOST_TEST(c.materials_path == shipped_materials);
}

BOOST_AUTO_TEST_CASE(materials_cases_and_tribo_cases_point_a_case_at_a_materials_file) {
    // Each run is refused by the step budget (--dt-s) after the case loaded: the case found its
    // materials, and no run starts.
    const std::string file = write_file(scratch() / "copy2/samples/mine.toml", small_case("", "[run]\nmax_time_s = 5\n"));
    const std::string run = " dem " + file + " --out " + (scratch() / "copy2/out").string() + " --quiet --dt-s 1e-300";
    refused_option("--materials " + shipped_materials + run, "--dt-s", "1e-300");
    refused_option("--cases " + cases_dir + run, "--dt-s", "1e-300");
    refused(run.substr(1), "command line", "--dt-s", "1e-300", "TRIBO_CASES=" + cases_dir);
    // With none of them: the program's own materials file (the source tree's), as every command's.
    refused_option(run.substr(1), "--dt-s", "1e-300");
    // A case that names its own file and --materials naming another: refused, not one of them ignored.
    write_file(scratch() / "copy2/other/materials.toml", "");
    const std::string named = write_file(scratch() / "copy2/other/named.toml", small_case("materials = \"materials.toml\""));
    refused("--materials " + shipped_materials + " dem " + named + " --out " + (scratch() / "copy2/out").string(), named,
            "case.materials", "materials.toml");
    BOOST_TEST(!fs::exists(scratch() / "copy2/out"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(verify_options)

BOOST_AUTO_TEST_CASE(every_out_of_range_option_is_refused_by_its_own_name_and_value) {
    // A partner radius given is the partner's: 0 is not "the particle's radius", and a wall has none.
    refused_option("verify normal --partner PTFE --partner-radius-mm 0", "--partner-radius-mm", "0");
    refused_option("verify normal --partner-radius-mm 2", "--partner-radius-mm", "2");
    // The materials file's ranges: restitution [0.01, 1], friction [0, 10].
    refused_option("verify normal --restitution 1e-6", "--restitution", "1e-6");
    refused_option("verify normal --friction 1e300", "--friction", "1e300");
    // Radii from 0.01 mm to 1 m.
    refused_option("verify normal --radius-mm 1e9", "--radius-mm", "1e9");
    refused_option("verify timestep --radius-mm 1e-300", "--radius-mm", "1e-300");
    // The option that named the material, not --particle.
    refused_option("verify timestep --materials-list Nope", "--materials-list", "Nope");
    refused_option("verify timestep --tolerance 5", "--tolerance", "5");
    refused_option("verify timestep --tolerance 1e-300", "--tolerance", "1e-300");  // ran for hours
    // The value as typed, not as converted.
    refused_option("verify convergence --phase 1.5", "--phase", "1.5");
    refused_option("verify apparatus --pp-drop-height-m 1e-300", "--pp-drop-height-m", "1e-300");
    refused_option("verify apparatus --dt-s 1", "--dt-s", "1");
    refused_option("verify apparatus --dt-s 1e-300", "--dt-s", "1e-300");
    // A quasi-static contact at 1e300 m/s (CVODE failed inside, blamed on "collision").
    refused_option("verify oblique --normal-speed-m-s 1 --tangential-speed-m-s 1e300", "--tangential-speed-m-s", "1e300");
    refused_option("verify oblique --partner PTFE --partner-spin-rad-s 1e9", "--partner-spin-rad-s", "1e9");
}

BOOST_AUTO_TEST_CASE(a_csv_or_golden_folder_that_cannot_be_written_is_refused_first) {
    const std::string dir = (scratch() / "csv-folder").string();
    fs::create_directories(dir);
    refused_option("verify normal --csv " + dir, "--csv", dir);
    refused_option("verify normal --csv " + dir + "/missing/x.csv", "--csv", dir + "/missing/x.csv");
    BOOST_TEST(fs::is_empty(dir));
    refused_option("verify golden --write " + dir + "/missing", "--write", dir + "/missing");
}

BOOST_AUTO_TEST_CASE(values_at_the_ends_of_the_ranges_run) {
    for (const char* args : {"verify normal --partner PTFE --partner-radius-mm 2", "verify normal --restitution 0.01",
                                    "verify normal --friction 10", "verify oblique --normal-speed-m-s 1 --tangential-speed-m-s 1000"}) {
        const test::TriboRun r = run_bounded("", args);
        BOOST_TEST(r.exit_code == 0, "tribo " << args << "\n" << r.output);
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shipped_cases)

// Every shipped case, and every sample under every shipped overlay of declared inputs, loads and
// passes the run-start check of its time step (the same call as `tribo dem`), with its step
// estimate under the budget.
BOOST_AUTO_TEST_CASE(every_shipped_case_loads_and_fits_the_step_budget) {
    std::vector<model::DemCase> all;
    for (const auto& entry : fs::recursive_directory_iterator(cases_dir)) {
        const fs::path p = entry.path();
        if (p.extension() != ".toml" || p.string().find("/dem-results/") != std::string::npos) continue;
        std::ifstream in(p);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find("[case]") == std::string::npos) continue;  // materials, declarations, overlays
        BOOST_TEST_CONTEXT(p.string()) { BOOST_CHECK_NO_THROW(all.push_back(input::load_dem_case(p.string()))); }
    }
    BOOST_TEST(all.size() >= 20u);  // 16 samples, the sweep, the mechanics cases, the predictor, the scale case
    const model::DeclaredInputs decl = input::load_declared_inputs(cases_dir + "/unpublished.toml");
    // (cases/fits holds partial overlays that a fit completes with its fitted values.)
    for (const char* dir : {"/alternatives"})
        for (const auto& entry : fs::directory_iterator(cases_dir + dir)) {
            const input::InputOverlay o = input::load_input_overlay(entry.path().string(), decl);
            for (const std::string& f : study::sample_case_files(cases_dir))
                BOOST_TEST_CONTEXT(f << " with " << o.path) { BOOST_CHECK_NO_THROW(all.push_back(study::case_at(f, o.values, o.path))); }
        }
    double most = 0.0;
    std::string most_case;
    for (const model::DemCase& c : all) {
        const input::MaterialLibrary lib = input::case_library(c);
        const run::ChargerModel m = run::build_charger(c, lib);
        engine::EngineSettings settings;
        study::DemJobResult result;
        BOOST_TEST_CONTEXT(c.path) {
            BOOST_CHECK_NO_THROW(study::job_steps::choose_time_step(c, study::DemJobOptions{}, m, settings, result));
            const double steps = study::estimated_steps(c.run.max_time_s, settings.dt_s);
            BOOST_TEST(steps <= study::max_run_steps);
            if (steps > most) most = steps, most_case = c.path + " (" + c.name + ")";
        }
    }
    BOOST_TEST_MESSAGE("largest step estimate of a shipped case: " << most << ", " << most_case);
}

BOOST_AUTO_TEST_SUITE_END()

// A length typed in the wrong unit (mm read as um: 1e-3 of the value; m read as mm: 1e3 of it)
// in the small case: each is refused by its own key, before any run.
BOOST_AUTO_TEST_SUITE(unit_slips)

BOOST_AUTO_TEST_CASE(a_length_in_the_wrong_unit_is_refused_by_its_key) {
    struct Slip {
        const char* table;  // "" for the species
        const char* key;
        const char* value;
        const char* refused_key;
    };
    const Slip slips[] = {
        {"", "radius_mm", "0.00159", "species[0].radius_mm"},          // below 0.01 mm
        {"", "radius_mm", "1590", "species[0].radius_mm"},             // wider than the channel
        {"charger", "baffle_height_mm", "0.045", "charger.baffle_height_mm"},  // under one diameter
        {"charger", "baffle_height_mm", "45000", "charger.baffle_height_mm"},  // 45 m: above 10 m
        {"charger", "baffle_thickness_mm", "0.001", "charger.baffle_thickness_mm"},
        {"charger", "tube_inner_diameter_mm", "0.019", "charger.baffle_thickness_mm"},  // the 1 mm baffle does not fit
        {"charger", "tube_inner_diameter_mm", "19000", "charger.tube_inner_diameter_mm"},
        {"charger", "inlet_height_above_baffle_mm", "0.01", "charger.inlet_height_above_baffle_mm"},
        {"charger", "collar_height_above_inlet_mm", "20000", "charger.collar_height_above_inlet_mm"},
    };
    for (const Slip& s : slips) {
        const std::string line = std::string(s.key) + " = " + s.value + "\n";
        const std::string text = *s.table ? small_case(shipped_line(), "[" + std::string(s.table) + "]\n" + line)
                                          : small_case(shipped_line(), "", line);
        const std::string f = write_file(scratch() / "slips/case.toml", text);
        const InputError e = refusal([&] { input::load_dem_case(f); });
        BOOST_TEST(e.source() == f, s.key << " = " << s.value);
        BOOST_TEST(e.key() == s.refused_key, s.key << " = " << s.value << ": " << e.what());
    }
}

BOOST_AUTO_TEST_SUITE_END()
