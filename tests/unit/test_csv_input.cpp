// Strict reading of every CSV tribo reads: the number parser, the CSV reader (BOM, CRLF, header,
// cells), the paper's and charging parameter tables, and the DEM result files of the reduced
// model. Each refusal is asserted on the InputError's source (the file), key (row and column)
// and value (the cell), not on prose; one test runs the real executable for the exit code.
#define BOOST_TEST_MODULE csv_input
#include <boost/test/unit_test.hpp>

#include "dem/charging/charging_setup.h"
#include "input/csv_formats.h"
#include "input/csv_table.h"
#include "input/dem_case.h"
#include "input/number_parse.h"
#include "model/input_error.h"
#include "reduced/dem_files.h"
#include "reduced/dem_statistics.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace tribo;
namespace fs = std::filesystem;

namespace {
const std::string cases_dir = TRIBO_TEST_CASES_DIR;
const std::string shipped_run = cases_dir + "/dem-results/samples/ssss-ptfe-1.59-baffle";

struct TempDir {
    fs::path p;
    explicit TempDir(const std::string& tag) : p(fs::temp_directory_path() / ("tribo-csv-" + tag + "-" + std::to_string(::getpid()))) {
        fs::remove_all(p);
        fs::create_directories(p);
    }
    ~TempDir() { fs::remove_all(p); }
    std::string file(const std::string& name, const std::string& text) const {
        std::ofstream(p / name, std::ios::binary) << text;
        return (p / name).string();
    }
};

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The InputError `f` throws; fails the test if it throws none.
InputError error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    BOOST_FAIL("expected an InputError");
    throw;  // not reached
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Asserts the error names the file, a key containing every part of `key_parts` and the cell.
void check_error(const InputError& e, const std::string& file, const std::vector<std::string>& key_parts, const std::string& value) {
    BOOST_TEST(e.source() == file);
    for (const auto& k : key_parts) BOOST_TEST(contains(e.key(), k), "key '" << e.key() << "' lacks '" << k << "'");
    BOOST_TEST(e.value() == value);
}

model::DemCase ptfe_case() { return input::load_dem_case(cases_dir + "/samples/ssss-ptfe-1.59.toml"); }

// A copy of the shipped run with one file replaced.
void copy_run(const TempDir& d) {
    for (const char* f : {"particles.csv", "contact_stats.csv", "dA_distribution.csv", "summary.csv"})
        fs::copy_file(fs::path(shipped_run) / f, d.p / f, fs::copy_options::overwrite_existing);
}

const std::string stats_header = "species,partner,t_since_entry_lo_s,t_since_entry_hi_s,exposure_particle_s,events,rate_per_s\n";
}  // namespace

BOOST_AUTO_TEST_SUITE(number_parsing)

BOOST_AUTO_TEST_CASE(decimal_numbers_whole_cell) {
    BOOST_TEST(*input::parse_number("1.5e-3") == 1.5e-3);
    BOOST_TEST(*input::parse_number("  -2.25\t") == -2.25);
    BOOST_TEST(*input::parse_number("+3") == 3.0);
    BOOST_TEST(*input::parse_number(".5") == 0.5);
    BOOST_TEST(*input::parse_number("7.") == 7.0);
    for (const char* bad : {"", " ", "0x10", "0X1p3", "1.5m", "1e", "--1", "+-1", "++1", "+", "1 2", "abc", "1e400"})
        BOOST_TEST(!input::parse_number(bad).has_value(), "'" << bad << "' must not parse");
}

