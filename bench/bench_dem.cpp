#include "bench/bench_dem.h"

#include "bench/bench_kernels.h"
#include "bench/bench_materials.h"
#include "bench/bench_reduced.h"
#include "numerics/byte_digest.h"

#include "dem/engine/engine.h"
#include "dem/geometry/stl_writer.h"
#include "io/child_process.h"
#include "io/table.h"
#include "model/input_error.h"

#include <fmt/format.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <sstream>

namespace tribo::bench {

using namespace tribo::study;
using namespace tribo::io;

namespace fs = std::filesystem;
using engine::Engine;
using engine::Vec3;

namespace {

// Short names for the benchmarks' materials and settings (bench_materials.h).
const model::Material& bench_ptfe = bench::ptfe;
const model::Material& bench_alu = bench::aluminium;
constexpr double r_p = bench::radius_m, dt = bench::dt_s, mu = bench::friction, e_rest = bench::restitution;

struct Workload {
    std::string name;
    std::vector<Vec3> positions;
    std::vector<Vec3> velocities;
    bool baffle;
    long steps;
};

model::Species bench_species() {
    model::Species s;
    s.name = "PTFE-1.59";
    s.material = "PTFE";
    s.radius_m = r_p;
    s.mass_kg = contact::sphere_mass(r_p, bench_ptfe.density_kg_m3);
    s.inertia_kg_m2 = contact::sphere_inertia(s.mass_kg, r_p);
    return s;
}

Engine make_engine(bool baffle, double tube_bottom, double tube_top, int lanes = 0) {
    engine::WallSet walls;
    walls.tube.emplace(9.5e-3, tube_bottom, tube_top);
    walls.planes.emplace_back(Vec3(0, 0, tube_bottom), Vec3::UnitZ());
    if (baffle) {
        geometry::HelicoidBaffleParams b;
        b.twist = 270.0 * std::numbers::pi / 180.0;
        walls.baffle.emplace(b);
    }
    engine::EngineSettings s;
    s.dt_s = dt;
    s.lanes = lanes;
    return Engine({bench_species()}, {contact::particle_pair(bench_ptfe, r_p, bench_ptfe, r_p, mu, e_rest)},
                  {contact::particle_wall(bench_ptfe, r_p, bench_alu, mu, e_rest)}, walls, s);
}

// Random sequential placement without overlap (fixed seed), centres inside r < 9.4 mm - r.
std::vector<Vec3> place(int n, double z_lo, double z_hi, unsigned long seed) {
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), seed);
    std::vector<Vec3> x;
    const double rmax = 9.4e-3 - r_p;
    while (static_cast<int>(x.size()) < n) {
        const double rho = rmax * std::sqrt(gsl_rng_uniform(rng.get())), th = 2 * std::numbers::pi * gsl_rng_uniform(rng.get());
        const Vec3 c(rho * std::cos(th), rho * std::sin(th), z_lo + r_p + (z_hi - z_lo - 2 * r_p) * gsl_rng_uniform(rng.get()));
        bool ok = true;
        for (const Vec3& o : x)
            if ((o - c).squaredNorm() < 4 * r_p * r_p) {
                ok = false;
                break;
            }
        if (ok) x.push_back(c);
    }
    return x;
}

Workload charger_workload() {
    Workload w{"charger", place(300, 55e-3, 145e-3, 1), {}, true, 40000};
    w.velocities.assign(w.positions.size(), Vec3(0, 0, -0.08));
    return w;
}

// Settles 3000 spheres from a loose lattice in the cylinder (not timed).
Workload bed_workload(bool quiet) {
    std::vector<Vec3> x;
    const double a = 2 * r_p + 0.3e-3, rmax = 9.5e-3 - r_p - 1e-5;
    for (int layer = 0; static_cast<int>(x.size()) < 3000; ++layer) {
        const double off = (layer % 2) * 0.5 * a;
        for (int i = -4; i <= 4 && static_cast<int>(x.size()) < 3000; ++i)
            for (int j = -4; j <= 4 && static_cast<int>(x.size()) < 3000; ++j) {
                const double px = i * a + off, py = j * a + off;
                if (std::hypot(px, py) <= rmax) x.emplace_back(px, py, r_p + 1e-5 + layer * a);
            }
    }
    Engine e = make_engine(false, 0.0, 1.0);
    for (std::size_t k = 0; k < x.size(); ++k) e.insert(0, static_cast<int>(k), x[k], Vec3::Zero());
    const auto t0 = std::chrono::steady_clock::now();
    // Settled: the kinetic energy below 1e-6 of the bed's potential energy above its floor.
    const double potential = e.energy().potential;
    for (long k = 0; k < 200000; ++k) {
        e.step();
        if (k % 5000 == 4999) {
            if (!quiet) std::cerr << fmt::format("\r  settling the bed: {:.2f} s simulated", e.time()) << std::flush;
            if (k > 20000 && e.energy().kinetic < 1e-6 * potential) break;
        }
    }
    if (!quiet)
        std::cerr << fmt::format("\r  settled the bed in {:.1f} s (kinetic energy {:.2e} J)\n",
                                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                                 e.energy().kinetic);
    Workload w{"dense bed", {}, {}, false, 10000};
    for (int s : e.particles().active_slots) {
        w.positions.push_back(e.particles().motion[s].position);
        w.velocities.push_back(e.particles().motion[s].velocity);
    }
    return w;
}

