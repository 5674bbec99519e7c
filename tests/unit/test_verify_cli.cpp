// `tribo verify`: bad input is refused with exit 2 and an InputError naming the option and the
// value; good input of the new kinds (spin, tangential speed, per-body velocities) runs.
#define BOOST_TEST_MODULE verify_cli
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {
using tribo::test::contains;
using tribo::test::run_tribo;
using Run = tribo::test::TriboRun;

// An InputError from the command line: exit 2, the option and the value named.
void refused(const std::string& args, const std::string& option, const std::string& value) {
    const Run r = run_tribo(args);
    BOOST_TEST_CONTEXT("tribo " << args << "\n" << r.output) {
        BOOST_TEST(r.exit_code == 2);
        BOOST_TEST(contains(r.output, "command line: " + option + " = '" + value + "'"));
        BOOST_TEST(!contains(r.output, "CVODE"));  // no raw CVODE message
    }
}
const std::string inline_pair = " --particle Y=5e8,nu=0.3,rho=2000 --restitution 0.5 --friction 0.3";
}  // namespace

BOOST_AUTO_TEST_SUITE(verify_input_validity)

BOOST_AUTO_TEST_CASE(out_of_range_inputs_are_refused) {
    refused("verify oblique --speed-m-s 1e-7", "--speed-m-s", "1e-7");        // overlap below 1 nm (the run would not end)
    refused("verify oblique --speed-m-s 1e6", "--speed-m-s", "1e6");       // overlap 543 R
    refused("verify normal --dt-s 1", "--dt-s", "1");                           // 6e-5 steps per contact
    refused("verify oblique --restitution nan", "--restitution", "nan");
    refused("verify oblique --friction nan", "--friction", "nan");
    refused("verify oblique --spin-rad-s inf", "--spin-rad-s", "inf");
    // Materials outside the validity ranges of input/material_library.cpp are refused before any
    // collision is set up (with a featherweight the run would not end, with a Y of 1e-300 it would fail inside CVODE).
    refused("verify oblique" + std::string(" --particle Y=5e8,nu=0.3,rho=1e-20 --restitution 0.5 --friction 0.3"),
            "--particle rho", "1e-20");
    refused("verify oblique --particle Y=1e-300,nu=0.3,rho=2000 --restitution 0.5 --friction 0.3", "--particle Y",
            "1e-300");
    // Inside those ranges the collision's own limits still apply: the lightest, softest allowed
    // sphere at a crawl gives an overlap below 1 nm.
    refused("verify oblique --particle Y=1e13,nu=0.3,rho=10 --restitution 0.5 --friction 0.3 --speed-m-s 1e-4",
            "--speed-m-s", "1e-4");
    refused("verify oblique --partner-velocity-m-s 0 1", "--partner-velocity-m-s", "0 1");  // a wall does not move
    refused("verify oblique --partner PTFE --particle-velocity-m-s 1 0.5", "--particle-velocity-m-s",
            "1 0.5");  // moves away from the partner
}

BOOST_AUTO_TEST_CASE(frictionless_oblique_impact_runs_without_cvode_warnings) {
    const Run r = run_tribo("verify oblique --friction 0 --angle-deg 30");
    BOOST_TEST(r.exit_code == 0);
    BOOST_TEST(!contains(r.output, "CVODE WARNING"));
    BOOST_TEST(!contains(r.output, "WARNING"));
}

BOOST_AUTO_TEST_CASE(spin_and_per_body_velocities_run) {
    for (const std::string& args :
         {"verify oblique" + inline_pair + " --normal-speed-m-s 0.5 --tangential-speed-m-s 0.2 --spin-rad-s 50",
          "verify oblique" + inline_pair + " --partner Y=2.8e9,nu=0.4,rho=1140 --partner-radius-mm 3.18"
                                           " --particle-velocity-m-s 0.3 -0.5 --partner-velocity-m-s -0.1 0.2"
                                           " --partner-spin-rad-s -20"}) {
        const Run r = run_tribo(args);
        BOOST_TEST_CONTEXT("tribo " << args << "\n" << r.output) {
            BOOST_TEST(r.exit_code == 0);
            BOOST_TEST(contains(r.output, "rebound_spin"));
            BOOST_TEST(!contains(r.output, "WARNING"));
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()
