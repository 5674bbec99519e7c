// The declared unpublished inputs (cases/unpublished.toml): every shipped case takes its values
// from them and records them; a case's [inputs] value acts where its target lives; bad
// declarations and bad values get an InputError naming the file, the key and the value.
#define BOOST_TEST_MODULE unpublished
#include <boost/test/unit_test.hpp>

#include "dem/charging/charging_setup.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/input_error.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using tribo::InputError;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

// A scratch folder beside which the shipped materials and declarations are referenced by path.
struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("tribo-unpub-" + std::to_string(::getpid()));
    Scratch() { fs::create_directories(dir); }
    ~Scratch() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }
};

std::string case_text(const std::string& unpublished, const std::string& inputs) {
    return "[case]\nname = \"t\"\nseed = 1\nmaterials = \"" + cases_dir + "/materials.toml\"\nunpublished = \"" + unpublished +
           "\"\n[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 10\n[feed]\nrate_per_s = 46\n" + inputs;
}

const tribo::model::InputValue& value_of(const tribo::model::DemCase& c, const std::string& name) {
    for (const auto& v : c.inputs)
        if (v.name == name) return v;
    BOOST_FAIL("input " + name + " not recorded");
    return c.inputs.front();
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const std::string one_input = R"([[input]]
name = "stiff"
target = "material.PTFE.youngs_modulus_Pa"
unit = "Pa"
scale = "log"
low = LOW
high = HIGH
default_source = "test"
range_source = "test"
)";