// Saves or loads a settled bed (binary doubles: n, then x, y, z, vx, vy, vz per particle), so
// that quick iterations need not settle it again. Only a cache: delete it when the physics changes.
void save_bed(const fs::path& file, const Workload& w) {
    std::ofstream out(file, std::ios::binary);
    const double n = static_cast<double>(w.positions.size());
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    for (std::size_t k = 0; k < w.positions.size(); ++k) {
        out.write(reinterpret_cast<const char*>(w.positions[k].data()), 3 * sizeof(double));
        out.write(reinterpret_cast<const char*>(w.velocities[k].data()), 3 * sizeof(double));
    }
    if (!out) throw InputError(file.string(), "--bed-cache", file.string(), "could not write the settled bed");
}

bool load_bed(const fs::path& file, Workload& w) {
    // A FIFO or a device would block or never end: only a regular file is a cache.
    if (fs::exists(file) && !fs::is_regular_file(file))
        throw InputError(file.string(), "--bed-cache", file.string(), "is not a regular file");
    std::ifstream in(file, std::ios::binary);
    double n = 0.0;
    if (!in.read(reinterpret_cast<char*>(&n), sizeof n) || n != 3000.0) return false;
    w = Workload{"dense bed", std::vector<Vec3>(3000), std::vector<Vec3>(3000), false, 10000};
    for (std::size_t k = 0; k < w.positions.size(); ++k) {
        in.read(reinterpret_cast<char*>(w.positions[k].data()), 3 * sizeof(double));
        in.read(reinterpret_cast<char*>(w.velocities[k].data()), 3 * sizeof(double));
    }
    return static_cast<bool>(in);
}

struct Timing {
    double seconds;
    double particle_steps_per_s;
    double contacts_per_s;
    std::uint64_t digest;  // FNV-1a of the final positions, velocities and spins (determinism check)
};

// Every run's time in run order, and the ratio of each tribo run to the LIGGGHTS run right
// after it (the two saw nearly the same machine) with their median: on a shared machine the
// spread says how far to trust the table's fastest-of-each ratio.
std::string run_spread(const std::string& name, const std::vector<double>& tribo_s, const std::vector<double>& liggghts_s) {
    auto join = [](const std::vector<double>& v, int digits) {
        std::string out;
        for (std::size_t k = 0; k < v.size(); ++k) out += (k ? " / " : "") + fmt::format("{:.{}f}", v[k], digits);
        return out;
    };
    std::string line = fmt::format("{}: tribo runs {} s", name, join(tribo_s, 2));
    if (!liggghts_s.empty() && liggghts_s.size() == tribo_s.size()) {
        std::vector<double> ratio;
        for (std::size_t k = 0; k < tribo_s.size(); ++k) ratio.push_back(liggghts_s[k] / tribo_s[k]);
        std::vector<double> sorted = ratio;
        gsl_sort(sorted.data(), 1, sorted.size());
        line += fmt::format(", LIGGGHTS runs {} s; tribo / LIGGGHTS run by run {} (median {:.2f})", join(liggghts_s, 2),
                            join(ratio, 2), gsl_stats_median_from_sorted_data(sorted.data(), 1, sorted.size()));
    }
    return line + "\n";
}

std::uint64_t state_digest(const Engine& e) {
    numerics::ByteDigest d;
    auto add = [&d](const Vec3& v) { d.add(v.data(), 3 * sizeof(double)); };
    for (int s : e.particles().active_slots) {
        add(e.particles().motion[s].position);
        add(e.particles().motion[s].velocity);
        add(e.particles().motion[s].angular_velocity);
    }
    return d.h;
}

Timing time_tribo(const Workload& w, int lanes) {
    Engine e = w.baffle ? make_engine(true, -30e-3, 150e-3, lanes) : make_engine(false, 0.0, 1.0, lanes);
    for (std::size_t k = 0; k < w.positions.size(); ++k) e.insert(0, static_cast<int>(k), w.positions[k], w.velocities[k]);
    const long c0 = e.contact_evaluations();
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < w.steps; ++k) e.step();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return {s, double(w.positions.size()) * w.steps / s, double(e.contact_evaluations() - c0) / s, state_digest(e)};
}