BOOST_AUTO_TEST_CASE(nan_and_inf_parse_but_are_not_finite_numbers) {
    BOOST_TEST(std::isnan(*input::parse_number("nan")));
    BOOST_TEST(std::isinf(*input::parse_number("-inf")));
    BOOST_TEST(input::spells_nan("NaN"));
    BOOST_TEST(!input::spells_nan("inf"));
    for (const char* bad : {"nan", "-nan", "inf", "-inf", "Infinity"}) {
        const InputError e = error_of([&] { input::finite_number(bad, "f.csv", "k"); });
        check_error(e, "f.csv", {"k"}, bad);
        BOOST_TEST(contains(e.what(), "not finite"));
    }
    const InputError e = error_of([] { input::finite_number("0x10", "f.csv", "k"); });
    check_error(e, "f.csv", {"k"}, "0x10");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(csv_reading)

BOOST_AUTO_TEST_CASE(bom_and_crlf_read_as_the_clean_file) {
    const std::string clean = "# comment\nname,x_m,n\nA,1.5,2\nB, -2e-3 ,0\n";
    std::string crlf;
    for (char ch : clean) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    for (const std::string& variant : {"\xEF\xBB\xBF" + clean, crlf, "\xEF\xBB\xBF" + crlf}) {
        const input::CsvTable a = input::CsvTable::parse(clean, "clean.csv"), b = input::CsvTable::parse(variant, "v.csv");
        BOOST_TEST(b.columns() == a.columns());  // the header is a header, not a comment or "\xEF\xBB\xBFname"
        BOOST_REQUIRE(b.rows() == a.rows());
        for (std::size_t k = 0; k < a.rows(); ++k) {
            BOOST_TEST(b.text(k, "name") == a.text(k, "name"));
            BOOST_TEST(b.number(k, "x_m") == a.number(k, "x_m"));
            BOOST_TEST(b.count(k, "n") == a.count(k, "n"));
        }
    }
}

BOOST_AUTO_TEST_CASE(a_bom_before_a_comment_leaves_it_a_comment) {
    const input::CsvTable t = input::CsvTable::parse("\xEF\xBB\xBF# note\nx\n1\n", "t.csv");
    BOOST_TEST(t.columns() == std::vector<std::string>{"x"});
    BOOST_TEST(t.rows() == 1u);
}

BOOST_AUTO_TEST_CASE(bad_cells_name_file_row_column_and_cell) {
    const input::CsvTable t = input::CsvTable::parse("# c\nx_m,n\n1,2\nnan,2.5\n0x10,-1\n", "t.csv");
    check_error(error_of([&] { t.number(1, "x_m"); }), "t.csv", {"row 2", "line 4", "x_m"}, "nan");
    check_error(error_of([&] { t.number(2, "x_m"); }), "t.csv", {"row 3", "line 5", "x_m"}, "0x10");
    check_error(error_of([&] { t.count(1, "n"); }), "t.csv", {"row 2", "n"}, "2.5");
    check_error(error_of([&] { t.count(2, "n"); }), "t.csv", {"row 3", "n"}, "-1");
    check_error(error_of([&] { t.number(2, "n", input::range::non_negative); }), "t.csv", {"row 3", "n"}, "-1");
    check_error(error_of([&] { t.check({input::number_column("x_m", input::range::finite)}); }), "t.csv", {"row 2", "x_m"}, "nan");
    BOOST_TEST(error_of([&] { t.text(0, "y"); }).key() == "column y");
}

BOOST_AUTO_TEST_CASE(malformed_files_are_refused) {
    check_error(error_of([] { input::CsvTable::parse("# only comments\n\n", "e.csv"); }), "e.csv", {"(header)"}, "");
    check_error(error_of([] { input::CsvTable::parse("a,b,a\n1,2,3\n", "d.csv"); }), "d.csv", {"line 1", "header"}, "a");
    check_error(error_of([] { input::CsvTable::parse("a,,b\n", "d.csv"); }), "d.csv", {"line 1", "header"}, "a,,b");
    check_error(error_of([] { input::CsvTable::parse("a,b\n1,2,3\n", "w.csv"); }), "w.csv", {"line 2"}, "1,2,3");
    check_error(error_of([] { input::CsvTable::parse("a,b\n\"1,5\",2\n", "q.csv"); }), "q.csv", {"line 2"}, "\"1");
    const input::CsvTable header_only = input::CsvTable::parse("a,b\n", "h.csv");
    check_error(error_of([&] { header_only.require_rows("something"); }), "h.csv", {"(rows)"}, "");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(paper_tables)

BOOST_AUTO_TEST_CASE(shipped_tables_load) {
    BOOST_TEST(input::load_species_parameters(cases_dir + "/paper/species_params.csv").rows() > 0u);
    BOOST_TEST(input::load_pair_parameters(cases_dir + "/paper/pair_params.csv").rows() > 0u);
    BOOST_TEST(input::load_saturation_charges(cases_dir + "/paper/saturation_charge.csv").rows() > 0u);
    BOOST_TEST(input::load_sigma_sat_theory(cases_dir + "/paper/sigma_sat_theory.csv").rows() > 0u);
    BOOST_TEST(input::load_experiments(cases_dir + "/paper/experiments.csv").rows() > 0u);
}

BOOST_AUTO_TEST_CASE(bad_species_parameters) {
    TempDir d("species");
    const std::string head = "material,radius_mm,kappa_pp_self_avg,kappa_pw_avg,gamma_pw_avg,q0_avg_C\n";
    std::string f = d.file("nan.csv", head + "PTFE,1.59,2736.93,14.265,nan,-1.98e-12\n");
    check_error(error_of([&] { input::load_species_parameters(f); }), f, {"row 1", "gamma_pw_avg"}, "nan");
    f = d.file("radius.csv", head + "PTFE,1.59,2736.93,14.265,-1.88e6,-1.98e-12\nPA66,0,1,1,1,0\n");
    check_error(error_of([&] { input::load_species_parameters(f); }), f, {"row 2", "radius_mm"}, "0");
    f = d.file("kappa.csv", head + "PTFE,1.59,2736.93,-14.265,-1.88e6,-1.98e-12\n");
    check_error(error_of([&] { input::load_species_parameters(f); }), f, {"row 1", "kappa_pw_avg"}, "-14.265");
    f = d.file("hex.csv", head + "PTFE,1.59,0x10,14.265,-1.88e6,-1.98e-12\n");
    check_error(error_of([&] { input::load_species_parameters(f); }), f, {"row 1", "kappa_pp_self_avg"}, "0x10");
    f = d.file("empty.csv", head);
    check_error(error_of([&] { input::load_species_parameters(f); }), f, {"(rows)"}, "");
    // Through load_channels, as a case's [charging] reads it.
    model::DemCase c = ptfe_case();
    c.charging.species_parameters = d.file("inf.csv", head + "PTFE,1.59,inf,14.265,-1.88e6,-1.98e-12\n");
    check_error(error_of([&] { charging::load_channels(c); }), c.charging.species_parameters, {"row 1", "kappa_pp_self_avg"}, "inf");
}

BOOST_AUTO_TEST_CASE(bad_pair_parameters_and_experiments) {
    TempDir d("pairs");
    std::string f = d.file("p.csv", "material_a,radius_a_mm,material_b,radius_b_mm,kappa_pp_avg,gamma_pp_avg,source\n"
                                    "PTFE,1.98,PA66,-0.794,5.3,-1.5e6,Table 5\n");
    check_error(error_of([&] { input::load_pair_parameters(f); }), f, {"row 1", "radius_b_mm"}, "-0.794");
    f = d.file("x.csv", "case_id,condition,bulk_charge_C,ci95_C,source\nssms-ptfe,baffle,-1.93e-9,-2.61e-9,Table 9\n");
    check_error(error_of([&] { input::load_experiments(f); }), f, {"row 1", "ci95_C"}, "-2.61e-9");
    f = d.file("s.csv", "group,row,radius_mm,sigma_sat_C_per_m2,same_or_wall\nPTFE,PTFE,0.794,3.08e-5,maybe\n");
    check_error(error_of([&] { input::load_sigma_sat_theory(f); }), f, {"row 1", "same_or_wall"}, "maybe");
    f = d.file("q.csv", "cup,particle,radius_mm,qsat_avg_C,ci95_C\nPTFE,PTFE,3.18,1.68e-9 C,1e-10\n");
    check_error(error_of([&] { input::load_saturation_charges(f); }), f, {"row 1", "qsat_avg_C"}, "1.68e-9 C");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(dem_files)

BOOST_AUTO_TEST_CASE(header_only_or_garbage_contact_stats_are_refused) {
    const model::DemCase c = ptfe_case();
    TempDir d("stats");
    copy_run(d);
    const std::string f = d.file("contact_stats.csv", "# no rows\n" + stats_header);
    check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f, {"(rows)"}, "");
    d.file("contact_stats.csv", "this is not a statistics file\n");
    check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f, {"(rows)"}, "");
    d.file("contact_stats.csv", "species,partner\nPTFE-1.59,wall\n");
    BOOST_TEST(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }).key() == "column t_since_entry_lo_s");
    // Only the all-times row: the species has no rates per bin.
    d.file("contact_stats.csv", stats_header + "PTFE-1.59,wall,0.0000,inf,1.0,3,3.0\n");
    check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f, {"species"}, "PTFE-1.59");
}