std::string declaration(const std::string& low, const std::string& high) {
    std::string s = one_input;
    s.replace(s.find("LOW"), 3, low);
    s.replace(s.find("HIGH"), 4, high);
    return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(declared_inputs)

BOOST_AUTO_TEST_CASE(every_shipped_sample_records_every_declared_input) {
    // Each shipped sample names cases/unpublished.toml; its resolved case holds one value per
    // declared input, each inside its declared range (the loader refuses anything else).
    const auto decl = tribo::input::load_declared_inputs(cases_dir + "/unpublished.toml");
    BOOST_TEST(decl.inputs.size() >= 20u);  // moduli, 9 pairs x 2, feed, geometry, wall area, reading
    for (const auto& entry : fs::directory_iterator(cases_dir + "/samples")) {
        const auto c = tribo::input::load_dem_case(entry.path().string());
        // All but the hold-up count, which only a holdup feed has (the samples are fed by a stream).
        BOOST_TEST(c.inputs.size() == decl.inputs.size() - 1);
        const std::string resolved = tribo::input::resolved_toml(c);
        for (const auto& d : decl.inputs)
            BOOST_TEST(has(resolved, "\"" + d.name + "\" = ") == (d.target != "feed.target_holdup"), d.name);
    }
}

BOOST_AUTO_TEST_CASE(an_input_value_acts_where_its_target_lives) {
    Scratch s;
    const std::string decl = cases_dir + "/unpublished.toml";
    // A material input goes into the case's library (not into the materials file).
    const auto c = tribo::input::load_dem_case(s.write("a.toml", case_text(decl, "[inputs]\n\"youngs_modulus.PTFE\" = 2.5e9\n"
                                                                                 "feed_rate = 250\nwall_area_ratio = 0.5\n"
                                                                                 "shear_dashpot = \"never\"\n")));
    BOOST_TEST(value_of(c, "youngs_modulus.PTFE").value == 2.5e9);
    BOOST_TEST(value_of(c, "youngs_modulus.PTFE").origin == "case [inputs]");
    BOOST_TEST(tribo::input::case_library(c).material("PTFE").youngs_modulus_Pa == 2.5e9);
    BOOST_TEST(tribo::input::MaterialLibrary::load(c.materials_path).material("PTFE").youngs_modulus_Pa == 0.5e9);
    BOOST_TEST(c.feed.rate_per_s == 250.0);
    BOOST_TEST(c.charging.wall_area_ratio == 0.5);
    BOOST_TEST(c.contact.shear_dashpot == "never");
    // Without an [inputs] value: the materials file's value, named as such.
    BOOST_TEST(value_of(c, "friction.PTFE-Aluminium").origin == "materials file");
    BOOST_TEST(value_of(c, "wall_area_ratio").target == "charging.wall_area_ratio");
    // The resolved case (case.toml of a result) reads back as the same inputs, once its
    // provenance line is taken out.
    std::string resolved = tribo::input::resolved_toml(c);
    const auto at = resolved.find("source_file = ");
    resolved.erase(at, resolved.find('\n', at) + 1 - at);
    const auto back = tribo::input::load_dem_case(s.write("b.toml", resolved));
    BOOST_TEST(back.inputs.size() == c.inputs.size());
    for (std::size_t k = 0; k < c.inputs.size(); ++k) BOOST_TEST(back.inputs[k].value == c.inputs[k].value, c.inputs[k].name);
}

BOOST_AUTO_TEST_CASE(the_wall_area_ratio_and_a_material_factor_scale_exactly_that_materials_kappa_pw) {
    // Eq. 16: kappa_c,PW is proportional to 1/dA, so the area-consistent kappa is the table's
    // times dA_paper/dA_ours: the ratio for every species, times the factor of PA66 for PA66's.
    // Products of binary doubles by 0.5 and 2 are exact: equality, not a tolerance.
    const auto c = tribo::input::load_dem_case(cases_dir + "/samples/msms-lpa66-sptfe.toml");
    auto scaled = c;
    const auto decl = tribo::input::load_declared_inputs(c.unpublished_path);
    tribo::input::set_input(scaled, decl, "wall_area_ratio", 0.5, "test");
    tribo::input::set_input(scaled, decl, "wall_area_factor_PA66", 2.0, "test");
    BOOST_TEST(*tribo::input::case_value(scaled, "charging.wall_area_factor.PA66") == 2.0);
    BOOST_TEST(*tribo::input::case_value(c, "charging.wall_area_factor.PA66") == 1.0);  // the declared default
    const auto before = tribo::charging::load_channels(c), after = tribo::charging::load_channels(scaled);
    BOOST_REQUIRE(before.size() == after.size());
    int pa66 = 0, other = 0;
    for (std::size_t ch = 0; ch < before.size(); ++ch)
        for (std::size_t k = 0; k < c.species.size(); ++k) {
            const bool is_pa66 = c.species[k].material == "PA66";
            (is_pa66 ? pa66 : other) += 1;
            BOOST_TEST(after[ch].species[k].kappa_pw == before[ch].species[k].kappa_pw * (is_pa66 ? 1.0 : 0.5));
            BOOST_TEST(after[ch].species[k].kappa_pp_self == before[ch].species[k].kappa_pp_self);  // walls only
        }
    BOOST_TEST(pa66 > 0);
    BOOST_TEST(other > 0);
}

BOOST_AUTO_TEST_CASE(the_feed_mode_and_pp_kappa_readings_act_on_the_case) {
    // Readings are given by name in [inputs]; the default is what the case holds (plane, paper).
    Scratch s;
    const std::string decl = cases_dir + "/unpublished.toml";
    const auto plain = tribo::input::load_dem_case(s.write("plain.toml", case_text(decl, "")));
    BOOST_TEST(std::string(tribo::model::feed_mode_name(plain.feed.mode)) == "plane");
    BOOST_TEST(plain.charging.pp_kappa == "paper");
    BOOST_TEST(value_of(plain, "feed_mode").origin == "case file");
    const auto c = tribo::input::load_dem_case(
        s.write("c.toml", case_text(decl, "[inputs]\n\"feed_mode\" = \"region\"\n\"pp_kappa\" = \"area_consistent\"\n")));
    BOOST_TEST(std::string(tribo::model::feed_mode_name(c.feed.mode)) == "region");
    BOOST_TEST(c.charging.pp_kappa == "area_consistent");
    BOOST_TEST(value_of(c, "feed_mode").origin == "case [inputs]");
    // The resolved case records both and reads back as the same case.
    std::string resolved = tribo::input::resolved_toml(c);
    const auto at = resolved.find("source_file = ");
    resolved.erase(at, resolved.find('\n', at) + 1 - at);
    const auto back = tribo::input::load_dem_case(s.write("b.toml", resolved));
    BOOST_TEST(std::string(tribo::model::feed_mode_name(back.feed.mode)) == "region");
    BOOST_TEST(back.charging.pp_kappa == "area_consistent");
    // A hold-up feed needs its count, named; given, it is a whole number kept by the feed.
    const std::string holdup = s.write("h.toml", case_text(decl, "[inputs]\n\"feed_mode\" = \"holdup\"\n"));
    try {
        tribo::input::load_dem_case(holdup);
        BOOST_FAIL("a hold-up feed without target_holdup was accepted");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find(holdup) != std::string::npos, e.what());
        BOOST_TEST(std::string(e.what()).find("inputs.target_holdup") != std::string::npos, e.what());
    }
    const auto kept = tribo::input::load_dem_case(
        s.write("k.toml", case_text(decl, "[inputs]\n\"feed_mode\" = \"holdup\"\n\"target_holdup\" = 7.6\n")));
    BOOST_TEST(kept.feed.target_holdup == 8);  // rounded to a count
    BOOST_TEST(value_of(kept, "target_holdup").value == 8.0);
    // A plane case set to a hold-up feed by a study (tribo fit's fixed readings): the count is
    // recorded when set, and the feed keeps it.
    auto study = plain;
    tribo::input::set_input(study, tribo::input::load_declared_inputs(decl), "feed_mode", 2.0, "study");  // holdup
    tribo::input::set_input(study, tribo::input::load_declared_inputs(decl), "target_holdup", 5.0, "study");
    BOOST_TEST(study.feed.target_holdup == 5);
    BOOST_TEST(value_of(study, "target_holdup").origin == "study");
    tribo::input::validate(study, tribo::input::case_library(study));
    const std::string bad = s.write("x.toml", case_text(decl, "[inputs]\n\"pp_kappa\" = \"fitted\"\n"));
    try {
        tribo::input::load_dem_case(bad);
        BOOST_FAIL("an unknown reading was accepted");
    } catch (const InputError& e) {
        const std::string m = e.what();
        BOOST_TEST(m.find(bad) != std::string::npos, m);
        BOOST_TEST(m.find("inputs.pp_kappa") != std::string::npos, m);
        BOOST_TEST(m.find("fitted") != std::string::npos, m);
    }
}

