// Fuzz test of tribo's input files: from fixed seeds, mutated case files, materials files,
// charging parameter tables and DEM statistics files, each run through the real program (a
// child process with a time limit). Each run must end cleanly: exit 0 with finite outputs, or
// exit 2 naming the file, the key and the value; nonsense must get exit 2 (oracle.h).
#define BOOST_TEST_MODULE fuzz
#include <boost/test/unit_test.hpp>

#include "corpus.h"
#include "oracle.h"
#include "scenario.h"

#include <algorithm>
#include <filesystem>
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
                          "garbage_cell", "hex_number", "directory", "missing_file", "device", "fifo", "oversize", "dotted_depth",
                          "huge_array", "many_values", "many_channels", "many_species", "wide_header"})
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

// SIGTERM (a batch scheduler's stop) while a large table is read: the load stops within a moment
// and tribo exits 128 + 15, writing no result. The table is the paper's species rows repeated to
// 48 MB (under the 64 MiB CSV limit, so it is read, split and checked: 3.2 s on a shared 2-core
// machine, 3.8 s before the column lookups were made O(1)); its repeated
// rows would be refused at the end of the load (exit 2), so an exit 143 shows that the signal,
// not the content, ended the run.
BOOST_AUTO_TEST_SUITE(signal_during_load)
BOOST_AUTO_TEST_CASE(sigterm_while_a_large_table_loads_exits_143) {
    Scenario scenario(Command::dem);
    const std::string& base = scenario.base(InputFile::species_params);
    std::string header, rows;
    for (std::size_t pos = 0; pos < base.size();) {
        const std::size_t e = std::min(base.find('\n', pos), base.size());
        const std::string line = base.substr(pos, e - pos) + "\n";
        if (line[0] != '#') (header.empty() ? header : rows) += line;
        pos = e + 1;
    }
    std::string big = header;
    while (big.size() < (48u << 20)) big += rows;
    Mutant m = make(InputFile::species_params, "slow_load", "the species table's rows repeated to 48 MB", Expect::reject, big);
    // The signal comes 0.8 s after the start: after the handler is installed (the program starts
    // in about 0.25 s on a loaded machine) and while the table is being split (seconds).
    const double term_after_s = 0.8;
    const RunOutcome r = scenario.run(&m, kTimeoutS, term_after_s);
    BOOST_TEST_MESSAGE("SIGTERM at " << r.child.term_sent_s << " s, exit " << r.child.exit_code << " at " << r.child.seconds << " s");
    BOOST_TEST(r.child.exited);
    BOOST_TEST(r.child.exit_code == 128 + 15);
    // The reader checks the flag every 1 MiB read and every 2^16 lines split (milliseconds);
    // 1 s leaves room for a loaded machine and is far under the seconds the whole load takes.
    BOOST_TEST(r.child.seconds - r.child.term_sent_s < 1.0);
    BOOST_TEST(!std::filesystem::exists(r.dir / "out"));
}
BOOST_AUTO_TEST_SUITE_END()
