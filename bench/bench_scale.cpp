#include "bench/bench_scale.h"

#include "bench/bench_materials.h"
#include "dem/charging/charging_setup.h"
#include "dem/engine/engine.h"
#include "dem/run/charger_setup.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "io/table.h"
#include "study/job/dem_job.h"
#include "study/job/dem_job_steps.h"

#ifdef TRIBO_HAVE_LIGGGHTS
#include "dem/liggghts/liggghts_run.h"
#include <mpi.h>
#endif

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <unistd.h>

namespace tribo::bench {

namespace {
using engine::Engine;
using engine::Vec3;

// Resident memory of this process [bytes], from /proc/self/status (VmRSS).
double resident_bytes() {
    std::ifstream in("/proc/self/status");
    std::string key;
    while (in >> key) {
        if (key == "VmRSS:") {
            double kb = 0.0;
            in >> kb;
            return kb * 1024.0;
        }
        std::string rest;
        std::getline(in, rest);
    }
    return std::nan("");
}

struct BedTiming {
    int particles;
    double seconds, particle_steps_per_s, bytes_per_particle;
};

BedTiming time_bed(int n, long steps) {
    const double r = bench::radius_m, R = 9.5e-3 * std::sqrt(n / 3000.0);
    model::Species sp;
    sp.name = "PTFE-1.59", sp.material = "PTFE", sp.radius_m = r;
    sp.mass_kg = contact::sphere_mass(r, bench::ptfe.density_kg_m3);
    sp.inertia_kg_m2 = contact::sphere_inertia(sp.mass_kg, r);
    engine::WallSet walls;
    walls.tube.emplace(R, 0.0, 1.0);
    walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
    engine::EngineSettings s;
    s.dt_s = bench::dt_s;
    const double m0 = resident_bytes();
    Engine e({sp}, {contact::particle_pair(bench::ptfe, r, bench::ptfe, r, bench::friction, bench::restitution)},
             {contact::particle_wall(bench::ptfe, r, bench::aluminium, bench::friction, bench::restitution)}, walls, s);
    // Hexagonal layers as `tribo bench dem` builds its bed, in the wider cylinder.
    const double a = 2 * r + 0.3e-3, rmax = R - r - 1e-5;
    const int span = static_cast<int>(std::ceil(R / a)) + 1;
    int id = 0;
    for (int layer = 0; id < n; ++layer) {
        const double off = (layer % 2) * 0.5 * a;
        for (int i = -span; i <= span && id < n; ++i)
            for (int j = -span; j <= span && id < n; ++j) {
                const double px = i * a + off, py = j * a + off;
                if (std::hypot(px, py) <= rmax) e.insert(0, id++, Vec3(px, py, r + 1e-5 + layer * a), Vec3::Zero());
            }
    }
    for (int k = 0; k < 3000; ++k) e.step();
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) e.step();
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {n, sec, double(n) * steps / sec, (resident_bytes() - m0) / n};
}
}  // namespace

