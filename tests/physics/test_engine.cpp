// The DEM engine: closed forms, agreement with the verify stepper, conservation of mass and
// energy, determinism, and the charger's walls holding their particles.
#define BOOST_TEST_MODULE engine
#include <boost/test/unit_test.hpp>

#include "dem/engine/engine.h"
#include "dem/records/run_summary.h"
#include "dem/run/charger_run.h"
#include "dem/run/charger_setup.h"
#include "input/dem_case.h"
#include "model/input_error.h"
#include "verify/verlet_collision.h"

#include <cmath>
#include <numbers>
#include <random>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace tribo;
using namespace tribo::engine;
using model::Material;
namespace tt = boost::test_tools;

namespace {
const Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0};
const Material alu{"Aluminium", 70e9, 0.33, 2700.0};

tribo::model::Species species_of(const Material& m, double r) {
    tribo::model::Species s;
    s.name = m.name;
    s.material = m.name;
    s.radius_m = r;
    s.mass_kg = contact::sphere_mass(r, m.density_kg_m3);
    s.inertia_kg_m2 = contact::sphere_inertia(s.mass_kg, r);
    return s;
}

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

std::string write_temp(const std::string& name, const std::string& text) {
    const auto p = std::filesystem::temp_directory_path() / ("tribo-engine-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(p) << text;
    return p.string();
}
}  // namespace

BOOST_AUTO_TEST_SUITE(engine_physics)

