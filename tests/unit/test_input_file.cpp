// The bounded reader of input files (io/input_file.h) and the TOML pre-scan (input/toml_shape.h):
// what is not a regular file is refused without being read (and a FIFO without blocking), a
// file over its size limit is refused without being read, a stop signal ends a load, and the
// pre-scan measures nesting through dotted keys and headers as well as brackets. Refusals are
// asserted on the InputError's source, key and value, not on prose.
#define BOOST_TEST_MODULE input_file
#include <boost/test/unit_test.hpp>

#include "input/csv_formats.h"
#include "input/csv_table.h"
#include "input/toml_access.h"
#include "input/toml_shape.h"
#include "io/input_file.h"
#include "io/interrupt.h"
#include "model/input_error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace tribo;
namespace fs = std::filesystem;

namespace {
struct TempDir {
    fs::path p;
    explicit TempDir(const std::string& tag)
        : p(fs::temp_directory_path() / ("tribo-input-" + tag + "-" + std::to_string(::getpid()))) {
        fs::remove_all(p);
        fs::create_directories(p);
    }
    ~TempDir() { fs::remove_all(p); }
};

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// The InputError `f` throws; fails the test if it throws none.
InputError error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    BOOST_FAIL("no InputError");
    throw;
}

double seconds_of(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

BOOST_AUTO_TEST_SUITE(regular_files_only)

BOOST_AUTO_TEST_CASE(a_device_is_refused_by_name) {
    for (const auto& load : std::vector<std::function<void()>>{[] { input::CsvTable::load("/dev/zero"); },
                                                               [] { input::parse_toml_file("/dev/zero"); },
                                                               [] { io::read_whole_file("/dev/zero"); }}) {
        const InputError e = error_of(load);
        BOOST_TEST(e.source() == "/dev/zero");
        BOOST_TEST(e.key() == "(file)");
        BOOST_TEST(e.value() == "/dev/zero");
    }
}

BOOST_AUTO_TEST_CASE(a_fifo_is_refused_without_waiting_for_a_writer) {
    TempDir d("fifo");
    const fs::path fifo = d.p / "species_params.csv";
    BOOST_REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
    // No writer ever opens it: a reader that opened it blocking would wait here for ever. The
    // refusal is one stat(); 1 s is far above it even on a loaded machine.
    const double s = seconds_of([&] {
        const InputError e = error_of([&] { input::CsvTable::load(fifo.string(), "charging.species_parameters in case.toml"); });
        BOOST_TEST(e.source() == fifo.string());
        BOOST_TEST(e.key() == "(file)");
        // Where the path came from is part of the error.
        BOOST_TEST(std::string(e.what()).find("charging.species_parameters in case.toml") != std::string::npos);
    });
    BOOST_TEST(s < 1.0);
}

BOOST_AUTO_TEST_CASE(a_file_over_its_limit_is_refused_before_reading) {
    TempDir d("size");
    const fs::path big = d.p / "big.csv";
    write(big, "");
    fs::resize_file(big, io::max_csv_bytes + 1);  // sparse: no disk used, no byte read
    const InputError e = error_of([&] { input::CsvTable::load(big.string()); });
    BOOST_TEST(e.source() == big.string());
    BOOST_TEST(e.key() == "(file)");
    // Exactly at the limit is allowed: a file of max_csv_bytes zeros is read (one line, the header,
    // whose NUL bytes are a column name) and refused for its content, not its size.
    fs::resize_file(big, io::max_csv_bytes);
    const InputError at = error_of([&] { input::load_species_parameters(big.string()); });
    BOOST_TEST(at.key() != "(file)");
    const fs::path toml = d.p / "big.toml";
    write(toml, "");
    fs::resize_file(toml, io::max_toml_bytes + 1);
    BOOST_TEST(error_of([&] { input::parse_toml_file(toml.string()); }).key() == "(file)");
}

BOOST_AUTO_TEST_CASE(a_folder_and_a_missing_file_are_refused_by_name) {
    TempDir d("folder");
    BOOST_TEST(error_of([&] { input::CsvTable::load(d.p.string()); }).key() == "(file)");
    BOOST_TEST(error_of([&] { input::parse_toml_file((d.p / "none.toml").string()); }).key() == "(file)");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(toml_structure)

BOOST_AUTO_TEST_CASE(nesting_counts_dotted_keys_headers_and_brackets) {
    // Each part of a header or a dotted key is a table inside a table.
    BOOST_TEST(input::toml_shape("[a.b.c]\nx = 1\n").deepest == 4u);
    BOOST_TEST(input::toml_shape("[[a]]\nx = 1\n").deepest == 3u);  // [[a]]: an array and its table, then x
    BOOST_TEST(input::toml_shape("x.y.z = [[1]]\n").deepest == 5u);
    BOOST_TEST(input::toml_shape("t = {a.b = {c = 1}}\n").deepest == 4u);  // as t.a.b.c = 1
    BOOST_TEST(input::toml_shape("[a.b.c]\nx.y = [1]\n").deepest == 6u);
    BOOST_TEST(input::toml_shape("x = [{y = [1]}]\n").deepest == 4u);
    // Brackets, dots and '=' inside strings and comments are not structure.
    const input::TomlShape s = input::toml_shape("s = \"[[[a.b.c]]]\"\nu = '{{'  # [x.y.z]\nm = \"\"\"\n[q.r]\n\"\"\"\n");
    BOOST_TEST(s.deepest == 1u);
    BOOST_TEST(s.tables == 0u);
    BOOST_TEST(s.values == 3u);
}

BOOST_AUTO_TEST_CASE(arrays_values_and_tables_are_counted) {
    const input::TomlShape s = input::toml_shape("[a]\nx = [1, 2, [3, 4, 5], \"6,7\"]\n[[b]]\n[[b]]\ny = {p = 1, q = [8]}\n");
    BOOST_TEST(s.longest_array == 4u);  // the outer array; "6,7" is one string
    // An empty inline table closes itself only, not the array holding it.
    BOOST_TEST(input::toml_shape("x = [{}, 1, 2, 3]\n").longest_array == 4u);
    BOOST_TEST(s.longest_array_line == 2u);
    BOOST_TEST(s.tables == 3u);
    // x, y, p, q (keys) + 4 + 3 + 1 (array elements)
    BOOST_TEST(s.values == 12u);
}

BOOST_AUTO_TEST_CASE(a_hostile_structure_is_refused_fast_by_line) {
    TempDir d("shape");
    std::string dotted = "a";
    for (int k = 1; k < 5000; ++k) dotted += ".a";
    const auto array = [](int n) {
        std::string a = "x = [1";
        for (int k = 1; k < n; ++k) a += ",1";
        return a + "]\n";
    };
    std::string species;
    for (int k = 0; k < 1100; ++k) species += "[[species]]\ncount = 1\n";
    for (const auto& [text, key] : std::vector<std::pair<std::string, std::string>>{
             {"[case]\nname = \"x\"\n[" + dotted + "]\n", "line 3"},
             {"[case]\n" + dotted + " = 1\n", "line 2"},
             {array(5000), "line 1"},
             {array(1000000), "(file)"},  // 2 MB: over the size limit, not read
             {species, "(tables)"}}) {
        write(d.p / "h.toml", text);
        // Before the bounds toml11 took 359 s on the header and over 300 s on the 10^6 array; the
        // refusal is a stat() or one linear pass over at most 256 KiB: far under 1 s.
        const double s = seconds_of([&] {
            const InputError e = error_of([&] { input::parse_toml_file((d.p / "h.toml").string()); });
            BOOST_TEST(e.source() == (d.p / "h.toml").string());
            BOOST_TEST(e.key() == key);
        });
        BOOST_TEST(s < 1.0);
    }
}

BOOST_AUTO_TEST_CASE(every_shipped_input_passes_the_bounds) {
    // The bounds must be far above every real input: each TOML file of cases/ parses.
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(TRIBO_TEST_CASES_DIR))
        if (e.is_regular_file() && e.path().extension() == ".toml") {
            BOOST_CHECK_NO_THROW(input::parse_toml_file(e.path().string()));
            ++n;
        }
    BOOST_TEST(n > 100);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(interrupted_load)

// A stop signal (SIGTERM, as a batch scheduler sends) during a long load ends it with io::Interrupted,
// which main() turns into exit 143. The first signal only sets the flag (a second would end the
// process): raised here once, so this suite runs alone in its ctest entry.
BOOST_AUTO_TEST_CASE(sigterm_stops_reading) {
    TempDir d("signal");
    write(d.p / "t.csv", "a,b\n1,2\n");
    write(d.p / "t.toml", "x = 1\n");
    BOOST_REQUIRE_NO_THROW(input::CsvTable::load((d.p / "t.csv").string()));
    io::install_interrupt_handler();
    std::raise(SIGTERM);
    BOOST_REQUIRE(io::interrupting_signal() == SIGTERM);
    // A file of one read chunk (1 MiB) is still read whole: a run stopped by the signal reads
    // such files to keep what it computed. A larger one stops after its first chunk.
    BOOST_CHECK_NO_THROW(input::CsvTable::load((d.p / "t.csv").string()));
    BOOST_CHECK_NO_THROW(input::parse_toml_file((d.p / "t.toml").string()));
    std::string big = "a,b\n";
    while (big.size() < (3u << 20)) big += "1,2\n";
    write(d.p / "big.csv", big);
    BOOST_CHECK_THROW(input::CsvTable::load((d.p / "big.csv").string()), io::Interrupted);
    // A long table is split with the flag checked every 2^16 lines.
    std::string rows = "a\n";
    for (int k = 0; k < 200000; ++k) rows += "1\n";
    BOOST_CHECK_THROW(input::CsvTable::parse(rows, "rows.csv"), io::Interrupted);
}

BOOST_AUTO_TEST_SUITE_END()