BOOST_AUTO_TEST_CASE(bad_cells_of_contact_stats) {
    const model::DemCase c = ptfe_case();
    TempDir d("cells");
    copy_run(d);
    const std::string good = "PTFE-1.59,wall,0.0000,0.0200,6.0,66,1.1e+01\n";
    struct Bad {
        std::string row, column, cell;
    };
    const std::vector<Bad> bad = {
        {"PTFE-1.59,wall,0.0000,0.0200,6.0,66,nan\n", "rate_per_s", "nan"},
        {"PTFE-1.59,wall,0.0000,0.0200,6.0,66,0x10\n", "rate_per_s", "0x10"},
        {"PTFE-1.59,wall,0.0000,0.0200,6.0,66,inf\n", "rate_per_s", "inf"},
        {"PTFE-1.59,wall,0.0000,0.0200,6.0,66,-1\n", "rate_per_s", "-1"},
        {"PTFE-1.59,wall,0.0000,0.0200,6.0,66,\n", "rate_per_s", ""},  // empty although exposed
        {"PTFE-1.59,wall,0.0000,0.0200,-6.0,66,1\n", "exposure_particle_s", "-6.0"},
        {"PTFE-1.59,wall,0.0000,0.0200,6.0,6.5,1\n", "events", "6.5"},
        {"PTFE-1.59,wall,-0.02,0.0000,6.0,66,1\n", "t_since_entry_lo_s", "-0.02"},
        {"PTFE-1.59,wall,0.0200,0.0200,6.0,66,1\n", "t_since_entry_hi_s", "0.0200"},
        {"PTFE-1.59,wall,0.0000,nan,6.0,66,1\n", "t_since_entry_hi_s", "nan"},
        {"PTFE-1.59,wall,0.0200,inf,6.0,66,1\n", "t_since_entry_lo_s", "0.0200"},
        {"PTFE-1.59,ceiling,0.0000,0.0200,6.0,66,1\n", "partner", "ceiling"},
        {"PTFE-2,wall,0.0000,0.0200,6.0,66,1\n", "species", "PTFE-2"},
    };
    for (const Bad& b : bad) {
        const std::string f = d.file("contact_stats.csv", stats_header + good + b.row);
        BOOST_TEST_CONTEXT(b.row) check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f,
                                              {"row 2 (line 3)", b.column}, b.cell);
    }
}

