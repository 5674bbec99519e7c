// The LIGGGHTS engine (dem/liggghts) under MPI, launched by ctest as `mpiexec -n 1` and `-n 2`:
// particle-particle exchanges conserve charge to round-off on any rank count; a particle that
// changes rank keeps its charge and its contact history (the tallies that migrate with the atom
// equal the sums over the contact events, whose areas live in LIGGGHTS' contact history); one
// and two ranks give the same statistics within their CIs; and the records of both engines pass
// the same reader with the same columns.
#define BOOST_TEST_MODULE liggghts_mpi
#include <boost/test/unit_test.hpp>

#include "cases/dem_case.h"
#include "cases/unpublished.h"
#include "dem/charging/charging_setup.h"
#include "dem/liggghts/liggghts_run.h"
#include "dem/records/run_summary.h"
#include "dem/run/charger_setup.h"
#include "model/dem_result_files.h"
#include "reduced/dem_statistics.h"
#include "study/dem_job.h"
#include "verify/time_step.h"

#include <mpi.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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
    model::DemCase c = cases::load_dem_case(std::string(TRIBO_TEST_CASES_DIR) + "/samples/msss-ptfe-pvc.toml");
    for (auto& s : c.species) s.count = 30;
    c.feed.mode = model::FeedMode::region;
    c.charging.near_field = false;
    c.seed = 3;
    return c;
}

struct Run {
    liggghts::LiggghtsResult r;
    model::DemCase c;
};

Run run_small(MPI_Comm comm, bool walls_charge, const std::string& what) {
    Run out;
    out.c = small_case();
    const cases::MaterialLibrary lib = cases::case_library(out.c);
    const run::ChargerModel m = run::build_charger(out.c, lib);
    liggghts::LiggghtsOptions o;
    o.comm = comm;
    engine::EngineSettings settings;  // our engine's defaults, as a job takes them
    o.dt_s = verify::default_time_step(m, out.c.run.impact_speed_bound_m_s, settings.contact, settings.dashpot_velocity).dt_s;
    o.work_dir = shared_folder(comm, what);
    o.channels = charging::load_channels(out.c);
    o.walls_charge = walls_charge;
    o.mesh.angle_step_deg = 6.0;  // a coarser baffle keeps the test short; the checks hold on any mesh
    out.r = liggghts::run_liggghts(out.c, m, lib, o);
    MPI_Barrier(comm);
    if (rank_of(comm) == 0) fs::remove_all(o.work_dir);  // LIGGGHTS' log and mesh
    return out;
}

}  // namespace

BOOST_TEST_GLOBAL_FIXTURE(Mpi);

BOOST_AUTO_TEST_SUITE(liggghts_mpi)

BOOST_AUTO_TEST_CASE(particle_exchanges_conserve_charge_and_migrating_particles_keep_their_history) {
    const Run run = run_small(MPI_COMM_WORLD, false, "conservation");
    if (rank_of(MPI_COMM_WORLD) != 0) return;  // rank 0 holds the gathered records
    const liggghts::LiggghtsResult& r = run.r;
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

BOOST_AUTO_TEST_CASE(the_records_of_both_engines_pass_the_same_reader) {
    const model::DemCase c = small_case();
    const std::string folder = shared_folder(MPI_COMM_WORLD, "records");
    study::DemJobOptions o;
    o.quiet = true;
    o.engine = study::DemEngine::liggghts;
    o.out = folder + "/liggghts";
    const study::DemJobResult lr = study::run_dem_job(c, o);
    if (rank_of(MPI_COMM_WORLD) != 0) return;
    o.engine = study::DemEngine::tribo;
    o.out = folder + "/tribo";
    study::run_dem_job(c, o);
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
    BOOST_TEST(lr.run.exited == 60);
    fs::remove_all(folder);
}

BOOST_AUTO_TEST_SUITE_END()
