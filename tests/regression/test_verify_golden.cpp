// verify/golden/*.out: the golden answers of `tribo verify normal` and `tribo verify oblique`,
// recomputed through the library.
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "verify/golden.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace tribo::verify;
namespace bdata = boost::unit_test::data;

namespace {
std::string read_golden(const std::string& name) {
    const std::string path = std::string(TRIBO_TEST_CASES_DIR) + "/../verify/golden/" + name;
    std::ifstream in(path);
    BOOST_REQUIRE_MESSAGE(in, "cannot read " << path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

BOOST_AUTO_TEST_SUITE(golden_answers)

BOOST_DATA_TEST_CASE(recomputed_values_match_the_files, bdata::make({false, true}), oblique) {
    const std::vector<GoldenEntry> entries = parse_golden_file(read_golden(oblique ? "oblique.out" : "normal.out"));
    std::map<std::string, std::map<std::string, double>> now;
    for (const GoldenCase& c : golden_cases(oblique))
        for (const auto& [key, value] : golden_values(c)) now[c.name][key] = value;
    std::size_t expected = 0;
    for (const auto& [name, values] : now) expected += values.size();
    // Every case and quantity is in the file, and nothing else.
    BOOST_TEST(entries.size() == expected);
    for (const GoldenEntry& e : entries) {
        BOOST_TEST_CONTEXT(e.case_name << ": " << e.quantity) {
            BOOST_REQUIRE(now.count(e.case_name) == 1);
            BOOST_REQUIRE(now[e.case_name].count(e.quantity) == 1);
            const double v = now[e.case_name][e.quantity];
            // The same code gives the same bits; another compiler, libm or CPU moves CVODE's
            // answers (rtol 1e-12, roots to round-off) by far less than 1e-8 relative, while any
            // change of the model or of its events moves them by more (the 45 deg bug: 40% in
            // e_t). Values near zero (spins and angles of about 1e-12 and below in frictionless or
            // symmetric cases) are compared absolutely at 1e-9 of their unit.
            BOOST_TEST(std::abs(v - e.value) <= 1e-8 * std::abs(e.value) + 1e-9);
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()
