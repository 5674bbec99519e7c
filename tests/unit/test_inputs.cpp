// Bad input gets a clear error naming the file (or option), the key and the value, and a
// non-zero exit; good input loads. Runs the materials loader directly and the tribo program.
#define BOOST_TEST_MODULE inputs
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"

#include "input/material_library.h"
#include "model/input_error.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
using tribo::InputError;
using tribo::input::MaterialLibrary;

namespace {

const std::string shipped = std::string(TRIBO_TEST_CASES_DIR) + "/materials.toml";

std::string write_temp(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("tribo-test-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(p) << text;
    return p.string();
}

const std::string good_material = R"(
[material.A]
youngs_modulus_Pa = 1e9
poisson_ratio = 0.3
density_kg_m3 = 1000
friction = 0.4
[material.B]
youngs_modulus_Pa = 2e9
poisson_ratio = 0.3
density_kg_m3 = 1000
friction = 0.2
)";

// Loads `text` and returns the error message (empty if it loaded).
std::string load_error(const std::string& text) {
    const std::string path = write_temp("m.toml", text);
    try {
        MaterialLibrary::load(path);
    } catch (const InputError& e) {
        fs::remove(path);
        return e.what();
    }
    fs::remove(path);
    return "";
}

using tribo::test::contains;
using tribo::test::run_tribo;
using Run = tribo::test::TriboRun;

}  // namespace

BOOST_AUTO_TEST_SUITE(material_file)

BOOST_AUTO_TEST_CASE(shipped_materials_load_and_every_pair_resolves) {
    const MaterialLibrary lib = MaterialLibrary::load(shipped);
    for (const char* polymer : {"PTFE", "PA66", "PVC"}) {
        BOOST_TEST(lib.material(polymer).poisson_ratio < 0.5);
        const auto wall = lib.pair(polymer, "Aluminium");
        BOOST_TEST(wall.restitution > 0.0);
        for (const char* other : {"PTFE", "PA66", "PVC"}) {
            const auto pp = lib.pair(polymer, other);
            BOOST_TEST(pp.friction >= 0.0);
            // The pair table is symmetric.
            BOOST_TEST(pp.restitution == lib.pair(other, polymer).restitution);
        }
    }
}

BOOST_AUTO_TEST_CASE(unknown_key_names_file_key_and_value) {
    const std::string msg = load_error(good_material + "colour = \"red\"\n");
    BOOST_TEST(contains(msg, "m.toml"));
    BOOST_TEST(contains(msg, "colour"));
    BOOST_TEST(contains(msg, "red"));
}

BOOST_AUTO_TEST_CASE(poisson_ratio_of_one_half_is_rejected) {
    const std::string msg = load_error("[material.X]\nyoungs_modulus_Pa = 1e9\npoisson_ratio = 0.5\ndensity_kg_m3 = 1000\n");
    BOOST_TEST(contains(msg, "material.X.poisson_ratio"));
    BOOST_TEST(contains(msg, "0.5"));
}

BOOST_AUTO_TEST_CASE(missing_and_non_numeric_values) {
    BOOST_TEST(contains(load_error("[material.X]\nyoungs_modulus_Pa = 1e9\npoisson_ratio = 0.3\n"), "material.X.density_kg_m3"));
    const std::string msg = load_error("[material.X]\nyoungs_modulus_Pa = \"soft\"\npoisson_ratio = 0.3\ndensity_kg_m3 = 1\n");
    BOOST_TEST(contains(msg, "youngs_modulus_Pa"));
    BOOST_TEST(contains(msg, "soft"));
}

BOOST_AUTO_TEST_CASE(pair_with_unknown_material) {
    const std::string msg = load_error(good_material + "[[pair]]\nmaterials = [\"A\", \"Gold\"]\nrestitution = 0.5\n");
    BOOST_TEST(contains(msg, "pair[0].materials"));
    BOOST_TEST(contains(msg, "Gold"));
}

BOOST_AUTO_TEST_CASE(pair_without_entry_is_an_error_never_a_mixing_rule) {
    const std::string path = write_temp("p.toml", good_material);
    const MaterialLibrary lib = MaterialLibrary::load(path);
    BOOST_CHECK_THROW(lib.pair("A", "B"), InputError);
    fs::remove(path);
}