BOOST_AUTO_TEST_CASE(bad_cells_of_particles_and_dA) {
    const model::DemCase c = ptfe_case();
    TempDir d("parts");
    copy_run(d);
    // The case's other two channels at the end of every line (every channel of the case is required).
    const std::string head = "id,species,t_insert_s,t_exit_s,residence_s,n_pw_contacts,dA_pw_m2,q_exit_avg_C,q_exit_min_C,q_exit_max_C\n";
    auto channels = [](const std::string& row) { return row.substr(0, row.size() - 1) + ",-1e-11,-1e-11\n"; };
    const std::string good = channels("0,PTFE-1.59,0.0,0.2,0.2,3,1e-8,-1e-11\n");
    struct Bad {
        std::string row, column, cell;
    };
    const std::vector<Bad> bad = {
        {"1,PTFE-1.59,-0.1,0.2,0.3,3,1e-8,-1e-11\n", "t_insert_s", "-0.1"},
        {"1,PTFE-1.59,0.1,,0.1,3,1e-8,-1e-11\n", "residence_s", "0.1"},
        {"1,PTFE-1.59,0.3,0.2,0.1,3,1e-8,-1e-11\n", "t_exit_s", "0.2"},
        {"1,PTFE-1.59,0.0,0.2,0,3,1e-8,-1e-11\n", "residence_s", "0"},
        {"1,PTFE-1.59,0.0,0.2,0.2,-3,1e-8,-1e-11\n", "n_pw_contacts", "-3"},
        {"1,PTFE-1.59,0.0,0.2,0.2,3,-1e-8,-1e-11\n", "dA_pw_m2", "-1e-8"},
        {"1,PTFE-1.59,0.0,0.2,0.2,3,1e-8,nan\n", "q_exit_avg_C", "nan"},
        {"1.5,PTFE-1.59,0.0,0.2,0.2,3,1e-8,-1e-11\n", "id", "1.5"},
    };
    for (const Bad& b : bad) {
        const std::string f = d.file("particles.csv", head + good + channels(b.row));
        BOOST_TEST_CONTEXT(b.row) check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f,
                                              {"row 2 (line 3)", b.column}, b.cell);
    }
    std::string f = d.file("particles.csv", head);
    check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f, {"(rows)"}, "");
    check_error(error_of([&] { reduced::read_dem_bulk(d.p.string(), c); }), f, {"(rows)"}, "");
    copy_run(d);
    const std::string dhead = "species,partner,events,level,dA_m2\n";
    f = d.file("dA_distribution.csv", dhead + "PTFE-1.59,wall,3,0.00,1e-9\nPTFE-1.59,wall,3,1.50,2e-9\n");
    check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f, {"row 2", "level"}, "1.50");
    f = d.file("dA_distribution.csv", dhead + "PTFE-1.59,wall,3,0.00,-1e-9\nPTFE-1.59,wall,3,1.00,2e-9\n");
    check_error(error_of([&] { reduced::read_dem_statistics(d.p.string(), c); }), f, {"row 1", "dA_m2"}, "-1e-9");
}

