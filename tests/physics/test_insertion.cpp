// The feed modes of the charger run (dem/run/insertion.h): the region fill's exact count without
// overlap, a target hold-up kept, a 1500/s stream without waiting, the stream's fallback never
// touching a run whose plane has room, restart files of every mode, and the feed's input checks.
#define BOOST_TEST_MODULE insertion
#include <boost/test/unit_test.hpp>

#include "dem/run/charger_run.h"
#include "dem/run/charger_setup.h"
#include "dem/run/insertion.h"
#include "input/dem_case.h"
#include "model/input_error.h"

#include <gsl/gsl_rng.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <toml.hpp>
#include <unistd.h>

using namespace tribo;
namespace fs = std::filesystem;

namespace {
const std::string cases_dir = TRIBO_TEST_CASES_DIR;

struct RngDeleter {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};
std::unique_ptr<gsl_rng, RngDeleter> rng_of(unsigned long seed) {
    std::unique_ptr<gsl_rng, RngDeleter> r(gsl_rng_alloc(gsl_rng_mt19937));
    gsl_rng_set(r.get(), seed);
    return r;
}

// The SSMS PTFE sample (150 spheres of 1.98 mm and 150 of 0.794 mm), mechanics only.
model::DemCase ssms() { return input::load_dem_case(cases_dir + "/samples/ssms-ptfe.toml"); }
model::DemCase mono(int count) {
    model::DemCase c = input::load_dem_case(cases_dir + "/dem/ptfe-1.59-mechanics.toml");
    c.species[0].count = count;
    return c;
}

run::RunResult run_case(const model::DemCase& c, double dt_s = 2.0e-6) {
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    engine::EngineSettings s;
    s.dt_s = dt_s;  // below the default rule of these species (about 2.3e-6 s for 1.59 mm, less for 0.794 mm)
    run::RunOptions o;
    o.seed = c.seed;
    return run::run_charger(c, m, s, nullptr, o);
}

void same_particles(const run::RunResult& a, const run::RunResult& b) {
    BOOST_REQUIRE_EQUAL(a.particles.size(), b.particles.size());
    for (std::size_t k = 0; k < a.particles.size(); ++k) {
        BOOST_TEST(a.particles[k].t_insert == b.particles[k].t_insert);  // exact equality on purpose
        BOOST_TEST(a.particles[k].t_exit == b.particles[k].t_exit);
        BOOST_TEST(a.particles[k].area_wall == b.particles[k].area_wall);
        BOOST_TEST(a.particles[k].area_particle == b.particles[k].area_particle);
    }
    BOOST_TEST(a.delayed_insertions == b.delayed_insertions);
    BOOST_TEST(a.steps == b.steps);
}
}  // namespace

BOOST_AUTO_TEST_SUITE(region_fill)

BOOST_AUTO_TEST_CASE(exact_count_no_overlap_inside_the_tube) {
    // The default solid fraction and the largest the loader accepts.
    for (const double phi : {0.3, 0.35}) {
        model::DemCase c = ssms();
        c.feed.region_solid_fraction = phi;
        const run::Region g = run::region_of(c);
        // 5.2 cm^3 of PTFE does not fit the 30 mm above the baffle at a solid fraction of 0.3: the
        // region (and the collar) grows above the case's collar top at 75 mm.
        BOOST_TEST(g.z_top > 75e-3);
        std::vector<double> radii;
        for (const model::SpeciesSpec& s : c.species) radii.insert(radii.end(), s.count, s.radius_m);
        auto rng = rng_of(c.seed);
        const std::vector<Eigen::Vector3d> x = run::fill_region(rng.get(), radii, g);
        BOOST_REQUIRE_EQUAL(x.size(), radii.size());  // the exact count
        long overlaps = 0, outside = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            // Inside the tube and the region: exact inequalities, the fill keeps 1 nm off the wall.
            if (std::hypot(x[i].x(), x[i].y()) + radii[i] > g.radius) ++outside;
            if (x[i].z() - radii[i] < g.z_bottom || x[i].z() + radii[i] > g.z_top) ++outside;
            for (std::size_t j = 0; j < i; ++j)
                if ((x[i] - x[j]).norm() < radii[i] + radii[j]) ++overlaps;  // every pair, no tolerance
        }
        BOOST_TEST(overlaps == 0);
        BOOST_TEST(outside == 0);
    }
}

