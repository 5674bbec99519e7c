// tribo design: design files refused by file, key and value; the surfaces' constraint handling
// (a design the clog surface marks as clogging is never proposed); and a stopped study resumed
// from its cache gives the runs and tables of an uninterrupted one.
#define BOOST_TEST_MODULE design
#include <boost/test/unit_test.hpp>

#include "study/design/design_analysis.h"
#include "study/design/design_optimum.h"
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

using namespace tribo;
using namespace tribo::test;
namespace fs = std::filesystem;

namespace {

const std::string cases = TRIBO_TEST_CASES_DIR;

// A PTFE/PA66 mixture small enough for a test (15 + 15 spheres), the shipped sample otherwise.
std::string tiny_sample() {
    return "[case]\nname = \"tiny-mix\"\nseed = 3\nmaterials = \"" + cases + "/materials.toml\"\nunpublished = \"" + cases +
           "/unpublished.toml\"\n"
           "[[species]]\nname = \"PTFE-1.59\"\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 15\n"
           "[[species]]\nname = \"PA66-1.59\"\nmaterial = \"PA66\"\nradius_mm = 1.59\ncount = 15\n"
           "[feed]\nrate_per_s = 46\n"
           "[charging]\nspecies_parameters = \"" + cases + "/paper/species_params.csv\"\npair_parameters = \"" + cases +
           "/paper/pair_params.csv\"\nchannels = [\"min\", \"avg\", \"max\"]\n[run]\nmax_time_s = 20\n";
}

std::string tiny_design(const fs::path& sample) {
    return "[design]\nname = \"tiny\"\nsample = \"" + sample.string() + "\"\nseed = 2\npoints = 4\nreplicates = 1\nconfirmation_replicates = 2\n"
           "[variables.pitch_deg]\nkind = \"continuous\"\nmin = 180\nmax = 360\n"
           "[constraints]\nno_clogging = true\n"
           "[[objective]]\noutcome = \"avg_charge_to_mass_contrast_C_kg\"\nsense = \"minimise\"\n";
}

// A CSV file without the columns whose name holds "wall_time" (they differ between any two runs).
std::string without_wall_times(const std::string& text) {
    std::istringstream in(text);
    std::string line, out;
    std::vector<bool> drop;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') { out += line + "\n"; continue; }
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        if (drop.empty())
            for (const auto& c : cells) drop.push_back(c.find("wall_time") != std::string::npos);
        for (std::size_t k = 0; k < cells.size(); ++k)
            if (k >= drop.size() || !drop[k]) out += cells[k] + ",";
        out += "\n";
    }
    return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(design_files)

BOOST_AUTO_TEST_CASE(bad_values_named) {
    const fs::path dir = scratch_dir("tribo-design");
    write_file(dir / "tiny-mix.toml", tiny_sample());
    const std::string good = tiny_design(dir / "tiny-mix.toml");
    struct Bad { std::string from, to, key, value; };
    const std::vector<Bad> bad{
        {"[variables.pitch_deg]", "[variables.pich_deg]", "variables.pich_deg", "pich_deg"},
        {"kind = \"continuous\"", "kind = \"smooth\"", "variables.pitch_deg.kind", "smooth"},
        {"max = 360", "max = 2000", "variables.pitch_deg.max", "2000"},
        {"max = 360", "max = 100", "variables.pitch_deg.max", "100"},  // below min
        {"points = 4", "points = 3", "design.points", "3"},
        {"outcome = \"avg_charge_to_mass_contrast_C_kg\"", "outcome = \"avg_contrast\"", "objective[0].outcome", "avg_contrast"},
        {"sense = \"minimise\"", "sense = \"lower\"", "objective[0].sense", "lower"},
        {"no_clogging = true", "no_clogging = true\nthroughput_at_least = 3", "constraints.throughput_at_least", "3"},
        {"seed = 2", "seed = 2.5", "design.seed", "2.5"},
    };
    for (const Bad& b : bad) {
        const fs::path file = dir / "bad.toml", out = dir / "bad-out";
        write_file(file, replaced(good, b.from, b.to));
        const TriboRun r = run_tribo({"design", file.string(), "--out", out.string()}, dir.string());
        BOOST_TEST_CONTEXT(b.key) {
            BOOST_TEST(r.exit_code == 2);
            BOOST_TEST(contains(r.output, file.string()));
            BOOST_TEST(contains(r.output, b.key));
            BOOST_TEST(contains(r.output, b.value));
            BOOST_TEST(!fs::exists(out));
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(constraints)

// One variable; the objective rises with u, but every point above u = 0.5 clogged in all of its
// replicates. The unconstrained optimum is u = 1; with no_clogging the proposed design must have
// a predicted clog fraction <= max_clog_fraction, which puts it below the clogged points (u < 0.6,
// the first clogged point), and its objective below the unconstrained one.
BOOST_AUTO_TEST_CASE(clogging_design_never_proposed) {
    model::DesignSpec s;
    s.source_file = "synthetic";
    s.variables.push_back({"pitch_deg", model::VariableKind::continuous, 180.0, 450.0, {}});
    s.objectives.push_back({"objective", true});
    s.no_clogging = true;
    std::vector<study::PointSummary> pts;
    for (int i = 0; i <= 10; ++i) {
        study::PointSummary p;
        const double u = i / 10.0;
        p.values = {{"pitch_deg", 180.0 + 270.0 * u}};
        p.unit = {u};
        p.runs = 3;
        p.clogged = u > 0.55 ? 3 : 0;
        p.complete = 3 - p.clogged;
        numerics::MeanCI m;
        m.mean = u, m.stddev = 0.01, m.n = p.complete;
        p.stats = {m};
        pts.push_back(p);
    }
    const auto obj = study::fit_outcome_surface(pts, 0, "objective", 0);
    const auto clog = study::fit_clog_surface(pts, 0);
    model::DemCase base;
    const auto c = study::propose_designs(s, base, {{"objective", obj}}, clog);
    BOOST_REQUIRE(!c.empty());
    BOOST_TEST(c.front().unit[0] < 0.6);
    BOOST_TEST(c.front().predicted_clog <= study::max_clog_fraction + 1e-9);  // the optimiser's feasibility tolerance
    s.no_clogging = false;
    const auto free = study::propose_designs(s, base, {{"objective", obj}}, clog);
    BOOST_TEST(free.front().unit[0] > 0.95);  // without the constraint: the top of the range
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(resume)

// Uninterrupted, and stopped by SIGTERM once the cache holds a run then rerun: the same runs,
// points, surfaces, candidates and confirmation (wall times aside).
BOOST_AUTO_TEST_CASE(resumed_equals_uninterrupted) {
    const fs::path dir = scratch_dir("tribo-design");
    write_file(dir / "tiny-mix.toml", tiny_sample());
    write_file(dir / "tiny.toml", tiny_design(dir / "tiny-mix.toml"));
    for (const char* o : {"a", "a.cache", "b", "b.cache"}) fs::remove_all(dir / o);
    const TriboRun a = run_tribo({"design", (dir / "tiny.toml").string(), "--out", (dir / "a").string(), "--jobs", "1", "--quiet"}, dir.string());
    BOOST_REQUIRE_MESSAGE(a.exit_code == 0, a.output);
    const Started s = start_tribo({"design", (dir / "tiny.toml").string(), "--out", (dir / "b").string(), "--jobs", "1", "--quiet"},
                                  (dir / "b.log").string());
    const fs::path cache = dir / "b.cache" / "runs.cache";
    auto lines = [&] {
        std::ifstream in(cache);
        int n = 0;
        for (std::string l; std::getline(in, l);) n += (!l.empty() && l[0] != '#');
        return n;
    };
    for (int k = 0; k < 600 && lines() < 1; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const TriboRun stopped = finish_tribo(s, SIGTERM);
    BOOST_TEST(stopped.exit_code == 128 + SIGTERM);
    BOOST_TEST(!fs::exists(dir / "b"));
    const TriboRun b = run_tribo({"design", (dir / "tiny.toml").string(), "--out", (dir / "b").string(), "--jobs", "1", "--quiet"}, dir.string());
    BOOST_REQUIRE_MESSAGE(b.exit_code == 0, b.output);
    BOOST_TEST(contains(b.output, "from the cache"));
    for (const char* f : {"design.csv", "points.csv", "surface.csv", "candidates.csv", "confirmation.csv"})
        BOOST_TEST_CONTEXT(f) { BOOST_TEST(without_wall_times(read_file(dir / "a" / f)) == without_wall_times(read_file(dir / "b" / f))); }
}

BOOST_AUTO_TEST_SUITE_END()
