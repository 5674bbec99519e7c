#include "study/campaigns/crosscheck.h"
#include "study/calibration/area_consistent_kappa_case.h"

#include "dem/charging/charging_setup.h"
#include "dem/records/run_summary.h"
#include "dem/run/charger_setup.h"
#include "input/csv_table.h"
#include "input/dem_case.h"
#include "input/toml_lines.h"
#include "input/unpublished.h"
#include "io/interrupt.h"
#include "io/progress.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"
#include "numerics/statistics.h"
#include "study/job/dem_job.h"
#include "study/job/dem_job_steps.h"

#ifdef TRIBO_HAVE_LIGGGHTS
#include "dem/liggghts/liggghts_run.h"
#include <mpi.h>
#include <unistd.h>
#endif

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace tribo::study {

#ifndef TRIBO_HAVE_LIGGGHTS

std::vector<CrosscheckRow> write_crosscheck(const Context&, const CrosscheckSettings&, const std::atomic<bool>*) {
    throw InputError("command line", "crosscheck", "liggghts", "this tribo was built without the LIGGGHTS engine");
}

#else

namespace {

constexpr int quantities = 5;
const char* quantity_name[quantities] = {"PW area rate", "PP area rate", "mean residence", "mean hold-up",
                                         "bulk charge (avg set)"};
const char* quantity_unit[quantities] = {"m^2/s", "m^2/s", "s", "particles", "C"};

// The five values of one run, from its summary and its exit charges.
std::array<double, quantities> values_of(const records::RunSummary& s, double bulk_avg_C) {
    return {s.pw_area_rate_m2_s.mean, s.pp_area_rate_m2_s.mean, s.residence_s.mean, s.mean_holdup, bulk_avg_C};
}

// The three series: ours on the exact helicoid, LIGGGHTS (on its baffle mesh), and ours on the
// same mesh, which separates the mesh's effect (tribo-mesh - tribo) from the engines' (liggghts -
// tribo-mesh).
enum Series { ours = 0, on_liggghts = 1, ours_on_mesh = 2, engines = 3 };
const char* engine_name[engines] = {"tribo", "liggghts", "tribo-mesh"};
bool uses_mesh(int engine) { return engine != ours; }

struct RunValues {
    int case_index, engine, seed;  // engine: index into engine_name
    std::array<double, quantities> v;
    double wall_s;
};

RunValues run_one(const model::DemCase& base, int case_index, int engine, int seed) {
    model::DemCase c = base;
    c.seed = base.seed + static_cast<std::uint64_t>(seed);
    const auto t0 = std::chrono::steady_clock::now();
    RunValues out{case_index, engine, seed, {}, 0.0};
    int avg = -1;
    for (std::size_t k = 0; k < c.charging.channels.size(); ++k)
        if (c.charging.channels[k] == "avg") avg = static_cast<int>(k);
    if (engine != on_liggghts) {
        if (engine == ours_on_mesh) c.charger.baffle_surface = "mesh";
        DemJobOptions o;
        o.quiet = true;
        const DemJobResult r = run_dem_job(c, o);
        out.v = values_of(r.summary, avg >= 0 ? r.charges[avg].bulk_exit_C : std::nan(""));
    } else {
        const input::MaterialLibrary lib = input::case_library(c);
        const run::ChargerModel m = run::build_charger(c, lib);
        DemJobOptions o;
        DemJobResult dt;
        engine::EngineSettings settings;
        job_steps::choose_time_step(c, o, m, settings, dt);  // the same rule as our engine's
        liggghts::LiggghtsOptions lo;
        lo.comm = MPI_COMM_SELF;
        lo.dt_s = settings.dt_s;
        const std::filesystem::path work =
            std::filesystem::temp_directory_path() / fmt::format("tribo-crosscheck-{}-{}-{}", ::getpid(), case_index, seed);
        std::filesystem::create_directories(work);
        lo.work_dir = work.string();
        lo.channels = charging::load_channels(with_pp_area_ratios(c, lib));
        const liggghts::LiggghtsResult r = liggghts::run_liggghts(c, m, lib, lo);
        std::filesystem::remove_all(work);
        double bulk = 0.0;
        for (std::size_t id = 0; id < r.run.particles.size(); ++id)
            if (r.run.particles[id].t_exit >= 0.0 && avg >= 0) bulk += r.exit_charge[avg][id];
        out.v = values_of(records::summarize(r.run), avg >= 0 ? bulk : std::nan(""));
    }
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
}


// Every run so far as CSV: the cache after each round (OUT.cache/runs.csv) and runs.csv. The
// mesh step is that of the baffle mesh (empty for ours on the helicoid).
std::string runs_csv(const std::vector<RunValues>& all, const std::vector<model::DemCase>& cases) {
    io::CsvRows runs;
    runs.comment = "one line per run: the five values (SI units) and the wall time";
    runs.columns = {"case", "engine", "baffle_mesh_step_deg", "seed_offset", "pw_area_rate_m2_s", "pp_area_rate_m2_s",
                    "residence_s", "holdup_mean", "bulk_avg_C", "wall_s"};
    for (const RunValues& r : all) {
        const model::DemCase& c = cases[r.case_index];
        std::vector<std::string> row{c.name, engine_name[r.engine],
                                     uses_mesh(r.engine) ? fmt::format("{}", c.charger.baffle_mesh_step_deg) : "",
                                     std::to_string(r.seed)};
        for (double v : r.v) row.push_back(fmt::format("{:.17g}", v));  // exact: the cache resumes bit for bit
        row.push_back(fmt::format("{:.2f}", r.wall_s));
        runs.rows.push_back(row);
    }
    return runs.str();
}

// The cached runs of an earlier, interrupted cross-check of the same cases (none if no cache).
std::vector<RunValues> read_cache(const std::string& path, const std::vector<model::DemCase>& cases) {
    std::vector<RunValues> out;
    if (!std::filesystem::exists(path)) return out;
    const input::CsvTable t = input::CsvTable::load(path);
    const char* value_columns[quantities] = {"pw_area_rate_m2_s", "pp_area_rate_m2_s", "residence_s", "holdup_mean", "bulk_avg_C"};
    for (std::size_t k = 0; k < t.rows(); ++k) {
        int ci = -1;
        for (std::size_t c = 0; c < cases.size(); ++c)
            if (cases[c].name == t.text(k, "case")) ci = static_cast<int>(c);
        if (ci < 0) continue;  // a case no longer asked for
        int e = -1;
        for (int k2 = 0; k2 < engines; ++k2)
            if (t.text(k, "engine") == engine_name[k2]) e = k2;
        if (e < 0) throw InputError(path, "engine", t.text(k, "engine"), "expected tribo, liggghts or tribo-mesh");
        // A run on another mesh is not one of this cross-check's.
        if (uses_mesh(e) && t.number(k, "baffle_mesh_step_deg") != cases[ci].charger.baffle_mesh_step_deg) continue;
        RunValues r{ci, e, static_cast<int>(t.count(k, "seed_offset")), {}, 0.0};
        for (int q = 0; q < quantities; ++q) r.v[q] = t.empty(k, value_columns[q]) ? std::nan("") : std::stod(t.text(k, value_columns[q]));
        r.wall_s = t.number(k, "wall_s");
        out.push_back(r);
    }
    return out;
}

// The case without its baffle and with the inlet's lateral spread at the middle of its declared
// range, as the bare-tube report runs it (study/campaigns/bare_tube.h); without a spread no sphere would
// reach the tube wall from the straight inlet.
model::DemCase bare_tube_of(const model::DemCase& base) {
    constexpr const char* input = "inlet_lateral_speed";
    model::DemCase c = base;
    const model::DeclaredInputs decl = input::load_declared_inputs(c.unpublished_path);
    const model::DeclaredInput* d = input::find_input(decl, input);
    if (!d) throw InputError(c.unpublished_path, "input", input, "--bare-tube needs this declared input");
    const double v = 0.5 * (d->low + d->high);
    input::set_input(c, decl, input, v, "tribo crosscheck --bare-tube (the middle of its declared range)");
    c.charger.baffle = false;
    c.name = fmt::format("{}-no-baffle-lateral-{:.0f}mm_s", base.name, 1e3 * v);
    return c;
}

void check_settings(const CrosscheckSettings& s) {
    if (s.min_seeds < 2) throw InputError("command line", "--min-seeds", std::to_string(s.min_seeds), "must be at least 2 (a CI)");
    if (s.max_seeds < s.min_seeds)
        throw InputError("command line", "--max-seeds", std::to_string(s.max_seeds), "must be at least --min-seeds");
    if (!(s.target_fraction > 0.0 && s.target_fraction < 1.0))
        throw InputError("command line", "--target", fmt::format("{}", s.target_fraction), "must lie in (0, 1)");
}

// The cases as both engines run them, then (--bare-tube) each without its baffle.
std::vector<model::DemCase> crosscheck_cases(const Context& ctx, const CrosscheckSettings& s, const std::vector<std::string>& files) {
    std::vector<model::DemCase> cases;
    for (const std::string& f : files) {
        model::DemCase c = input::load_dem_case(f, ctx.materials_default());  // user case files, as tribo dem reads them
        c.charging.near_field = false;  // the LIGGGHTS engine has none: both run without it
        c.charger.baffle_mesh_step_deg = s.mesh_step_deg;  // the mesh LIGGGHTS gets
        liggghts::check_liggghts_case(c, input::case_library(c));
        cases.push_back(c);
    }
    if (s.bare_tube)
        for (std::size_t k = 0, n = cases.size(); k < n; ++k) cases.push_back(bare_tube_of(cases[k]));
    return cases;
}

// Every run so far and, per (case, series) at case * engines + series, the next seed offset.
struct SeriesRuns {
    std::vector<RunValues> all;
    std::vector<int> seeds;
};

SeriesRuns cached_runs(const std::string& cache, const std::vector<model::DemCase>& cases) {
    SeriesRuns runs{read_cache(cache, cases), std::vector<int>(cases.size() * engines, 0)};
    for (const RunValues& r : runs.all)
        runs.seeds[r.case_index * engines + r.engine] = std::max(runs.seeds[r.case_index * engines + r.engine], r.seed + 1);
    return runs;
}

// Mean and 95% CI half-width of quantity q over the seeds of one (case, series).
numerics::MeanCI series_stats(const SeriesRuns& runs, int ci, int engine, int q) {
    std::vector<double> x;
    for (const RunValues& r : runs.all)
        if (r.case_index == ci && r.engine == engine) x.push_back(r.v[q]);
    return numerics::mean_ci95(x);
}

// Done: min_seeds reached and every quantity's CI half-width under the target, or max_seeds reached.
bool converged(const SeriesRuns& runs, const CrosscheckSettings& s, int ci, int engine) {
    if (runs.seeds[ci * engines + engine] < s.min_seeds) return false;
    if (runs.seeds[ci * engines + engine] >= s.max_seeds) return true;
    for (int q = 0; q < quantities; ++q) {
        const numerics::MeanCI m = series_stats(runs, ci, engine, q);
        if (!(m.half_width <= s.target_fraction * std::abs(m.mean))) return false;
    }
    return true;
}

// The next round's jobs (case, engine, seed) of every series not yet converged.
std::vector<std::array<int, 3>> round_jobs(const std::vector<model::DemCase>& cases, const SeriesRuns& runs,
                                           const CrosscheckSettings& s, int ranks) {
    std::vector<std::array<int, 3>> jobs;  // case, engine, seed
    for (int ci = 0; ci < static_cast<int>(cases.size()); ++ci)
        for (int e = 0; e < engines; ++e)
            if (!converged(runs, s, ci, e) && !(e == ours_on_mesh && !cases[ci].charger.baffle))
                // A series below min_seeds gets there in one round; after that, one seed per rank.
                for (int k = 0, more = std::max(ranks, s.min_seeds - runs.seeds[ci * engines + e]);
                     k < more && runs.seeds[ci * engines + e] + k < s.max_seeds; ++k)
                    jobs.push_back({ci, e, runs.seeds[ci * engines + e] + k});
    return jobs;
}

// Runs this rank's share of the round's jobs and adds every rank's values to `runs`.
void run_round(const std::vector<std::array<int, 3>>& jobs, const std::vector<model::DemCase>& cases, int rank, int ranks,
               SeriesRuns& runs) {
    // Each rank takes every ranks-th job; the values go to every rank (all decide alike).
    std::vector<double> mine;
    for (std::size_t j = rank; j < jobs.size(); j += ranks) {
        const RunValues r = run_one(cases[jobs[j][0]], jobs[j][0], jobs[j][1], jobs[j][2]);
        mine.insert(mine.end(), {double(r.case_index), double(r.engine), double(r.seed)});
        mine.insert(mine.end(), r.v.begin(), r.v.end());
        mine.push_back(r.wall_s);
    }
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(ranks), displs(ranks, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int r = 1; r < ranks; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    std::vector<double> got(displs.back() + counts.back());
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, got.data(), counts.data(), displs.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    constexpr int width = 3 + quantities + 1;
    for (std::size_t k = 0; k + width <= got.size(); k += width) {
        RunValues r{int(got[k]), int(got[k + 1]), int(got[k + 2]), {}, got[k + width - 1]};
        for (int q = 0; q < quantities; ++q) r.v[q] = got[k + 3 + q];
        runs.all.push_back(r);
    }
    for (const auto& j : jobs) runs.seeds[j[0] * engines + j[1]] = std::max(runs.seeds[j[0] * engines + j[1]], j[2] + 1);
}

void print_progress(const std::vector<model::DemCase>& cases, const SeriesRuns& runs, const CrosscheckSettings& s,
                    std::chrono::steady_clock::time_point start) {
    int done = 0, total = 0;
    for (int ci = 0; ci < static_cast<int>(cases.size()); ++ci)
        for (int e = 0; e < engines; ++e)
            if (e != ours_on_mesh || cases[ci].charger.baffle) done += converged(runs, s, ci, e), ++total;
    std::cerr << io::progress_line(double(done) / total,
                                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                                   fmt::format("{} runs, {}/{} engine-cases converged", runs.all.size(), done, total))
              << std::flush;
}

// Rounds: every (case, series) gets `ranks` more seeds a round (one per rank; at first as many
// as min_seeds asks), until each of its quantities has a CI half-width under the target, or
// max_seeds. Rank 0 caches the runs after every round. Returns whether a signal stopped it.
bool run_rounds(const std::vector<model::DemCase>& cases, const CrosscheckSettings& s, const std::string& cache, int rank,
                int ranks, SeriesRuns& runs, const std::atomic<bool>* stop) {
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        const std::vector<std::array<int, 3>> jobs = round_jobs(cases, runs, s, ranks);
        if (jobs.empty()) return false;
        run_round(jobs, cases, rank, ranks, runs);
        if (rank == 0) {
            std::filesystem::create_directories(s.out + ".cache");
            io::write_file_atomically(cache, runs_csv(runs.all, cases));
        }
        if (rank == 0 && !s.quiet) print_progress(cases, runs, s, start);
        // A signal to any rank stops every rank after this same round (the round's runs are cached).
        const int mine_halt = stop && stop->load() ? 1 : 0;
        int halt = 0;
        MPI_Allreduce(&mine_halt, &halt, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        if (halt) return true;
    }
}

// Per case and quantity, the three series' means over seeds.
std::vector<CrosscheckRow> crosscheck_rows(const std::vector<model::DemCase>& cases, const SeriesRuns& runs) {
    std::vector<CrosscheckRow> rows;
    for (int ci = 0; ci < static_cast<int>(cases.size()); ++ci)
        for (int q = 0; q < quantities; ++q) {
            CrosscheckRow r{cases[ci].name, quantity_name[q], quantity_unit[q], cases[ci].charger.baffle, {}, {}, {}};
            SeriesMean* series[engines] = {&r.tribo, &r.liggghts, &r.tribo_mesh};
            for (int e = 0; e < engines; ++e) {
                // Without a baffle there is no mesh: ours on "the mesh" is ours.
                const numerics::MeanCI m = series_stats(runs, ci, e == ours_on_mesh && !cases[ci].charger.baffle ? ours : e, q);
                *series[e] = {m.mean, m.half_width, m.n};
            }
            rows.push_back(r);
        }
    return rows;
}

// OUT/crosscheck.{csv,txt}, runs.csv and run.toml; committed when complete, else kept as
// OUT.interrupted and reported by io::Interrupted.
void write_results(io::StagedDirectory& dir, const std::vector<CrosscheckRow>& rows, const SeriesRuns& runs,
                   const std::vector<model::DemCase>& cases, const std::vector<std::string>& files, const CrosscheckSettings& s,
                   int ranks, bool interrupted) {
    std::string summary;
    for (const bool baffle : {true, false}) {
        const CrosscheckCounts n = count(rows, s.target_fraction, baffle);
        if (n.quantities > 0) summary += counts_line(n, baffle, s.mesh_step_deg, s.target_fraction) + "\n";
    }
    if (interrupted) summary += "INTERRUPTED: the runs so far are in " + s.out + ".cache\n";
    const io::TextTable text = crosscheck_table(rows);
    dir.write("crosscheck.csv", crosscheck_csv(rows));
    dir.write("crosscheck.txt", text.str() + summary);
    dir.write("runs.csv", runs_csv(runs.all, cases));
    input::TomlLines toml;
    toml.comment("provenance")
        .add("program", "tribo")
        .add("version", program_version())
        .add("command_line", s.command_line)
        .add("ranks", ranks)
        .add("min_seeds", s.min_seeds)
        .add("max_seeds", s.max_seeds)
        .add("target_fraction", s.target_fraction)
        .add("baffle_mesh_step_deg", s.mesh_step_deg)
        .add("near_field", false)
        .add("cases", files)
        .add("bare_tube", s.bare_tube)
        .add("interrupted", interrupted);
    dir.write("run.toml", toml.str());
    if (interrupted) {
        const std::filesystem::path kept = dir.commit_interrupted();
        if (!s.quiet) std::cout << text.str() << summary;
        throw io::Interrupted("interrupted: the tables of the runs so far are in " + kept.string() + " (" + s.out +
                              " was not touched); the runs are cached in " + s.out + ".cache, and the same command resumes");
    }
    dir.commit();
    std::filesystem::remove_all(s.out + ".cache");  // complete: nothing to resume
    if (!s.quiet) std::cout << text.str() << summary;
}

}  // namespace

std::vector<CrosscheckRow> write_crosscheck(const Context& ctx, const CrosscheckSettings& s, const std::atomic<bool>* stop) {
    std::vector<std::string> files = s.cases;
    if (files.empty()) files = {ctx.cases_dir + "/samples/ssss-ptfe-1.59.toml", ctx.cases_dir + "/samples/msss-ptfe-pvc.toml"};
    check_settings(s);
    const std::vector<model::DemCase> cases = crosscheck_cases(ctx, s, files);
    ensure_mpi();
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    std::unique_ptr<io::StagedDirectory> dir;
    if (rank == 0) dir = std::make_unique<io::StagedDirectory>(s.out, replace_policy(ctx));

    // Runs already done by an interrupted cross-check into the same OUT are taken from its cache
    // (every rank reads it, so all start alike); each round adds to it.
    const std::string cache = s.out + ".cache/runs.csv";
    SeriesRuns runs = cached_runs(cache, cases);
    const bool interrupted = run_rounds(cases, s, cache, rank, ranks, runs, stop);
    if (rank == 0 && !s.quiet) std::cerr << "\n";
    if (rank != 0) return {};

    const std::vector<CrosscheckRow> rows = crosscheck_rows(cases, runs);
    write_results(*dir, rows, runs, cases, files, s, ranks, interrupted);
    return rows;
}

#endif

}  // namespace tribo::study
