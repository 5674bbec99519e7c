// The LIGGGHTS engine (dem/liggghts) under MPI, launched by ctest as `mpiexec -n 1` and `-n 2`:
// particle-particle exchanges conserve charge to round-off on any rank count; a particle that
// changes rank keeps its charge and its contact history (the tallies that migrate with the atom
// equal the sums over the contact events, whose areas live in LIGGGHTS' contact history); one
// and two ranks give the same statistics within their CIs; the records of both engines pass the
// same reader with the same columns; and a sphere fed during a run starts on the same step on
// both engines.
#define BOOST_TEST_MODULE liggghts_mpi
#include <boost/test/unit_test.hpp>

#include "dem/charging/charging_setup.h"
#include "dem/liggghts/liggghts_run.h"
#include "dem/records/run_summary.h"
#include "dem/run/charger_setup.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/dem_result_files.h"
#include "reduced/dem_statistics.h"
#include "study/job/dem_job.h"
#include "verify/time_step.h"

#include <mpi.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

using namespace tribo;
namespace fs = std::filesystem;

namespace {

struct Mpi {
    Mpi() { MPI_Init(nullptr, nullptr); }
    ~Mpi() { MPI_Finalize(); }
};

int rank_of(MPI_Comm comm) {
    int r = 0;
    MPI_Comm_rank(comm, &r);
    return r;
}
int size_of(MPI_Comm comm) {
    int n = 1;
    MPI_Comm_size(comm, &n);
    return n;
}

// A folder made by rank 0 of `comm`, the same path on every rank.
std::string shared_folder(MPI_Comm comm, const std::string& what) {
    std::string path;
    if (rank_of(comm) == 0) {
        path = (fs::temp_directory_path() / ("tribo-liggghts-test-" + std::to_string(::getpid()) + "-" + what)).string();
        fs::remove_all(path);
        fs::create_directories(path);
    }
    int n = static_cast<int>(path.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, comm);
    path.resize(n);
    MPI_Bcast(path.data(), n, MPI_CHAR, 0, comm);
    return path;
}

// The MSSS PTFE/PVC sample cut to 30 + 30 particles generated above the baffle at once (the
// region feed), without the near field: a run of a few seconds that has particle-particle,
// tube and baffle contacts and a contact charge difference (Gamma) between the two species.
model::DemCase small_case() {
    model::DemCase c = input::load_dem_case(std::string(TRIBO_TEST_CASES_DIR) + "/samples/msss-ptfe-pvc.toml");
    for (auto& s : c.species) s.count = 30;
    c.feed.mode = model::FeedMode::region;
    c.charging.near_field = false;
    c.seed = 3;
    return c;
}

struct Run {
    liggghts::LiggghtsResult r;
    model::DemCase c;
    std::vector<std::pair<records::ParticleSnapshot, long>> snapshots;  // rank 0
};

Run run_small(MPI_Comm comm, bool walls_charge, const std::string& what, long snapshot_every = 0,
              const std::function<void(liggghts::LiggghtsOptions&)>& more = {}) {
    Run out;
    out.c = small_case();
    out.c.charger.baffle_mesh_step_deg = 6.0;  // a coarser baffle keeps the test short; the checks hold on any mesh
    const input::MaterialLibrary lib = input::case_library(out.c);
    const run::ChargerModel m = run::build_charger(out.c, lib);
    liggghts::LiggghtsOptions o;
    o.comm = comm;
    engine::EngineSettings settings;  // our engine's defaults, as a job takes them
    o.dt_s = verify::default_time_step(m, out.c.run.impact_speed_bound_m_s, settings.contact, settings.dashpot_velocity).dt_s;
    o.work_dir = shared_folder(comm, what);
    o.channels = charging::load_channels(out.c);
    o.walls_charge = walls_charge;
    o.snapshot_every = snapshot_every;
    o.snapshot = [&out](const records::ParticleSnapshot& snap, long step) { out.snapshots.emplace_back(snap, step); };
    if (more) more(o);
    out.r = liggghts::run_liggghts(out.c, m, lib, o);
    MPI_Barrier(comm);
    if (rank_of(comm) == 0) fs::remove_all(o.work_dir);  // LIGGGHTS' log and mesh
    return out;
}

// Three spheres of the SSSS sample fed 1/46 s apart into the bare tube without lateral spread:
// each falls freely through the tube, touching neither the tube nor another.
model::DemCase free_fall_case() {
    model::DemCase c = input::load_dem_case(std::string(TRIBO_TEST_CASES_DIR) + "/samples/ssss-ptfe-1.59.toml");
    c.species[0].count = 3;
    c.charger.baffle = false;
    c.feed.inlet_lateral_speed_m_s = 0.0;
    c.charging.near_field = false;
    return c;
}

// A case run as `tribo dem` runs it, on LIGGGHTS (every rank) into folder/liggghts and on our
// engine (rank 0 only) into folder/tribo.
struct BothEngines {
    study::DemJobResult liggghts, ours;
};
BothEngines run_both_engines(const model::DemCase& c, const std::string& folder) {
    BothEngines r;
    study::DemJobOptions o;
    o.quiet = true;
    o.engine = study::DemEngine::liggghts;
    o.out = folder + "/liggghts";
    r.liggghts = study::run_dem_job(c, o);
    if (rank_of(MPI_COMM_WORLD) != 0) return r;
    o.engine = study::DemEngine::tribo;
    o.out = folder + "/tribo";
    r.ours = study::run_dem_job(c, o);
    return r;
}

}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(Mpi);