void run_bench_scale(const study::Context& ctx, const BenchScaleOptions& o) {
    int rank = 0;
    [[maybe_unused]] int ranks = 1;  // MPI ranks (the LIGGGHTS part only)
#ifdef TRIBO_HAVE_LIGGGHTS
    if (!o.no_liggghts) {
        study::ensure_mpi();
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    }
#endif
    if (rank == 0) {
        io::TextTable t;
        t.header = {"our engine, dense bed", "particles", "steps", "wall [s]", "particle-steps/s", "memory [B/particle]"};
        for (int n : {3000, 30000, 100000}) {
            if (!o.quiet) std::cerr << fmt::format("  our engine: dense bed of {} particles\n", n);
            const BedTiming b = time_bed(n, o.steps);
            t.rows.push_back({"", std::to_string(n), std::to_string(o.steps), fmt::format("{:.2f}", b.seconds),
                              fmt::format("{:.3g}", b.particle_steps_per_s), fmt::format("{:.0f}", b.bytes_per_particle)});
        }
        std::cout << t.str();
    }
#ifdef TRIBO_HAVE_LIGGGHTS
    if (o.no_liggghts) return;
    const std::string file = o.large_case.empty() ? ctx.cases_dir + "/scale/large-column.toml" : o.large_case;
    model::DemCase c = input::load_dem_case(file);
    c.charging.near_field = false;
    const input::MaterialLibrary lib = input::case_library(c);
    const run::ChargerModel m = run::build_charger(c, lib);
    study::DemJobOptions jo;
    study::DemJobResult dt;
    engine::EngineSettings settings;
    study::job_steps::choose_time_step(c, jo, m, settings, dt);
    struct Timing {
        double seconds = 0.0, bookkeeping = 0.0, bytes = 0.0, total = 0.0;  // timed steps; bookkeeping and total: whole run
        long steps = 0;
        int particles = 0;
    };
    const auto time_on = [&](MPI_Comm comm) {
        const std::string work =
            (std::filesystem::temp_directory_path() / fmt::format("tribo-bench-scale-{}", ::getpid())).string();
        if (rank == 0) std::filesystem::create_directories(work);
        MPI_Barrier(comm);
        liggghts::LiggghtsOptions lo;
        lo.comm = comm;
        lo.dt_s = settings.dt_s;
        lo.work_dir = work;
        if (c.charging.enabled) lo.channels = charging::load_channels(c);
        lo.max_steps = o.steps + std::max(1L, std::lround(c.run.holdup_interval_s / settings.dt_s));  // + the set-up chunk
        const double m0 = resident_bytes();
        const liggghts::LiggghtsResult r = liggghts::run_liggghts(c, m, lib, lo);
        double bytes = resident_bytes() - m0, all = 0.0;
        MPI_Reduce(&bytes, &all, 1, MPI_DOUBLE, MPI_SUM, 0, comm);
        Timing t;
        t.seconds = r.timed_seconds, t.steps = r.timed_steps, t.bookkeeping = r.bookkeeping_seconds, t.particles = r.run.inserted;
        t.total = r.run.wall_seconds;
        t.bytes = all / std::max(1, r.run.inserted);
        return t;
    };
    if (!o.quiet && rank == 0) std::cerr << fmt::format("  LIGGGHTS: {} on 1 rank\n", c.name);
    Timing one;
    if (rank == 0) one = time_on(MPI_COMM_SELF);
    MPI_Barrier(MPI_COMM_WORLD);
    Timing many;
    if (ranks > 1) {
        if (!o.quiet && rank == 0) std::cerr << fmt::format("  LIGGGHTS: {} on {} ranks\n", c.name, ranks);
        many = time_on(MPI_COMM_WORLD);
    }
    if (rank != 0) return;
    io::TextTable t;
    t.header = {"LIGGGHTS engine", "ranks", "particles", "steps", "wall [s]", "particle-steps/s", "our bookkeeping",
                "efficiency", "memory [B/particle]"};
    const auto row = [&](const Timing& x, int n) {
        t.rows.push_back({c.name, std::to_string(n), std::to_string(x.particles), std::to_string(x.steps),
                          fmt::format("{:.2f}", x.seconds), fmt::format("{:.3g}", double(x.particles) * x.steps / x.seconds),
                          fmt::format("{:.1f}%", 100.0 * x.bookkeeping / (n * x.total)),
                          fmt::format("{:.2f}", one.seconds / (n * x.seconds)),
                          // After the 1-rank run rank 0's heap is reused, so only that run's growth is its own.
                          n == 1 ? fmt::format("{:.0f}", x.bytes) : std::string("-")});
    };
    row(one, 1);
    if (ranks > 1) row(many, ranks);
    std::cout << t.str()
              << "efficiency = T_1 / (N T_N) over the timed steps (after the first hold-up interval, whose run holds "
                 "LIGGGHTS' set-up), LIGGGHTS, our fixes and the driver together; our bookkeeping: the share of the whole "
                 "run's rank time spent in our fixes; memory: the growth of resident memory over the 1-rank run, per particle\n";
#else
    (void)ctx;
    if (!o.no_liggghts) std::cout << "LIGGGHTS engine not built: no LIGGGHTS figures\n";
#endif
}

}  // namespace tribo::bench