// LIGGGHTS 3.8 (Debian package `liggghts`): the same workload from a data file and a deck.
std::string liggghts_data(const Workload& w) {
    std::string s = fmt::format("LIGGGHTS data file written by tribo bench dem ({})\n\n{} atoms\n2 atom types\n\n"
                                "-0.0100 0.0100 xlo xhi\n-0.0100 0.0100 ylo yhi\n{} {} zlo zhi\n\nAtoms\n\n",
                                w.name, w.positions.size(), w.baffle ? -0.031 : -0.001, w.baffle ? 0.151 : 1.0);
    for (std::size_t k = 0; k < w.positions.size(); ++k)
        s += fmt::format("{} 1 {:.9e} {} {:.12e} {:.12e} {:.12e}\n", k + 1, 2 * r_p, bench_ptfe.density_kg_m3,
                         w.positions[k].x(), w.positions[k].y(), w.positions[k].z());
    s += "\nVelocities\n\n";
    for (std::size_t k = 0; k < w.velocities.size(); ++k)
        s += fmt::format("{} {:.12e} {:.12e} {:.12e} 0 0 0\n", k + 1, w.velocities[k].x(), w.velocities[k].y(),
                         w.velocities[k].z());
    return s;
}

std::string find_liggghts() {
    for (const char* name : {"liggghts", "lmp_auto", "liggghts-3.8"})
        if (std::string path = io::find_in_path(name); !path.empty()) return path;
    return "";
}

// Runs a deck in `dir`; returns the loop time LIGGGHTS reports for the timed run, or < 0.
double run_liggghts(const std::string& exe, const fs::path& dir, const std::string& deck, std::string& log_tail) {
    // No shell: the program and its arguments go to execve as they are, in `dir`.
    const fs::path output = dir / "liggghts-output.txt";
    const int status = io::run_child({exe, "-in", deck, "-log", "none"}, {dir.string(), "", output.string()});
    std::ifstream in(output, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    std::string out = text.str();
    if (status != 0) out += fmt::format("\n(exit status {})\n", status);
    log_tail = out.size() > 1500 ? out.substr(out.size() - 1500) : out;
    // "Loop time of 12.34 on 1 procs for 40000 steps with 300 atoms": the last one is the timed run.
    const std::regex re("Loop time of ([0-9.eE+-]+) on");
    double last = -1.0;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), re); it != std::sregex_iterator(); ++it)
        last = std::stod((*it)[1]);
    return last;
}

// A fresh folder under the temporary directory (mkdtemp: never an existing one), removed with
// everything in it when the benchmark ends or throws.
class ScratchFolder {
public:
    ScratchFolder() = default;
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    ~ScratchFolder() {
        std::error_code ec;
        if (!path_.empty()) fs::remove_all(path_, ec);
    }
    fs::path make() {
        std::string name = (fs::temp_directory_path() / "tribo-bench-XXXXXX").string();
        if (!::mkdtemp(name.data()))
            throw std::runtime_error(fmt::format("cannot make a temporary folder {}: {}", name, std::strerror(errno)));
        path_ = name;
        return path_;
    }

private:
    fs::path path_;
};

}  // namespace

