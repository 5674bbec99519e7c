#include "bench/bench_kernels.h"

#include "bench/bench_materials.h"
#include "bench/contact_samples.h"
#include "dem/contact/effective.h"
#include "dem/engine/lane_path.h"
#include "dem/engine/pair_batch.h"
#include "dem/engine/wall_batch.h"
#include "io/table.h"
#include "numerics/byte_digest.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace tribo::bench {

using namespace tribo::study;
using namespace tribo::io;

namespace {

using engine::LanePath;

// The bench's contacts: the workloads' spheres and settings (bench_materials.h) at the sample
// configurations of contact_samples.h (fresh, sticking and sliding springs).
constexpr double kernel_r = bench::radius_m, kernel_dt = bench::dt_s;
constexpr int block_contacts = engine::PairBlock::capacity;  // one full block
static_assert(engine::WallBlock::capacity == block_contacts);

// The results of a pair or a wall block (forces, area increases) and its histories, as a digest
// (every path must give the same one).
template <class Block>
std::uint64_t results_digest(const Block& b, const std::vector<contact::ContactHistory>& history) {
    numerics::ByteDigest d;
    d.add(b.fx, sizeof b.fx);
    d.add(b.fy, sizeof b.fy);
    d.add(b.fz, sizeof b.fz);
    d.add(b.area_increase, sizeof b.area_increase);
    d.add(history.data(), history.size() * sizeof(contact::ContactHistory));
    return d.h;
}

// One kernel on one path.
struct KernelTiming {
    double best_ns_per_contact = 1e300;
    std::uint64_t digest = 0;
};

// ns per contact of `repeats` evaluations of the block (evaluate(path) runs it once).
template <class Evaluate>
double time_block(Evaluate& evaluate, LanePath path, long repeats) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < repeats; ++k) evaluate(path);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s / repeats / block_contacts * 1e9;
}

}  // namespace

void run_bench_kernels(const study::Context& /*ctx*/, const BenchKernelsOptions& o) {
    const contact::PairParameters pp = contact::particle_pair(bench::ptfe, kernel_r, bench::ptfe, kernel_r,
                                                              bench::friction, bench::restitution);
    const contact::PairParameters pw =
        contact::particle_wall(bench::ptfe, kernel_r, bench::aluminium, bench::friction, bench::restitution);
    // One species, as in the DEM workloads (every lane has the same parameters); fixed
    // seeds of the sample configurations (contact_samples.h): the same contacts every run.
    engine::PairSamples pairs = engine::pair_samples(block_contacts, kernel_r, kernel_r, 1);
    engine::WallSamples walls = engine::wall_samples(block_contacts, kernel_r, kernel_r, 2);
    auto pair_block = std::make_unique<engine::PairBlock>();
    auto wall_block = std::make_unique<engine::WallBlock>();
    std::vector<contact::ContactHistory> pair_history = pairs.history, wall_history = walls.history;
    engine::PairBlock& pb = *pair_block;
    engine::WallBlock& wb = *wall_block;
    pb.n = wb.n = block_contacts;
    for (int c = 0; c < block_contacts; ++c) {
        pb.i[c] = 2 * c;
        pb.j[c] = 2 * c + 1;
        pb.params[c] = &pp;
        pb.history[c] = &pair_history[c];
        wb.slot[c] = c;
        wb.px[c] = walls.point[c].x();
        wb.py[c] = walls.point[c].y();
        wb.pz[c] = walls.point[c].z();
        wb.nx[c] = walls.normal[c].x();
        wb.ny[c] = walls.normal[c].y();
        wb.nz[c] = walls.normal[c].z();
        wb.params[c] = &pw;
        wb.history[c] = &wall_history[c];
    }
    const contact::ContactOptions options;
    const contact::DashpotVelocity mode = contact::DashpotVelocity::full_step_estimate;
    auto evaluate_pairs = [&](LanePath path) {
        engine::evaluate_pair_block(pb, path, pairs.motion.data(), pairs.radius.data(), options, kernel_dt, mode);
    };
    auto evaluate_walls = [&](LanePath path) {
        engine::evaluate_wall_block(wb, path, walls.motion.data(), walls.radius.data(), options, kernel_dt, mode);
    };
    std::vector<LanePath> paths;
    for (LanePath p : engine::all_lane_paths)
        if (engine::lane_path_supported(p)) paths.push_back(p);
    std::vector<KernelTiming> pair_t(paths.size()), wall_t(paths.size());
    // The results of one evaluation from the samples' histories, on each path.
    for (std::size_t q = 0; q < paths.size(); ++q) {
        pair_history = pairs.history;
        wall_history = walls.history;
        evaluate_pairs(paths[q]);
        evaluate_walls(paths[q]);
        pair_t[q].digest = results_digest(pb, pair_history);
        wall_t[q].digest = results_digest(wb, wall_history);
    }
    // Timing: the histories evolve from one evaluation to the next (the springs slide to
    // their Coulomb limit), which changes no branch: the kernels select in lanes.
    for (int r = 0; r < o.rounds; ++r)
        for (std::size_t q = 0; q < paths.size(); ++q) {
            const double tp = time_block(evaluate_pairs, paths[q], o.repeats);
            const double tw = time_block(evaluate_walls, paths[q], o.repeats);
            pair_t[q].best_ns_per_contact = std::min(pair_t[q].best_ns_per_contact, tp);
            wall_t[q].best_ns_per_contact = std::min(wall_t[q].best_ns_per_contact, tw);
        }
    const LanePath chosen = engine::lane_path(0);
    std::size_t def = 0;
    for (std::size_t q = 0; q < paths.size(); ++q)
        if (paths[q] == chosen) def = q;
    TextTable t;
    t.header = {"SIMD path", "lanes", "pair [ns/contact]", "pair vs default", "wall [ns/contact]", "wall vs default",
                "same results"};
    for (std::size_t q = 0; q < paths.size(); ++q) {
        const bool same = pair_t[q].digest == pair_t[def].digest && wall_t[q].digest == wall_t[def].digest;
        t.rows.push_back({std::string(engine::lane_path_name(paths[q])) + (q == def ? " (default)" : ""),
                          std::to_string(engine::lane_count(paths[q])), fixed(pair_t[q].best_ns_per_contact, 1),
                          fixed(pair_t[q].best_ns_per_contact / pair_t[def].best_ns_per_contact, 2),
                          fixed(wall_t[q].best_ns_per_contact, 1),
                          fixed(wall_t[q].best_ns_per_contact / wall_t[def].best_ns_per_contact, 2),
                          same ? "yes" : "NO"});
    }
    std::cout << fmt::format("Contact kernels alone, one core (Release build): one block of {} contacts (pair: PTFE "
                             "on PTFE; wall: PTFE on aluminium; r = 1.59 mm, dt = 3.76e-6 s) evaluated {} times per "
                             "round, data in L1 cache; the fastest of {} alternating rounds\n",
                             block_contacts, o.repeats, o.rounds)
              << t.str()
              << "A DEM step costs more per contact than this (the bodies come from memory, and the scan, the "
                 "booking and the integration add to it): see `tribo bench dem`.\n";
}

}  // namespace tribo::bench
