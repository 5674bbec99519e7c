// Fuzz test of tribo's input files: from fixed seeds, mutated case files, materials files,
// charging parameter tables and DEM statistics files, each run through the real program (a
// child process with a time limit). Each run must end cleanly: exit 0 with finite outputs, or
// exit 2 naming the file, the key and the value; nonsense must get exit 2 (oracle.h).
#define BOOST_TEST_MODULE fuzz
#include <boost/test/unit_test.hpp>

#include "corpus.h"
#include "oracle.h"
#include "scenario.h"

#include <map>
#include <string>

using namespace tribo::fuzz;

namespace {

// Per-run time limit (tests/unit/fuzz/CMakeLists.txt: 10 s, 40 s in the sanitizer tree): far beyond
// a sound run, short enough to tell a hang.
constexpr double kTimeoutS = TRIBO_FUZZ_TIMEOUT_S;

const char* expect_name(Expect e) { return e == Expect::reject ? "reject" : e == Expect::accept ? "accept" : "either"; }

std::map<std::string, int> per_category(const std::vector<Mutant>& c) {
    std::map<std::string, int> n;
    for (const Mutant& m : c) ++n[m.category];
    return n;
}

std::string counts_text(const std::map<std::string, int>& n) {
    std::string s;
    for (const auto& [k, v] : n) s += (s.empty() ? "" : ", ") + k + " " + std::to_string(v);
    return s;
}

void fuzz_family(const char* name) {
    const Family* family = nullptr;
    for (const Family& f : families())
        if (std::string(f.name) == name) family = &f;
    BOOST_REQUIRE(family);
    Scenario scenario(family->command);
    // The base inputs must run cleanly, or every verdict below would mean nothing.
    const RunOutcome base = scenario.run(nullptr, kTimeoutS);
    const auto base_problems = judge(nullptr, base);
    for (const std::string& p : base_problems) BOOST_ERROR("base input: " << p);
    BOOST_REQUIRE(base_problems.empty());

    const std::vector<Mutant> c = corpus(*family, scenario);
    BOOST_TEST_MESSAGE(name << ": " << c.size() << " mutants (" << counts_text(per_category(c)) << ")");
    std::map<std::string, int> failed;
    double slowest = 0.0;
    for (const Mutant& m : c) {
        const RunOutcome r = scenario.run(&m, kTimeoutS);
        slowest = std::max(slowest, r.child.seconds);
        const auto problems = judge(&m, r);
        if (!problems.empty()) ++failed[m.category];
        for (const std::string& p : problems)
            BOOST_ERROR(name_of(m.file) << " [" << m.category << ", " << expect_name(m.expect) << "] " << m.description
                                        << ": exit " << r.child.exit_code << ": " << p);
    }
    BOOST_TEST_MESSAGE(name << ": failing mutants per category: " << (failed.empty() ? "none" : counts_text(failed))
                            << "; slowest run " << slowest << " s");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(corpus_size)
BOOST_AUTO_TEST_CASE(at_least_150_inputs_over_every_category) {
    std::size_t total = 0;
    std::map<std::string, int> all;
    for (const Family& f : families()) {
        Scenario s(f.command);
        const auto c = corpus(f, s);
        total += c.size();
        for (const auto& [k, v] : per_category(c)) all[k] += v;
    }
    BOOST_TEST_MESSAGE("fuzz corpus: " << total << " inputs (" << counts_text(all) << ")");
    BOOST_TEST(total >= 150u);
    // Every mutation kind the test claims is in the corpus.
    for (const char* k : {"type_change", "nan", "inf", "huge", "negative", "zero", "missing_key", "unknown_key", "duplicate_key",
                          "deep_nesting", "truncation", "random_bytes", "utf8_bom", "crlf", "empty_file", "header_only",
                          "garbage_cell", "hex_number", "directory", "missing_file"})
        BOOST_TEST(all[k] > 0, "no mutant of kind " << k);
}
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(case_files)
BOOST_AUTO_TEST_CASE(mutated_case_files) { fuzz_family("case_files"); }
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(materials_file)
BOOST_AUTO_TEST_CASE(mutated_materials_files) { fuzz_family("materials_file"); }
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(charging_tables)
BOOST_AUTO_TEST_CASE(mutated_parameter_tables) { fuzz_family("charging_tables"); }
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(dem_statistics)
BOOST_AUTO_TEST_CASE(mutated_statistics_files) { fuzz_family("dem_statistics"); }
BOOST_AUTO_TEST_SUITE_END()