BOOST_AUTO_TEST_SUITE(liggghts_mpi)

BOOST_AUTO_TEST_CASE(particle_exchanges_conserve_charge_and_migrating_particles_keep_their_history) {
    constexpr long every = 20000;  // about 46 ms between snapshots
    const Run run = run_small(MPI_COMM_WORLD, false, "conservation", every);
    if (rank_of(MPI_COMM_WORLD) != 0) return;  // rank 0 holds the gathered records
    const liggghts::LiggghtsResult& r = run.r;
    // Snapshots (VTU on this engine): one every `every` steps, gathered from every rank in id
    // order, every sphere inside the tube (its overlap with the wall a small fraction of r).
    BOOST_TEST(run.snapshots.size() == static_cast<std::size_t>(r.run.steps / every));
    const double R = run.c.charger.tube_inner_diameter_m / 2;
    for (const auto& [snap, step] : run.snapshots) {
        BOOST_TEST(step % every == 0);
        BOOST_TEST(snap.t_s == step * r.run.dt_s, boost::test_tools::tolerance(1e-12));
        for (std::size_t k = 0; k < snap.id.size(); ++k) {
            if (k > 0) BOOST_TEST(snap.id[k] > snap.id[k - 1]);  // each particle once, sorted
            BOOST_TEST(std::hypot(snap.position[k].x(), snap.position[k].y()) <= R - 0.9 * snap.radius[k]);
        }
    }
    // The first snapshot comes before any sphere can fall out (45 mm of baffle): all 60 inside,
    // and with no wall charging their charges still sum to the initial total (to round-off).
    BOOST_REQUIRE(!run.snapshots.empty());
    const records::ParticleSnapshot& first = run.snapshots.front().first;
    BOOST_TEST(first.id.size() == 60u);
    BOOST_REQUIRE(r.run.exited == 60);  // every particle left: every charge is an exit charge
    double q0 = 0.0, q0_abs = 0.0;
    for (const auto& s : run.c.species) q0 += s.count * s.initial_charge_C, q0_abs += s.count * std::abs(s.initial_charge_C);
    for (std::size_t ch = 0; ch < r.exit_charge.size(); ++ch) {
        double q = 0.0, q_abs = 0.0, moved = 0.0;
        for (std::size_t id = 0; id < r.run.particles.size(); ++id) {
            const double qi = r.exit_charge[ch][id];
            q += qi, q_abs += std::abs(qi);
            moved += std::abs(qi - run.c.species[r.run.particles[id].species].initial_charge_C);
        }
        BOOST_TEST(moved > 0.01 * q0_abs);  // the exchanges did move charge
        // Each exchange adds d to one particle and -d to the other (across ranks: the two
        // ranks' d are each other's negatives to the bit), so only the summation rounds:
        // 60 terms of size <= sum |q|, relative 1e-13 is far above 60 eps.
        BOOST_TEST(std::abs(q - q0) <= 1e-13 * std::max(q_abs, q0_abs));
        double q_first = 0.0;
        for (double qi : first.charge[ch]) q_first += qi;
        BOOST_TEST(std::abs(q_first - q0) <= 1e-13 * std::max(q_abs, q0_abs));  // the same 60-term bound
    }
    // The tallies migrate in per-atom properties, the event areas in LIGGGHTS' contact history:
    // per particle, the sum over its events equals its tally (two sums of the same dA, 1e-9).
    std::map<int, double> pp, pw;
    std::map<int, int> n_pp, n_pw;
    for (const engine::ContactEventRecord& e : r.events) {
        if (e.wall) {
            pw[e.particle_i] += e.area_sum_m2;
            ++n_pw[e.particle_i];
        } else {
            pp[e.particle_i] += e.area_sum_m2;
            pp[e.particle_j] += e.area_sum_m2;
            ++n_pp[e.particle_i], ++n_pp[e.particle_j];
        }
    }
    int with_pp = 0;
    for (const engine::ParticleStats& p : r.run.particles) {
        BOOST_TEST(pw[p.id] == p.area_wall, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(pp[p.id] == p.area_particle, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(n_pp[p.id] == p.n_particle_contacts);  // every contact begun was ended once
        BOOST_TEST(n_pw[p.id] == p.n_wall_contacts);
        with_pp += p.area_particle > 0.0;
    }
    BOOST_TEST(with_pp > 10);  // particle-particle contacts were there to be booked
    if (size_of(MPI_COMM_WORLD) > 1) BOOST_TEST(r.migrations > 0);  // and some particles did change rank
}

BOOST_AUTO_TEST_CASE(one_and_two_ranks_give_the_same_statistics_within_their_cis) {
    if (size_of(MPI_COMM_WORLD) < 2) return;  // the 2-rank launch compares itself with 1 rank
    const Run two = run_small(MPI_COMM_WORLD, true, "two");
    Run one;
    if (rank_of(MPI_COMM_WORLD) == 0) one = run_small(MPI_COMM_SELF, true, "one");
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank_of(MPI_COMM_WORLD) != 0) return;
    const records::RunSummary a = records::summarize(one.r.run), b = records::summarize(two.r.run);
    // Two runs of one sample (the trajectories part when the force sums round differently):
    // their means agree within the combined 95% half-width sqrt(h1^2 + h2^2) for a fixed pair of seeds.
    const auto agree = [](const numerics::MeanCI& x, const numerics::MeanCI& y) {
        return std::abs(x.mean - y.mean) <= std::hypot(x.half_width, y.half_width);
    };
    BOOST_TEST(agree(a.pw_area_rate_m2_s, b.pw_area_rate_m2_s));
    BOOST_TEST(agree(a.pp_area_rate_m2_s, b.pp_area_rate_m2_s));
    BOOST_TEST(agree(a.residence_s, b.residence_s));
    BOOST_TEST(one.r.run.inserted == two.r.run.inserted);  // the same sample, placed by the same draws
}

// A run stopped with a checkpoint (LIGGGHTS' restart file plus our state) and resumed on the same
// ranks ends like any run: every particle out, particle-particle exchanges conserving the total
// charge, and per particle the events' dA (pair bookkeeping in the restored contact history)
// equal to its tallies (in the restored per-atom properties), also for contacts open at the stop.
BOOST_AUTO_TEST_CASE(a_checkpointed_run_resumes_with_its_charges_and_contact_history) {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const std::string base = shared_folder(comm, "restart") + "/run";
    std::atomic<bool> stop{false};
    std::string state;
    constexpr long stop_at = 100000;  // about 0.12 s of 0.25: the sample is on the baffle, in contact
    const Run first = run_small(comm, false, "restart-a", stop_at, [&](liggghts::LiggghtsOptions& o) {
        o.stop = &stop;
        o.snapshot = [&](const records::ParticleSnapshot&, long step) { stop = step >= stop_at; };
        o.checkpoint_every_s = 1e9;  // only when stopped
        o.restart_base = base;
        o.checkpoint = [&](const std::string& s) { state = s; };
    });
    // Every rank resumes from rank 0's state.
    int n = static_cast<int>(state.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, comm);
    state.resize(n);
    MPI_Bcast(state.data(), n, MPI_CHAR, 0, comm);
    const Run second = run_small(comm, false, "restart-b", 0, [&](liggghts::LiggghtsOptions& o) {
        o.resume = &state;
        o.restart_base = base;
    });
    if (rank_of(comm) == 0) fs::remove_all(fs::path(base).parent_path());
    if (rank_of(comm) != 0) return;
    BOOST_TEST(first.r.run.interrupted);
    BOOST_TEST(first.r.run.steps >= stop_at);  // stopped at the first hold-up sample after the flag
    const liggghts::LiggghtsResult& r = second.r;
    BOOST_TEST(!r.run.interrupted);
    BOOST_REQUIRE(r.run.exited == 60);
    double q0 = 0.0, q_abs = 0.0;
    for (const auto& sp : second.c.species) q0 += sp.count * sp.initial_charge_C, q_abs += sp.count * std::abs(sp.initial_charge_C);
    for (const std::vector<double>& q : r.exit_charge) {
        double sum = 0.0;
        for (double qi : q) sum += qi;
        BOOST_TEST(std::abs(sum - q0) <= 1e-13 * q_abs);  // 60 terms, as for an uninterrupted run
    }
    std::map<int, double> pp, pw;
    std::map<int, int> n_pp, n_pw;
    const double t_stop = first.r.run.steps * r.run.dt_s;
    int spanning[2] = {0, 0};  // particle-particle, particle-wall
    for (const engine::ContactEventRecord& e : r.events) {
        spanning[e.wall ? 1 : 0] += e.t_start_s < t_stop && e.t_end_s > t_stop;
        if (e.wall) {
            pw[e.particle_i] += e.area_sum_m2;
            ++n_pw[e.particle_i];
        } else {
            pp[e.particle_i] += e.area_sum_m2, pp[e.particle_j] += e.area_sum_m2;
            ++n_pp[e.particle_i], ++n_pp[e.particle_j];
        }
    }
    // Contacts open across the checkpoint of both kinds: the pair history (LIGGGHTS' contact
    // history) and the wall blocks (per-atom properties) had to come back from the restart file.
    BOOST_TEST_MESSAGE("contacts open at the checkpoint: " << spanning[0] << " particle-particle, " << spanning[1] << " particle-wall");
    BOOST_TEST(spanning[0] >= 1);
    BOOST_TEST(spanning[1] >= 1);
    for (const engine::ParticleStats& p : r.run.particles) {
        BOOST_TEST(pw[p.id] == p.area_wall, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(pp[p.id] == p.area_particle, boost::test_tools::tolerance(1e-9));
        BOOST_TEST(n_pp[p.id] == p.n_particle_contacts);
        BOOST_TEST(n_pw[p.id] == p.n_wall_contacts);
    }
}

BOOST_AUTO_TEST_CASE(the_records_of_both_engines_pass_the_same_reader) {
    const model::DemCase c = small_case();
    const std::string folder = shared_folder(MPI_COMM_WORLD, "records");
    const BothEngines both = run_both_engines(c, folder);
    if (rank_of(MPI_COMM_WORLD) != 0) return;
    const reduced::PopulationInput a = reduced::read_dem_statistics(folder + "/liggghts", c);
    const reduced::PopulationInput b = reduced::read_dem_statistics(folder + "/tribo", c);
    BOOST_TEST(a.species.size() == b.species.size());
    // The same schema: each statistics file starts with the same comment and column lines.
    for (std::string_view f : model::statistics_files) {
        std::ifstream x(folder + "/liggghts/" + std::string(f)), y(folder + "/tribo/" + std::string(f));
        std::string lx, ly;
        for (int line = 0; line < 2; ++line) {
            std::getline(x, lx), std::getline(y, ly);
            BOOST_TEST(lx == ly, "file " << f << " line " << line + 1);
        }
    }
    BOOST_TEST(both.liggghts.run.exited == 60);
    fs::remove_all(folder);
}

// A sphere the feed inserts while the run goes starts its fall at its insertion time on both
// engines. In the bare tube without lateral spread, three spheres fed 1/46 s apart fall straight
// down, touching neither the tube nor each other: velocity Verlet under a constant force is
// exact, so each leaves on the first step k after its insertion with z_inlet - v0 t - g t^2 / 2
// + r < z_exit (t = k dt), on our engine and on LIGGGHTS alike. The first sphere enters at t = 0
// (before LIGGGHTS' first step), the other two during the run.
BOOST_AUTO_TEST_CASE(free_falling_spheres_leave_on_the_same_step_on_both_engines) {
    const model::DemCase c = free_fall_case();
    const std::string folder = shared_folder(MPI_COMM_WORLD, "free-fall");
    const BothEngines both = run_both_engines(c, folder);
    if (rank_of(MPI_COMM_WORLD) != 0) return;
    fs::remove_all(folder);
    const study::DemJobResult &lg = both.liggghts, &ours = both.ours;
    BOOST_REQUIRE(lg.run.exited == 3);
    BOOST_REQUIRE(ours.run.exited == 3);
    BOOST_REQUIRE(lg.run.dt_s == ours.run.dt_s);  // the same rule chose the step on both
    const run::ChargerModel m = run::build_charger(c, input::case_library(c));
    const double dt = ours.run.dt_s, g = -engine::EngineSettings{}.gravity.z(), v0 = c.feed.inlet_speed_m_s;
    const double r = m.species[0].radius_m;
    const auto bottom_above_exit = [&](long k) {  // z + r - z_exit after k steps of free fall [m]
        const double t = static_cast<double>(k) * dt;
        return m.z_inlet - v0 * t - 0.5 * g * t * t + r - m.z_exit;
    };
    long k = 0;
    while (bottom_above_exit(k) >= 0.0) ++k;
    // The two integrators round differently (about 1e-16 m on centres 0.1 m from the origin): the
    // exit step is theirs to agree on only where the fall crosses the plane far from a step's
    // end; 1e-9 m is seven orders above that round-off and 1/1000 of a step's 2.5 um.
    BOOST_REQUIRE(bottom_above_exit(k - 1) > 1e-9);
    BOOST_REQUIRE(bottom_above_exit(k) < -1e-9);
    const auto step = [dt](double t) { return std::lround(t / dt); };
    for (int id = 0; id < 3; ++id) {
        BOOST_TEST_CONTEXT("sphere " << id) {
            const engine::ParticleStats &a = lg.run.particles[id], &b = ours.run.particles[id];
            BOOST_TEST(step(a.t_insert) == step(b.t_insert));  // the feed's decisions agree
            BOOST_TEST(step(b.t_exit) - step(b.t_insert) == k);  // ours
            BOOST_TEST(step(a.t_exit) - step(a.t_insert) == k);  // LIGGGHTS
        }
    }
    BOOST_TEST(step(lg.run.particles[2].t_insert) > 0);  // two of the three were fed during the run
}

// The hold-up (particles inside) is sampled on the same steps on both engines: with the spheres
// of the test above on the same steps on both, every sample holds the same count, and the series
// end on the same step, the one on which the last sphere left.
BOOST_AUTO_TEST_CASE(both_engines_sample_the_hold_up_on_the_same_steps) {
    const std::string folder = shared_folder(MPI_COMM_WORLD, "hold-up");
    const BothEngines both = run_both_engines(free_fall_case(), folder);
    if (rank_of(MPI_COMM_WORLD) != 0) return;
    fs::remove_all(folder);
    const std::vector<run::HoldupSample>&a = both.liggghts.run.holdup, &b = both.ours.run.holdup;
    const double dt = both.ours.run.dt_s;
    BOOST_REQUIRE(b.size() > 100u);  // 0.14 s at 1 ms
    BOOST_REQUIRE_EQUAL(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        BOOST_TEST_CONTEXT("sample " << k) {
            BOOST_TEST(std::lround(a[k].t_s / dt) == std::lround(b[k].t_s / dt));
            BOOST_TEST(a[k].particles == b[k].particles);
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()
