// Charging parameters from saturation data (Eqs. 13-15) against closed forms and the paper.
#define BOOST_TEST_MODULE calibration
#include <boost/test/unit_test.hpp>

#include "dem/charging/calibration.h"
#include "study/calibration/calibrate_tables.h"

#include <cmath>

using namespace tribo;
namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(eq15_fit)

BOOST_AUTO_TEST_CASE(two_point_fit_is_exact) {
    // Synthetic sigma = a + b / r: the fit through two sizes returns a and b (closed form) and
    // reproduces any third size; 1e-12 allows for the subtraction of nearby densities.
    const double a = 1.2e-5, b = 3.4e-8, r1 = 3.18e-3, r2 = 4.76e-3;
    auto q = [&](double r) { return (a + b / r) * 4 * M_PI * r * r; };
    const charging::SaturationFit f = charging::fit_saturation("cup", "p", r1, q(r1), r2, q(r2));
    BOOST_TEST(f.a_C_m2 == a, tt::tolerance(1e-12));
    BOOST_TEST(f.b_C_m == b, tt::tolerance(1e-12));
    BOOST_TEST(f.sigma_at(0.794e-3) == a + b / 0.794e-3, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(gammas_are_densities_over_eps0) {
    const charging::SaturationFit f{"Aluminium", "PTFE", -1e-5, 0.0};
    BOOST_TEST(charging::gamma_wall(f, 1e-3) == -1e-5 / 8.8541878128e-12, tt::tolerance(1e-15));  // Eq. 13
    BOOST_TEST(charging::gamma_pair(2e-5, 5e-6) == 1.5e-5 / 8.8541878128e-12, tt::tolerance(1e-15));  // Eq. 14
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(paper_tables)

BOOST_AUTO_TEST_CASE(table2_table3_table4_are_reproduced) {
    // Published numbers: Table 2's same-material and aluminium rows within 2.5%, Table 3's
    // Gamma_PW within 3%, Table 4's Gamma_PP within 5% (the paper's three-digit rounding of
    // Tables 1-2 propagates to about 3%, more for differences of nearby densities).
    const study::Calibration cal = study::calibrate_paper(std::string(TRIBO_TEST_CASES_DIR) + "/paper");
    BOOST_TEST(cal.checks.size() == 14u + 7u + 2u);
    for (const auto& c : cal.checks) BOOST_TEST(c.passes(), c.what << ": " << c.rel_diff << " > " << c.tolerance);
}

BOOST_AUTO_TEST_SUITE_END()