void run_bench_dem(const study::Context& ctx, const BenchDemOptions& o) {
    if (o.workload != "charger" && o.workload != "bed" && o.workload != "all")
        throw InputError("command line", "--workload", o.workload, "expected charger, bed or all");
    const fs::path decks = o.decks.empty() ? fs::path(ctx.cases_dir) / ".." / "bench" / "liggghts" : fs::path(o.decks);
    const std::string exe = o.no_liggghts || o.steps > 0 ? "" : find_liggghts();
    std::vector<Workload> loads;
    if (o.workload != "bed") loads.push_back(charger_workload());
    if (o.workload != "charger") {
        Workload bed;
        if (o.bed_cache.empty() || !load_bed(o.bed_cache, bed)) {
            bed = bed_workload(o.quiet);
            if (!o.bed_cache.empty()) save_bed(o.bed_cache, bed);
        } else if (!o.quiet) {
            std::cerr << "  settled bed read from " << o.bed_cache << "\n";
        }
        loads.push_back(bed);
    }
    if (o.steps > 0)
        for (Workload& w : loads) w.steps = o.steps;
    TextTable t;
    t.header = {"workload", "particles", "steps", "tribo [s]", "tribo particle-steps/s", "tribo contacts/s",
                "LIGGGHTS [s]", "LIGGGHTS particle-steps/s", "tribo / LIGGGHTS"};
    ScratchFolder scratch;  // LIGGGHTS' inputs and output, removed on every way out
    fs::path work;
    std::size_t stl_triangles = 0;
    std::vector<std::uint64_t> digests;
    std::vector<std::string> spreads;
    if (!exe.empty()) {
        work = scratch.make();
        geometry::HelicoidBaffleParams b;
        b.twist = 270.0 * std::numbers::pi / 180.0;
        // The workload's mesh: 3 deg slices, face normal turning 16 deg per segment and
        // 60 deg steps round the edges keep every vertex on the exact surface and every
        // triangle within about 5 um of it (t/2 (1 - cos 8 deg) = 4.9 um).
        geometry::BaffleMeshOptions mesh;
        mesh.angle_step_deg = 3.0;
        mesh.face_step_deg = 16.0;
        mesh.edge_step_deg = 60.0;
        const geometry::HelicoidBaffle baffle(b);
        stl_triangles = geometry::mesh_baffle(baffle, mesh).triangles.size();
        geometry::write_baffle_stl(work / "baffle-270.stl", baffle, mesh);
        for (const char* deck : {"in.charger", "in.bed"})
            if (fs::exists(decks / deck)) fs::copy_file(decks / deck, work / deck, fs::copy_options::overwrite_existing);
    }
    for (const Workload& w : loads) {
        const bool charger = w.baffle;
        if (!exe.empty()) std::ofstream(work / (charger ? "charger.data" : "bed.data")) << liggghts_data(w);
        // Alternating runs, the fastest of each code: both see the same machine.
        Timing tr{1e300, 0.0, 0.0, 0};
        double lt = 1e300;
        bool liggghts_failed = false;
        std::vector<double> tribo_runs, liggghts_runs;  // [s], in run order
        for (int r = 0; r < o.repeat; ++r) {
            if (!o.quiet) std::cerr << fmt::format("  timing tribo: {} (run {} of {})\n", w.name, r + 1, o.repeat);
            const Timing t1 = time_tribo(w, o.lanes);
            tribo_runs.push_back(t1.seconds);
            if (t1.seconds < tr.seconds) tr = t1;
            if (exe.empty() || liggghts_failed) continue;
            if (!o.quiet) std::cerr << fmt::format("  timing LIGGGHTS: {} (run {} of {})\n", w.name, r + 1, o.repeat);
            std::string tail;
            const double l1 = run_liggghts(exe, work, charger ? "in.charger" : "in.bed", tail);
            if (l1 > 0) {
                lt = std::min(lt, l1);
                liggghts_runs.push_back(l1);
            } else {
                liggghts_failed = true;
                std::cerr << "LIGGGHTS did not report a loop time; its output ended with:\n" << tail << "\n";
            }
        }
        digests.push_back(tr.digest);
        spreads.push_back(run_spread(w.name, tribo_runs, liggghts_failed ? std::vector<double>{} : liggghts_runs));
        std::vector<std::string> row{w.name, std::to_string(w.positions.size()), std::to_string(w.steps),
                                     fixed(tr.seconds, 2), sci(tr.particle_steps_per_s, 3), sci(tr.contacts_per_s, 3)};
        if (!exe.empty() && !liggghts_failed) {
            row.insert(row.end(), {fixed(lt, 2), sci(double(w.positions.size()) * w.steps / lt, 3),
                                   fixed(lt / tr.seconds, 2)});
        } else if (!exe.empty()) {
            row.insert(row.end(), {"failed", "-", "-"});
        } else {
            row.insert(row.end(), {"-", "-", "-"});
        }
        t.rows.push_back(row);
    }
    const engine::LanePath path = engine::lane_path(o.lanes);
    std::cout << fmt::format("DEM benchmark, one core, dt = 3.76e-6 s (Release build), {} contacts per SIMD step ({}); "
                             "times: the fastest of {} alternating runs of each code\n",
                             engine::lane_count(path), engine::lane_path_name(path), o.repeat)
              << t.str();
    for (const std::string& line : spreads) std::cout << line;
    for (std::size_t k = 0; k < loads.size(); ++k)
        std::cout << fmt::format("tribo final state digest ({}): {:016x}\n", loads[k].name, digests[k]);
    if (exe.empty() && (o.no_liggghts || o.steps > 0))
        std::cout << "LIGGGHTS not run (" << (o.no_liggghts ? "--no-liggghts" : "--steps")
                  << "): only tribo was timed. The decks are in " << decks.string() << ".\n";
    else if (exe.empty())
        std::cout << "LIGGGHTS not found (Debian package `liggghts`): only tribo was timed. The decks are in "
                  << decks.string() << ".\n";
    else
        std::cout << "LIGGGHTS: " << exe << ", decks from " << decks.string() << ", run in a temporary folder, removed"
                  << fmt::format(" (same positions and velocities; STL baffle of {} triangles).\n", stl_triangles);
}

}  // namespace tribo::bench