BOOST_AUTO_TEST_CASE(friction_falls_back_to_the_minimum) {
    const std::string path = write_temp("f.toml", good_material + "[[pair]]\nmaterials = [\"A\", \"B\"]\nrestitution = 0.5\n");
    const MaterialLibrary lib = MaterialLibrary::load(path);
    BOOST_TEST(lib.pair("B", "A").friction == 0.2);  // paper Eq. 5: mu = min(mu_i, mu_j)
    fs::remove(path);
}

BOOST_AUTO_TEST_CASE(missing_file) {
    BOOST_CHECK_THROW(MaterialLibrary::load("/nonexistent/materials.toml"), InputError);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command_line)

BOOST_AUTO_TEST_CASE(good_command_succeeds) {
    const Run r = run_tribo("verify normal --radius-mm 1.59 --speed-m-s 1");
    BOOST_TEST(r.exit_code == 0);
    BOOST_TEST(contains(r.output, "delta_max"));
}

BOOST_AUTO_TEST_CASE(every_subcommand_has_help) {
    for (const char* cmd : {"", "verify", "verify normal", "verify oblique", "verify convergence", "verify timestep",
                            "verify apparatus", "paper"}) {
        const Run r = run_tribo(std::string(cmd) + " --help");
        BOOST_TEST(r.exit_code == 0, "tribo " << cmd << " --help");
        BOOST_TEST(contains(r.output, "Usage"));
    }
}

BOOST_AUTO_TEST_CASE(negative_radius) {
    const Run r = run_tribo("verify normal --radius-mm -1");
    BOOST_TEST(r.exit_code != 0);
    BOOST_TEST(contains(r.output, "--radius-mm"));
    BOOST_TEST(contains(r.output, "-1"));
}

BOOST_AUTO_TEST_CASE(poisson_ratio_inline) {
    const Run r = run_tribo("verify normal --particle Y=1e9,nu=0.5,rho=1000 --restitution 0.5 --friction 0.3");
    BOOST_TEST(r.exit_code != 0);
    BOOST_TEST(contains(r.output, "nu"));
    BOOST_TEST(contains(r.output, "0.5"));
}

BOOST_AUTO_TEST_CASE(unknown_material) {
    const Run r = run_tribo("verify oblique --particle Unobtainium");
    BOOST_TEST(r.exit_code != 0);
    BOOST_TEST(contains(r.output, "--particle"));
    BOOST_TEST(contains(r.output, "Unobtainium"));
}

BOOST_AUTO_TEST_CASE(non_numeric_value) {
    const Run r = run_tribo("verify normal --speed-m-s fast");
    BOOST_TEST(r.exit_code != 0);
    BOOST_TEST(contains(r.output, "--speed-m-s"));
    BOOST_TEST(contains(r.output, "fast"));
}

BOOST_AUTO_TEST_CASE(unwritable_output_leaves_nothing) {
    const fs::path parent = fs::temp_directory_path() / ("tribo-ro-" + std::to_string(::getpid()));
    fs::create_directories(parent);
    fs::permissions(parent, fs::perms::owner_read | fs::perms::owner_exec);
    const Run r = run_tribo("paper --quiet --out " + (parent / "out").string());
    const bool is_root = ::geteuid() == 0;  // root ignores permission bits: then the run may succeed
    if (!is_root) {
        BOOST_TEST(r.exit_code != 0);
        BOOST_TEST(contains(r.output, (parent / "out").string()));
        BOOST_TEST(!fs::exists(parent / "out"));
    }
    fs::permissions(parent, fs::perms::owner_all);
    fs::remove_all(parent);
    // A path under a regular file cannot be created by anyone, root included.
    const std::string file = write_temp("plain-file", "x");
    const Run r2 = run_tribo("paper --quiet --out " + file + "/out");
    BOOST_TEST(r2.exit_code != 0);
    BOOST_TEST(contains(r2.output, file + "/out"));
    BOOST_TEST(fs::is_regular_file(file));
    fs::remove(file);
}

BOOST_AUTO_TEST_SUITE_END()