BOOST_AUTO_TEST_CASE(a_region_run_holds_the_whole_sample_at_the_start_and_the_collar_holds_it) {
    model::DemCase c = mono(60);
    c.feed.mode = model::FeedMode::region;
    c.run.max_time_s = 0.05;  // the fill and the first steps of the release
    const run::RunResult r = run_case(c);
    BOOST_TEST(r.inserted == 60);
    BOOST_TEST(r.escaped == 0);
    BOOST_TEST(r.delayed_insertions == 0);
    BOOST_REQUIRE(!r.holdup.empty());
    BOOST_TEST(r.holdup.front().particles == 60);  // all inside at t = 0
    for (const engine::ParticleStats& p : r.particles) BOOST_TEST(p.t_insert == 0.0);
    // Generated without overlap: no contact can exceed the energy bound (overlap_check.h).
    BOOST_TEST(r.worst_overlap_ratio <= 1.05);  // 1.05: the Verlet error of the overlap at this dt
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(holdup_target)

BOOST_AUTO_TEST_CASE(the_mean_holdup_once_filled_is_the_target_within_ten_percent) {
    model::DemCase c = mono(400);
    c.feed.mode = model::FeedMode::holdup;
    c.feed.target_holdup = 25;
    c.run.max_time_s = 0.6;  // filled at once, then about 0.5 s of flow through the baffle
    const run::RunResult r = run_case(c);
    double sum = 0.0;
    int samples = 0;
    bool filled = false;
    for (const run::HoldupSample& h : r.holdup) {
        filled = filled || h.particles >= c.feed.target_holdup;
        if (!filled) continue;
        sum += h.particles;
        ++samples;
    }
    BOOST_REQUIRE(samples > 100);
    const double mean = sum / samples;
    BOOST_TEST_MESSAGE("hold-up once filled: mean " << mean << " over " << samples << " samples, target 25");
    // 10%: particles are topped up at every step, so the count dips below the target only while a
    // due particle finds no room at the inlet (plane and slab full) or between an exit and the next
    // step; for this fixed seed that is a small fluctuation, 10% of 25 is 2.5 particles.
    BOOST_TEST(std::abs(mean - 25.0) <= 0.1 * 25.0);
    BOOST_TEST(r.inserted < 400);  // the sample is not used up in 0.6 s: the target, not the sample, limits
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(stream_feed)

BOOST_AUTO_TEST_CASE(a_1500_per_s_feed_never_waits) {
    model::DemCase c = ssms();  // 300 particles: all due within 0.2 s
    c.feed.rate_per_s = 1500;
    c.run.max_time_s = 0.25;
    const run::RunResult r = run_case(c, 1.0e-6);  // 1e-6 s: below the default rule for the 0.794 mm spheres
    BOOST_TEST(r.inserted == 300);
    BOOST_TEST(r.delayed_insertions == 0);
    BOOST_TEST(r.escaped == 0);
    // The plane alone saturates (what the slab fixed).
    c.feed.stream_height_m = 0.0;
    const run::RunResult plane_only = run_case(c, 1.0e-6);
    BOOST_TEST(plane_only.delayed_insertions > 0);
    BOOST_TEST(plane_only.inserted < 300);
}

BOOST_AUTO_TEST_CASE(the_slab_never_changes_a_run_whose_plane_has_room) {
    model::DemCase c = mono(40);
    c.run.max_time_s = 0.4;
    const run::RunResult with_slab = run_case(c);
    BOOST_REQUIRE(with_slab.delayed_insertions == 0);
    c.feed.stream_height_m = 0.0;  // the plane only: the feed before the modes
    same_particles(with_slab, run_case(c));
}

BOOST_AUTO_TEST_CASE(a_zero_lateral_spread_draws_nothing_and_a_spread_moves_the_particles_sideways) {
    auto rng = rng_of(3);
    model::FeedSpec f;
    const unsigned long before = gsl_rng_get(rng_of(3).get());
    const Eigen::Vector3d v = run::inlet_velocity(rng.get(), f);
    BOOST_TEST(v.x() == 0.0);
    BOOST_TEST(v.y() == 0.0);
    BOOST_TEST(v.z() == -f.inlet_speed_m_s);
    BOOST_TEST(gsl_rng_get(rng.get()) == before);  // the generator did not advance
    f.inlet_lateral_speed_m_s = 0.02;
    double sum2 = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d w = run::inlet_velocity(rng.get(), f);
        sum2 += w.x() * w.x() + w.y() * w.y();
    }
    // Std of the sample std from 2n Gaussian draws: sigma / sqrt(4n) = 0.35%; 2% is beyond 5 of them.
    BOOST_TEST(std::sqrt(sum2 / (2 * n)) == 0.02, boost::test_tools::tolerance(0.02));
}

// Table 8's bare tube (study/campaigns/bare_tube.h): with the paper's inlet straight down a sphere falls
// along a vertical line and meets the wall only if another sphere deflects it; the declared
// lateral spread sends it to the wall. The fixed seed's 40 spheres at 46/s barely meet each other
// (hold-up about 6), so the spread must raise the wall contact area many times over: 10x is far
// below what a sideways speed up to the downward one gives over a fall of several tube radii.
BOOST_AUTO_TEST_CASE(the_bare_tube_meets_the_wall_only_with_a_lateral_spread) {
    model::DemCase c = mono(40);
    c.charger.baffle = false;
    auto wall_area = [&](double spread) {
        c.feed.inlet_lateral_speed_m_s = spread;
        double a = 0.0;
        for (const auto& p : run_case(c).particles) a += p.area_wall;
        return a;
    };
    const double straight = wall_area(0.0), spread = wall_area(0.08);
    BOOST_TEST_MESSAGE("wall contact area summed over the spheres: " << straight << " m^2 straight down, " << spread << " m^2 with the spread");
    BOOST_TEST(spread > 0.0);
    BOOST_TEST(spread > 10.0 * straight);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(restart_of_every_mode)

namespace {
// A run stopped at step `stop_at` with its state saved, then resumed: the same as uninterrupted.
void resumed_equals_uninterrupted(const model::DemCase& c, long stop_at) {
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    engine::EngineSettings s;
    s.dt_s = 2.0e-6;
    run::RunOptions o;
    o.seed = c.seed;
    const run::RunResult full = run::run_charger(c, m, s, nullptr, o);
    std::atomic<bool> stop{false};
    std::string state;
    run::RunOptions p = o;
    p.stop = &stop;
    p.snapshot_every = stop_at;
    p.snapshot = [&](const engine::Engine&) { stop = true; };
    p.checkpoint = [&](const std::string& bytes) { state = bytes; };
    const run::RunResult first = run::run_charger(c, m, s, nullptr, p);
    BOOST_REQUIRE(first.interrupted);
    BOOST_REQUIRE(!state.empty());
    run::RunOptions q = o;
    q.resume = &state;
    same_particles(full, run::run_charger(c, m, s, nullptr, q));
}
}  // namespace

BOOST_AUTO_TEST_CASE(region_holdup_and_a_saturated_stream_resume_bit_for_bit) {
    model::DemCase region = mono(30);
    region.feed.mode = model::FeedMode::region;
    region.run.max_time_s = 0.1;
    resumed_equals_uninterrupted(region, 20000);
    model::DemCase holdup = mono(60);
    holdup.feed.mode = model::FeedMode::holdup;
    holdup.feed.target_holdup = 15;
    holdup.run.max_time_s = 0.15;
    resumed_equals_uninterrupted(holdup, 30000);
    model::DemCase stream = mono(60);
    stream.feed.rate_per_s = 1500;  // the slab in use at the stop
    stream.run.max_time_s = 0.1;
    resumed_equals_uninterrupted(stream, 10000);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(feed_input)

namespace {
InputError feed_error(const std::string& feed) {
    const fs::path p = fs::temp_directory_path() / ("tribo-insertion-" + std::to_string(::getpid()) + ".toml");
    std::ofstream(p) << "[case]\nname = \"t\"\nseed = 1\nmaterials = \"" << cases_dir
                     << "/materials.toml\"\n[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 10\n[feed]\n"
                     << feed;
    try {
        input::load_dem_case(p.string());
    } catch (const InputError& e) {
        fs::remove(p);
        BOOST_TEST(e.source() == p.string());  // the file is named
        return e;
    }
    fs::remove(p);
    BOOST_FAIL("no InputError for [feed] " << feed);
    throw std::logic_error("unreachable");
}
}  // namespace

BOOST_AUTO_TEST_CASE(bad_feed_values_name_file_key_and_value) {
    const InputError mode = feed_error("mode = \"hopper\"\n");
    BOOST_TEST(mode.key() == "feed.mode");
    BOOST_TEST(mode.value() == "hopper");
    const InputError spread = feed_error("inlet_lateral_speed_m_s = -0.01\n");
    BOOST_TEST(spread.key() == "feed.inlet_lateral_speed_m_s");
    BOOST_TEST(spread.value() == "-0.01");
    BOOST_TEST(feed_error("inlet_lateral_speed_m_s = nan\n").key() == "feed.inlet_lateral_speed_m_s");
    const InputError zero = feed_error("mode = \"holdup\"\ntarget_holdup = 0\n");
    BOOST_TEST(zero.key() == "feed.target_holdup");
    BOOST_TEST(zero.value() == "0");
    BOOST_TEST(feed_error("mode = \"holdup\"\n").key() == "feed.target_holdup");  // no target given
    const InputError negative = feed_error("mode = \"holdup\"\ntarget_holdup = -4\n");
    BOOST_TEST(negative.key() == "feed.target_holdup");
    BOOST_TEST(negative.value() == "-4");
    BOOST_TEST(feed_error("mode = \"holdup\"\ntarget_holdup = 11\n").key() == "feed.target_holdup");  // above the 10 particles
    BOOST_TEST(feed_error("target_holdup = 5\n").key() == "feed.target_holdup");  // not holdup mode
    BOOST_TEST(feed_error("inlet_position = \"ring\"\n").key() == "feed.inlet_position");
    BOOST_TEST(feed_error("stream_height_mm = 21\n").key() == "feed.stream_height_mm");  // above the 20 mm collar
    BOOST_TEST(feed_error("region_solid_fraction = 0.5\n").key() == "feed.region_solid_fraction");
}

BOOST_AUTO_TEST_CASE(the_resolved_case_carries_every_feed_key) {
    model::DemCase c = mono(10);
    c.feed.mode = model::FeedMode::holdup;
    c.feed.target_holdup = 4;
    c.feed.inlet_lateral_speed_m_s = 0.01;
    c.feed.stream_height_m = 12.5e-3;
    c.feed.region_solid_fraction = 0.2;
    std::istringstream in(input::resolved_toml(c));
    const toml::value v = toml::parse(in, "case.toml");
    BOOST_TEST(toml::find<std::string>(v, "feed", "mode") == "holdup");
    BOOST_TEST(toml::find<std::int64_t>(v, "feed", "target_holdup") == 4);
    BOOST_TEST(toml::find<double>(v, "feed", "inlet_lateral_speed_m_s") == 0.01);
    BOOST_TEST(toml::find<std::string>(v, "feed", "inlet_position") == "uniform");
    BOOST_TEST(toml::find<double>(v, "feed", "stream_height_mm") == c.feed.stream_height_m * 1e3);  // fmt writes the shortest exact form
    BOOST_TEST(toml::find<double>(v, "feed", "region_solid_fraction") == 0.2);
}

BOOST_AUTO_TEST_SUITE_END()