BOOST_AUTO_TEST_CASE(sphere_settles_at_the_hertz_static_overlap) {
    const double r = 1.59e-3;
    const tribo::model::Species sp = species_of(ptfe, r);
    WallSet walls;
    walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
    EngineSettings s;
    s.dt_s = 2e-6;
    Engine e({sp}, {contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.2)}, {contact::particle_wall(ptfe, r, alu, 0.1, 0.2)},
             walls, s);
    e.insert(0, 0, Vec3(0, 0, r + 1e-5), Vec3::Zero());
    for (int k = 0; k < 100000; ++k) e.step();  // 0.2 s: thousands of contact periods at e = 0.2
    const double m = sp.mass_kg, g = 9.81;
    const double Y = contact::effective_youngs_modulus(ptfe, alu);
    const double expected = std::pow(3.0 * m * g / (4.0 * Y * std::sqrt(r)), 2.0 / 3.0);
    const double overlap = r - e.particles().motion[0].position.z();
    // Closed form of the static Hertz contact; the residual oscillation has decayed by
    // exp(-beta omega t) < 1e-30, and Verlet's static equilibrium is exact: 1e-6 is round-off
    // of positions ~1e-3 m against an overlap ~1e-8 m (1e-16 * 1e-3 / 1e-8 ~ 1e-11, with margin).
    BOOST_TEST(overlap == expected, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(two_body_collision_equals_the_verify_stepper) {
    const double r = 1.59e-3, v = 0.7, vt = 0.3, dt = 1e-6;
    const tribo::model::Species sp = species_of(ptfe, r);
    const auto pp = contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.5);
    verify::StepperCollisionInput c;
    c.pair = pp;
    c.radius_i = c.radius_j = r;
    c.mass_i = c.mass_j = sp.mass_kg;
    c.wall = false;
    c.normal_speed = v;
    c.tangential_speed = vt;
    c.dt = dt;
    c.phase = 0.3;
    const verify::StepperCollisionResult ref = verify::verlet_collision(c);

    EngineSettings s;
    s.dt_s = dt;
    s.gravity = Vec3::Zero();
    Engine e({sp}, {pp}, {contact::particle_wall(ptfe, r, alu, 0.1, 0.5)}, WallSet{}, s);
    // The stepper's set-up: i above j, back along the relative velocity so that they touch after
    // phase * dt on the line of centres; the centre of mass at rest.
    const Vec3 v_rel(vt, 0.0, -v);
    const int i = e.insert(0, 0, Vec3(-c.phase * dt * vt, 0, 2 * r + c.phase * dt * v), 0.5 * v_rel);
    const int j = e.insert(0, 1, Vec3::Zero(), -0.5 * v_rel);
    for (int k = 0; k < 200000; ++k) {
        e.step();
        if (e.particles().stats[i].n_particle_contacts > 0 &&
            (e.particles().motion[i].position - e.particles().motion[j].position).norm() > 2 * r + 1e-5)
            break;
    }
    const Vec3 dv = e.particles().motion[i].velocity - e.particles().motion[j].velocity;
    // The same kernels in the same order: equal to round-off (1e-12 relative; the engine
    // multiplies by 1/m where the stepper divides by m).
    BOOST_TEST(e.particles().stats[i].area_particle == ref.delta_area_sum_m2, tt::tolerance(1e-12));
    for (int d : {0, 2}) BOOST_TEST(dv[d] == ref.relative_velocity_after[d], tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(wall_collision_equals_the_verify_stepper) {
    const double r = 0.794e-3, v = 1.2, dt = 5e-7;
    const tribo::model::Species sp = species_of(ptfe, r);
    const auto pw = contact::particle_wall(ptfe, r, alu, 0.1, 0.5);
    verify::StepperCollisionInput c;
    c.pair = pw;
    c.radius_i = r;
    c.mass_i = sp.mass_kg;
    c.normal_speed = v;
    c.tangential_speed = 0.4;
    c.dt = dt;
    c.phase = 0.7;
    const verify::StepperCollisionResult ref = verify::verlet_collision(c);
    EngineSettings s;
    s.dt_s = dt;
    s.gravity = Vec3::Zero();
    WallSet walls;
    walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
    Engine e({sp}, {contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.5)}, {pw}, walls, s);
    const int i = e.insert(0, 0, Vec3(0, 0, r + c.phase * dt * v), Vec3(0.4, 0, -v));
    for (int k = 0; k < 100000 && !(e.particles().stats[i].n_wall_contacts > 0 && e.particles().motion[i].position.z() > r + 1e-6); ++k)
        e.step();
    // Equal to round-off: the same contact step, only a multiplication by 1/m instead of a division.
    BOOST_TEST(e.particles().stats[i].area_wall == ref.delta_area_sum_m2, tt::tolerance(1e-12));
    BOOST_TEST(e.particles().motion[i].velocity.z() / v == ref.normal_restitution, tt::tolerance(1e-12));
    BOOST_TEST(e.particles().motion[i].angular_velocity.y() == ref.rebound_spin_i, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(energy_balance_closes_in_a_closed_box) {
    // 40 spheres dropped into a closed tube (tube wall, floor, lid) lose their energy to the
    // dashpots and to friction; kinetic + potential + elastic + dissipated stays constant.
    const double r = 1.59e-3;
    const tribo::model::Species sp = species_of(ptfe, r);
    WallSet walls;
    walls.tube.emplace(9.5e-3, 0.0, 0.05);
    walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
    walls.planes.emplace_back(Vec3(0, 0, 0.05), -Vec3::UnitZ());
    EngineSettings s;
    s.dt_s = 5e-7;
    Engine e({sp}, {contact::particle_pair(ptfe, r, ptfe, r, 0.3, 0.5)}, {contact::particle_wall(ptfe, r, alu, 0.3, 0.5)},
             walls, s);
    int id = 0;
    for (int layer = 0; layer < 8; ++layer)
        for (int k = 0; k < 5; ++k) {
            const double a = 2.0 * M_PI * k / 5 + layer;
            e.insert(0, id++, Vec3(5e-3 * std::cos(a), 5e-3 * std::sin(a), 0.005 + 0.005 * layer),
                     Vec3(0.1 * std::sin(a), 0.05, -0.2));
        }
    const EnergyAccount start = e.energy();
    for (int k = 0; k < 200000; ++k) e.step();  // 0.1 s: the pile forms, many contacts end and start
    const EnergyAccount end = e.energy();
    const double residual = end.balance() - start.balance();
    BOOST_TEST_MESSAGE("energy: start " << start.mechanical() << " J, damping " << end.damping_work << " J, friction "
                                        << end.friction_work << " J, shear-stiffness work " << end.stiffness_work
                                        << " J, residual " << residual << " J");
    BOOST_TEST(end.damping_work > 0.2 * start.mechanical());  // both mechanisms take a real share:
    BOOST_TEST(end.friction_work > 0.1 * start.mechanical()); // the balance is not vacuous
    // Velocity Verlet keeps the energy to O(dt^2) and the dissipation sums converge at second
    // order (measured: 4.7e-4, 1.1e-4, 2.8e-5 of the energy at dt = 1e-6, 5e-7, 2.5e-7 s);
    // 1e-3 is the bound.
    BOOST_TEST(std::abs(residual) < 1e-3 * start.mechanical());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(charger_run)

namespace {
struct CountingObserver : EngineObserver {
    long inserts = 0, exits = 0;
    void on_insert(int) override { ++inserts; }
    void on_exit(int) override { ++exits; }
};
model::DemCase small_case(double pitch_deg, int count, std::uint64_t seed) {
    model::DemCase c = input::load_dem_case(cases_dir + "/dem/ptfe-1.59-mechanics.toml");
    c.species[0].count = count;
    c.charger.pitch_angle_deg = pitch_deg;
    c.seed = seed;
    return c;
}
}  // namespace

BOOST_AUTO_TEST_CASE(mass_balance_walls_hold_and_overlaps_are_bounded) {
    const model::DemCase c = small_case(270.0, 60, 3);
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    EngineSettings s;
    s.dt_s = 2.3e-6;
    CountingObserver counter;
    run::RunOptions o;
    o.seed = c.seed;
    long checks = 0, violations = 0;
    o.snapshot_every = 1;
    o.snapshot = [&](const Engine& e) {
        ++checks;
        if (e.active_count() != counter.inserts - counter.exits) ++violations;
        // No particle inside the baffle: the overlap with it stays a small fraction of r.
        const auto& p = e.particles();
        for (int slot : p.active_slots) {
            const auto q = m.walls.baffle->closest_point(p.motion[slot].position, 0.01);
            if (q.distance < m.walls.baffle->thickness() / 2 + 0.9 * p.radius[slot]) ++violations;
        }
    };
    const run::RunResult r = run::run_charger(c, m, s, &counter, o);
    BOOST_TEST(checks > 10000);
    BOOST_TEST(violations == 0);  // mass balance at every step; nobody in the baffle
    BOOST_TEST(r.inserted == 60);
    BOOST_TEST(r.exited == 60);   // all left through the bottom ...
    BOOST_TEST(r.escaped == 0);   // ... none sideways or over the collar
    // Energy bound of each contact: its relative speed at first touch plus one weight pressing;
    // 1.05 allows for the few-percent Verlet error of the overlap at this dt.
    BOOST_TEST(r.worst_overlap_ratio <= 1.05);
}

BOOST_AUTO_TEST_CASE(same_seed_same_result_bit_for_bit) {
    const model::DemCase c = small_case(360.0, 30, 11);
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    EngineSettings s;
    s.dt_s = 2.3e-6;
    run::RunOptions o;
    o.seed = c.seed;
    const run::RunResult a = run::run_charger(c, m, s, nullptr, o);
    const run::RunResult b = run::run_charger(c, m, s, nullptr, o);
    BOOST_REQUIRE_EQUAL(a.particles.size(), b.particles.size());
    for (std::size_t k = 0; k < a.particles.size(); ++k) {
        BOOST_TEST(a.particles[k].t_exit == b.particles[k].t_exit);  // exact equality on purpose
        BOOST_TEST(a.particles[k].area_wall == b.particles[k].area_wall);
        BOOST_TEST(a.particles[k].area_particle == b.particles[k].area_particle);
    }
    o.seed = c.seed + 1;
    const run::RunResult d = run::run_charger(c, m, s, nullptr, o);
    BOOST_TEST(d.particles[0].t_exit != a.particles[0].t_exit);  // the seed matters
}

// The baffle on its triangle mesh (charger.baffle_surface = "mesh", the surface LIGGGHTS gets):
// a wall query answers within the facets' deviation from the helicoid, with a unit normal from
// the mesh's nearest point to the centre, and a whole run keeps every sphere out of the mesh.
BOOST_AUTO_TEST_CASE(the_mesh_baffle_answers_within_its_facets_and_holds_the_spheres) {
    model::DemCase c = small_case(270.0, 30, 7);
    c.charger.baffle_surface = "mesh";
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    BOOST_REQUIRE(m.walls.baffle_mesh);
    WallSet exact = m.walls;
    exact.baffle_mesh.reset();
    const int w = m.walls.count() - 1;
    const double r = c.species[0].radius_m, R = m.tube_radius, H = c.charger.baffle_height_m;
    // The facets' largest deviation from the solid: the chord of the outer helix over one slice's
    // twist dtheta, R (1 - cos(dtheta / 2)), plus the bilinear patch's twist k ds dz / 4 (k = twist / H,
    // ds and dz one segment and one slice), the two parts of a ruled surface's interpolation error.
    const geometry::BaffleMeshResolution res = geometry::baffle_mesh_resolution(m.walls.baffle->segment(0), run::baffle_mesh_options(c.charger));
    const double twist = c.charger.pitch_angle_deg * std::numbers::pi / 180.0, k = twist / H;
    const double dtheta = twist / res.z_slices, ds = 2.0 * R / res.s_segments, dz = H / res.z_slices;
    const double bound = R * (1.0 - std::cos(dtheta / 2.0)) + k * ds * dz / 4.0;
    std::mt19937_64 gen(9);  // a fixed seed: the same points every run
    std::uniform_real_distribution<double> ux(-0.9 * R, 0.9 * R), uz(0.1 * H, 0.9 * H);
    int near = 0;
    double worst = 0.0;
    for (int n = 0; n < 20000; ++n) {
        const Vec3 p(ux(gen), ux(gen), uz(gen));
        const WallQuery a = exact.query(w, p, 2.0 * r), b = m.walls.query(w, p, 2.0 * r);
        // Face contacts (the rounded edges have their own 30-degree steps, edge_step_deg).
        if (!a.exact || a.surface_distance > r || a.surface_distance < 0.1 * r ||
            a.part != static_cast<int>(geometry::BafflePart::Face))
            continue;
        ++near;
        BOOST_REQUIRE(b.exact);
        worst = std::max(worst, std::abs(b.surface_distance - a.surface_distance));
        BOOST_TEST(b.normal.norm() == 1.0, tt::tolerance(1e-14));
        BOOST_TEST((b.point + b.surface_distance * b.normal - p).norm() <= 1e-15);  // the normal points at the centre
        BOOST_TEST(b.part == a.part);  // parts named by the helicoid
    }
    BOOST_TEST(near > 1000);
    BOOST_TEST(worst <= bound);
    BOOST_TEST(worst >= 0.1 * bound);  // the facets are really there (the mesh is not the helicoid)
    BOOST_TEST_MESSAGE("mesh - helicoid distance: worst " << worst << " m, bound " << bound << " m");

    EngineSettings s;
    s.dt_s = 2.3e-6;
    run::RunOptions o;
    o.seed = c.seed;
    long violations = 0;
    o.snapshot_every = 10;
    o.snapshot = [&](const Engine& e) {
        const auto& ps = e.particles();
        for (int slot : ps.active_slots) {
            const geometry::MeshPoint q = m.walls.baffle_mesh->nearest(ps.motion[slot].position);
            if (q.distance < 0.9 * ps.radius[slot]) ++violations;  // the energy bound keeps overlaps far below 0.1 r
        }
    };
    const run::RunResult run = run::run_charger(c, m, s, nullptr, o);
    BOOST_TEST(violations == 0);
    BOOST_TEST(run.exited == 30);
    BOOST_TEST(run.escaped == 0);
}

// The SIMD path (lane_path.h: SSE2, AVX2, AVX2 in AVX-512VL's registers, AVX-512; the AVX2 pair
// scan runs with four and eight lanes, the scalar one with two) only changes how many contacts
// share a SIMD step and in which registers: a whole charger run is the same bit for bit.
BOOST_AUTO_TEST_CASE(lane_width_does_not_change_a_run) {
    const model::DemCase c = small_case(270.0, 30, 5);
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    run::RunOptions o;
    o.seed = c.seed;
    std::vector<run::RunResult> runs;
    for (const int lanes : {0, 2, 4, 8}) {
        EngineSettings s;
        s.dt_s = 2.3e-6;
        s.lanes = lanes;  // each falls back to what the processor has (lane_path.h)
        runs.push_back(run::run_charger(c, m, s, nullptr, o));
    }
    for (std::size_t r = 1; r < runs.size(); ++r) {
        BOOST_REQUIRE_EQUAL(runs[r].particles.size(), runs[0].particles.size());
        for (std::size_t k = 0; k < runs[0].particles.size(); ++k) {
            BOOST_TEST(runs[r].particles[k].t_exit == runs[0].particles[k].t_exit);  // exact equality on purpose
            BOOST_TEST(runs[r].particles[k].area_wall == runs[0].particles[k].area_wall);
            BOOST_TEST(runs[r].particles[k].area_particle == runs[0].particles[k].area_particle);
            BOOST_TEST(runs[r].particles[k].max_impact_speed == runs[0].particles[k].max_impact_speed);
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(case_validation)

namespace {
std::string case_error(const std::string& body) {
    const std::string path = write_temp("case.toml", "[case]\nname = \"t\"\nseed = 1\nmaterials = \"" + cases_dir +
                                                         "/materials.toml\"\n" + body);
    try {
        input::load_dem_case(path);
    } catch (const InputError& e) {
        std::filesystem::remove(path);
        return e.what();
    }
    std::filesystem::remove(path);
    return "";
}
const std::string one_species = "[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 10\n";
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

BOOST_AUTO_TEST_CASE(good_case_loads) { BOOST_TEST(case_error(one_species).empty()); }

BOOST_AUTO_TEST_CASE(particle_larger_than_the_half_channel) {
    const std::string msg = case_error("[[species]]\nmaterial = \"PTFE\"\nradius_mm = 4.76\ncount = 10\n");
    BOOST_TEST(has(msg, "species[0].radius_mm"));
    BOOST_TEST(has(msg, "4.76"));
}

BOOST_AUTO_TEST_CASE(negative_feed_rate) {
    const std::string msg = case_error(one_species + "[feed]\nrate_per_s = -5\n");
    BOOST_TEST(has(msg, "feed.rate_per_s"));
    BOOST_TEST(has(msg, "-5"));
}

BOOST_AUTO_TEST_CASE(zero_pitch_angle) {
    const std::string msg = case_error(one_species + "[charger]\npitch_angle_deg = 0\n");
    BOOST_TEST(has(msg, "charger.pitch_angle_deg"));
}

BOOST_AUTO_TEST_CASE(baffle_surface_and_mesh_step) {
    const std::string bad_surface = case_error(one_species + "[charger]\nbaffle_surface = \"nurbs\"\n");
    BOOST_TEST(has(bad_surface, "charger.baffle_surface"));
    BOOST_TEST(has(bad_surface, "nurbs"));
    const std::string fine_step = case_error(one_species + "[charger]\nbaffle_mesh_step_deg = 0.2\n");
    BOOST_TEST(has(fine_step, "charger.baffle_mesh_step_deg"));
    BOOST_TEST(has(fine_step, "0.2"));
    BOOST_TEST(case_error(one_species + "[charger]\nbaffle_surface = \"mesh\"\nbaffle_mesh_step_deg = 2\n").empty());
}

BOOST_AUTO_TEST_CASE(unknown_key_and_unknown_material) {
    BOOST_TEST(has(case_error(one_species + "[charger]\ncolour = 3\n"), "charger.colour"));
    BOOST_TEST(has(case_error("[[species]]\nmaterial = \"Gold\"\nradius_mm = 1\ncount = 1\n"), "Gold"));
    BOOST_TEST(has(case_error("[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1\ncount = -3\n"), "count"));
}

BOOST_AUTO_TEST_SUITE_END()

#include "study/campaigns/sweep.h"

BOOST_AUTO_TEST_SUITE(parallel_runs)

BOOST_AUTO_TEST_CASE(thread_count_does_not_change_the_sweep) {
    // Runs are independent and each is deterministic: one worker or two give identical figures.
    model::DemCase base = input::load_dem_case(cases_dir + "/sweep/ptfe-3.18.toml");
    base.species[0].count = 12;
    study::SweepSettings s;
    s.pitches_deg = {180, 360};
    s.replicates = 2;
    s.quiet = true;
    s.jobs = 1;
    const auto one = study::run_sweep(base, s, nullptr);
    s.jobs = 2;
    const auto two = study::run_sweep(base, s, nullptr);
    BOOST_TEST(study::sweep_csv(one).find("nan") == std::string::npos);
    // Exact equality of every printed number (the wall times aside).
    // The column named wall_time_mean_s is blanked, wherever the header puts it.
    auto strip_wall = [](const std::string& csv) {
        std::string out;
        std::istringstream in(csv);
        std::string line;
        long wall = -1;
        while (std::getline(in, line)) {
            if (!line.empty() && line[0] != '#') {
                std::vector<std::string> cells;
                std::istringstream cs(line);
                for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
                if (wall < 0)
                    for (std::size_t i = 0; i < cells.size(); ++i)
                        if (cells[i] == "wall_time_mean_s") wall = static_cast<long>(i);
                if (wall >= 0 && static_cast<std::size_t>(wall) < cells.size()) cells[wall] = "-";
                line.clear();
                for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
            }
            out += line + "\n";
        }
        return out;
    };
    BOOST_TEST(strip_wall(study::sweep_csv(one)) == strip_wall(study::sweep_csv(two)));
    BOOST_TEST(study::welch_csv(one) == study::welch_csv(two));
    BOOST_TEST(study::sweep_outcomes_csv(one) == study::sweep_outcomes_csv(two));  // no wall time in it
}

BOOST_AUTO_TEST_SUITE_END()

#include "dem/records/contact_stats.h"

#include <sstream>

BOOST_AUTO_TEST_SUITE(contact_statistics)

BOOST_AUTO_TEST_CASE(counts_and_exposure_add_up) {
    // Every event of a particle that left is counted once in its time bin and once in the
    // all-times row, and the exposure of the all-times row is the summed residence time.
    const model::DemCase c = charger_run::small_case(270.0, 40, 5);
    const auto lib = input::MaterialLibrary::load(c.materials_path);
    const run::ChargerModel m = run::build_charger(c, lib);
    EngineSettings s;
    s.dt_s = 2.3e-6;
    records::EventCollector events;
    run::RunOptions o;
    o.seed = c.seed;
    const run::RunResult r = run::run_charger(c, m, s, &events, o);
    const model::ContactStatistics stats = records::contact_statistics(r, events.events, {"PTFE-1.59"}, 0.02);
    long long pw_binned = 0, pw_all = 0;
    double exposure_all = 0.0;
    for (const model::ContactStatisticsRow& row : stats.rows) {
        if (row.partner >= 0) continue;
        if (row.all_times()) pw_all += row.events, exposure_all = row.exposure_particle_s;
        else pw_binned += row.events;
    }
    long pw_events = 0;
    for (const auto& e : events.events) pw_events += e.wall ? 1 : 0;
    double residence = 0.0;
    for (const auto& p : r.particles) residence += p.t_exit - p.t_insert;
    BOOST_TEST(r.exited == 40);
    BOOST_TEST(pw_all == pw_events);  // every particle left, so every event counts
    BOOST_TEST(pw_binned == pw_all);
    BOOST_TEST(exposure_all == residence, tt::tolerance(1e-12));  // the same sum, in another order
}

BOOST_AUTO_TEST_SUITE_END()
