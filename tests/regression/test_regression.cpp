// Regression digests, one per shipped DEM case: the first 0.3 s of simulated time of each case
// (insertion, the first baffle and wall contacts, charging and the near field), run through the
// same job as `tribo dem`, and a 64-bit FNV-1a digest of every record it writes. Any change to
// the physics, the integrator, the feed or the records changes a digest: such a change must be
// deliberate, stated, and the golden file regenerated in the same commit with
//   TRIBO_REGENERATE_GOLDEN=1 ./build/tests/test_regression
// (the file is tests/regression/dem_digests.txt). The records are bit-identical across SIMD paths
// (tests/physics/test_contact_kernels.cpp) and optimisation levels (IEEE arithmetic, no fused multiply-
// adds), so the digest is exact: no tolerance.
#define BOOST_TEST_MODULE regression
#include <boost/test/unit_test.hpp>

#include "input/dem_case.h"
#include "numerics/byte_digest.h"
#include "study/job/dem_job.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tribo;

namespace {

const fs::path golden_file = fs::path(TRIBO_TEST_REGRESSION_DIR) / "dem_digests.txt";
constexpr double simulated_s = 0.3;  // long enough for the first baffle contacts of every sample

std::vector<fs::path> shipped_cases() {
    std::vector<fs::path> all;
    for (const char* folder : {"samples", "dem", "sweep"})
        for (const auto& e : fs::directory_iterator(fs::path(TRIBO_TEST_CASES_DIR) / folder))
            if (e.path().extension() == ".toml") all.push_back(e.path());
    std::sort(all.begin(), all.end());
    return all;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Digest of the records of one run folder, in a fixed order. Left out: what differs between two
// identical runs (wall time; run.toml's command line and case.toml's source path).
std::string records_digest(const fs::path& dir) {
    numerics::ByteDigest d;
    for (const char* name : {"events.csv", "particles.csv", "holdup.csv", "contact_stats.csv", "dA_distribution.csv",
                             "charge.txt", "summary.csv"}) {
        if (!fs::exists(dir / name)) continue;
        std::string text = read(dir / name);
        if (std::string(name) == "summary.csv") {
            std::istringstream lines(text);
            std::string line, kept;
            while (std::getline(lines, line))
                if (line.rfind("wall_time_s,", 0) != 0) kept += line + "\n";
            text = kept;
        }
        d.add(name, std::string(name).size());
        d.add(text.data(), text.size());
    }
    return fmt::format("{:016x}", d.h);
}

std::map<std::string, std::string> run_all() {
    std::map<std::string, std::string> digests;
    const fs::path scratch = fs::temp_directory_path() / ("tribo-regression-" + std::to_string(::getpid()));
    for (const fs::path& file : shipped_cases()) {
        model::DemCase c = input::load_dem_case(file.string());
        c.run.max_time_s = simulated_s;
        study::DemJobOptions o;
        o.out = (scratch / (file.parent_path().filename().string() + "-" + file.stem().string())).string();
        o.quiet = true;
        study::run_dem_job(c, o);
        digests[file.parent_path().filename().string() + "/" + file.filename().string()] = records_digest(o.out);
    }
    fs::remove_all(scratch);
    return digests;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(dem_cases)

BOOST_AUTO_TEST_CASE(every_case_gives_its_golden_records) {
    const std::map<std::string, std::string> now = run_all();
    BOOST_TEST_REQUIRE(now.size() >= 15u);  // the 15 samples of Table 7 at least
    if (std::getenv("TRIBO_REGENERATE_GOLDEN")) {
        std::ofstream out(golden_file);
        out << "# case file, FNV-1a digest of its records over the first " << simulated_s
            << " s (tests/regression/test_regression.cpp says how to regenerate)\n";
        for (const auto& [name, digest] : now) out << name << " " << digest << "\n";
        BOOST_TEST_MESSAGE("wrote " << golden_file);
        return;
    }
    std::map<std::string, std::string> golden;
    std::ifstream in(golden_file);
    BOOST_TEST_REQUIRE(static_cast<bool>(in), "missing " << golden_file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string name, digest;
        fields >> name >> digest;
        golden[name] = digest;
    }
    for (const auto& [name, digest] : now) {
        BOOST_TEST_CONTEXT(name) {
            BOOST_TEST_REQUIRE(golden.count(name) == 1u);
            BOOST_TEST(digest == golden.at(name));
        }
    }
    BOOST_TEST(golden.size() == now.size());  // no golden entry for a case that is gone
}

BOOST_AUTO_TEST_SUITE_END()