BOOST_AUTO_TEST_CASE(an_input_file_gives_readings_by_name_and_no_ci_for_them) {
    // tribo fit --check and dem-results --inputs read readings by the name of their choice; the
    // value held is the choice's index, which set_input turns back into the case's reading.
    Scratch s;
    const auto decl = tribo::input::load_declared_inputs(cases_dir + "/unpublished.toml");
    const std::string ok = s.write("ok.toml", "[inputs]\n\"pp_kappa\" = \"area_consistent\"\n\"wall_area_ratio\" = 0.5\n");
    const auto o = tribo::input::load_input_overlay(ok, decl);
    BOOST_TEST(o.values.at("pp_kappa") == 1.0);  // the second choice of the declaration
    auto c = tribo::input::load_dem_case(cases_dir + "/samples/ssms-ptfe.toml");
    tribo::input::set_input(c, decl, "pp_kappa", o.values.at("pp_kappa"), ok);
    BOOST_TEST(c.charging.pp_kappa == "area_consistent");
    BOOST_TEST(value_of(c, "pp_kappa").origin == ok);
    for (const auto& [name, text, key] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"num.toml", "[inputs]\n\"pp_kappa\" = 1\n", "inputs.pp_kappa"},
             {"ci.toml", "[inputs]\n\"pp_kappa\" = \"paper\"\n[ci95_low]\n\"pp_kappa\" = \"paper\"\n", "ci95_low.pp_kappa"},
             {"choice.toml", "[inputs]\n\"feed_mode\" = \"drizzle\"\n", "inputs.feed_mode"}}) {
        const std::string f = s.write(name, text);
        try {
            tribo::input::load_input_overlay(f, decl);
            BOOST_FAIL(name + " was accepted");
        } catch (const InputError& e) {
            BOOST_TEST(std::string(e.what()).find(f) != std::string::npos, e.what());
            BOOST_TEST(std::string(e.what()).find(key) != std::string::npos, e.what());
        }
    }
    BOOST_CHECK_THROW(tribo::input::set_input(c, decl, "pp_kappa", 0.5, "test"), InputError);  // not a choice index
    BOOST_CHECK_THROW(tribo::input::set_input(c, decl, "pp_kappa", 2.0, "test"), InputError);  // two choices: 0 or 1
}