BOOST_AUTO_TEST_CASE(bom_and_crlf_statistics_read_as_the_shipped_ones) {
    const model::DemCase c = ptfe_case();
    TempDir d("bom");
    for (const char* name : {"particles.csv", "contact_stats.csv", "dA_distribution.csv"}) {
        std::string text = "\xEF\xBB\xBF";
        for (char ch : read_file(shipped_run + "/" + name)) text += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
        d.file(name, text);
    }
    // Exact equality: the same cells reach the same parser, so the numbers must be the same bits.
    const reduced::PopulationInput a = reduced::read_dem_statistics(shipped_run, c), b = reduced::read_dem_statistics(d.p.string(), c);
    BOOST_TEST(b.feed_time_s == a.feed_time_s);
    BOOST_TEST(b.feed_species == a.feed_species);
    BOOST_REQUIRE(b.species.size() == a.species.size());
    for (std::size_t s = 0; s < a.species.size(); ++s) {
        BOOST_TEST(b.species[s].residence_s == a.species[s].residence_s);
        BOOST_TEST(b.species[s].wall_rate_per_s == a.species[s].wall_rate_per_s);
        BOOST_TEST((b.species[s].pair_rate_per_s == a.species[s].pair_rate_per_s));
        BOOST_TEST(b.species[s].bin_s == a.species[s].bin_s);
        BOOST_TEST(b.species[s].wall_dA.quantiles() == a.species[s].wall_dA.quantiles());
    }
    BOOST_TEST(!a.species[0].wall_rate_per_s.empty());
    const reduced::DemBulk ba = reduced::read_dem_bulk(shipped_run, c), bb = reduced::read_dem_bulk(d.p.string(), c);
    BOOST_TEST(bb.bulk_exit_C == ba.bulk_exit_C);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(executable)

BOOST_AUTO_TEST_CASE(header_only_contact_stats_exit_2_naming_the_file) {
    TempDir d("exe");
    copy_run(d);
    fs::copy_file(fs::path(shipped_run) / "case.toml", d.p / "case.toml");
    d.file("contact_stats.csv", stats_header);
    const std::string err = (d.p / "stderr.txt").string();
    const std::string cmd = std::string(TRIBO_EXECUTABLE) + " reduced " + cases_dir + "/samples/ssss-ptfe-1.59.toml --dem " +
                            d.p.string() + " --replicates 2 > /dev/null 2> " + err;
    const int status = std::system(cmd.c_str());
    BOOST_REQUIRE(WIFEXITED(status));
    BOOST_TEST(WEXITSTATUS(status) == 2);
    const std::string text = read_file(err);
    BOOST_TEST(contains(text, (d.p / "contact_stats.csv").string()), text);
}

BOOST_AUTO_TEST_SUITE_END()