BOOST_AUTO_TEST_CASE(a_lower_collar_takes_the_default_feed_slab_with_it) {
    // The slab a due particle falls back to defaults to the whole collar (20 mm); the declared
    // collar range reaches down to 5 mm, where a slab left at 20 mm would stick out of the collar.
    auto c = tribo::input::load_dem_case(cases_dir + "/samples/ssms-ptfe.toml");
    BOOST_REQUIRE(c.feed.stream_height_m == c.charger.collar_height_above_inlet_m);
    const auto decl = tribo::input::load_declared_inputs(c.unpublished_path);
    tribo::input::set_input(c, decl, "collar_height", 5e-3, "test");
    BOOST_TEST(c.feed.stream_height_m == 5e-3);
    tribo::input::validate(c, tribo::input::case_library(c));  // throws if the slab were taller than the collar
    // A slab the case set itself below the collar stays where it was.
    c.feed.stream_height_m = 2e-3;
    tribo::input::set_input(c, decl, "collar_height", 30e-3, "test");
    BOOST_TEST(c.feed.stream_height_m == 2e-3);
}

BOOST_AUTO_TEST_CASE(bad_inputs_name_the_file_the_key_and_the_value) {
    Scratch s;
    const std::string decl = cases_dir + "/unpublished.toml";
    // An unknown input name in a case.
    const std::string unknown = s.write("u.toml", case_text(decl, "[inputs]\nno_such_input = 3\n"));
    std::string e = error_of([&] { tribo::input::load_dem_case(unknown); });
    BOOST_TEST(has(e, unknown));
    BOOST_TEST(has(e, "inputs.no_such_input"));
    BOOST_TEST(has(e, "3"));
    // A value outside its declared range.
    const std::string outside = s.write("o.toml", case_text(decl, "[inputs]\nfeed_rate = 5000\n"));
    e = error_of([&] { tribo::input::load_dem_case(outside); });
    BOOST_TEST(has(e, outside));
    BOOST_TEST(has(e, "inputs.feed_rate"));
    BOOST_TEST(has(e, "5000"));
    // A reading given a name it does not have.
    const std::string reading = s.write("r.toml", case_text(decl, "[inputs]\nshear_dashpot = \"sometimes\"\n"));
    e = error_of([&] { tribo::input::load_dem_case(reading); });
    BOOST_TEST(has(e, "inputs.shear_dashpot"));
    BOOST_TEST(has(e, "sometimes"));
    // A range with low > high.
    const std::string inverted = s.write("d1.toml", declaration("5e9", "1e9"));
    e = error_of([&] { tribo::input::load_declared_inputs(inverted); });
    BOOST_TEST(has(e, inverted));
    BOOST_TEST(has(e, "input[0].low"));
    BOOST_TEST(has(e, "5000000000"));
    // A log range that is not positive.
    const std::string nonpositive = s.write("d2.toml", declaration("0", "1e9"));
    e = error_of([&] { tribo::input::load_declared_inputs(nonpositive); });
    BOOST_TEST(has(e, "input[0].low"));
    // A library value outside the declared range: the declaration and the data disagree.
    const std::string narrow = s.write("d3.toml", declaration("1e9", "2e9"));
    e = error_of([&] { tribo::input::load_dem_case(s.write("n.toml", case_text(narrow, ""))); });
    BOOST_TEST(has(e, narrow));
    BOOST_TEST(has(e, "stiff"));
    BOOST_TEST(has(e, "500000000"));
    // An unknown target.
    std::string bad_target = declaration("1e8", "1e10");
    bad_target.replace(bad_target.find("material.PTFE.youngs_modulus_Pa"), 31, "material.PTFE.colour");
    const std::string target = s.write("d4.toml", bad_target);
    e = error_of([&] { tribo::input::load_declared_inputs(target); });
    BOOST_TEST(has(e, "input[0].target"));
    BOOST_TEST(has(e, "material.PTFE.colour"));
    // [inputs] without a declaration file.
    const std::string orphan =
        s.write("p.toml", "[case]\nname = \"t\"\nseed = 1\nmaterials = \"" + cases_dir +
                              "/materials.toml\"\n[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 10\n[inputs]\nfeed_rate = 50\n");
    e = error_of([&] { tribo::input::load_dem_case(orphan); });
    BOOST_TEST(has(e, "inputs.feed_rate"));
}

BOOST_AUTO_TEST_SUITE_END()
