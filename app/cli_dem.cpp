#include "app/cli_dem.h"

#include "input/dem_case.h"
#include "input/unpublished.h"

#include "io/exit_status.h"
#include "io/interrupt.h"
#include "model/input_error.h"
#include "study/campaigns/dem_all.h"
#include "study/job/dem_job.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>

namespace tribo::app {

using namespace tribo::study;  // the studies each subcommand runs

namespace {
struct DemOptions {
    std::string case_file;
    DemJobOptions job;
    std::optional<std::int64_t> seed;
    double feed_rate = -1.0;
    bool all = false;
    std::string resume;
    int jobs = 0;
    std::string engine = "tribo";
    bool no_near_field = false;
};
// The case of `tribo dem CASE`, with the command line's overrides, checked.
model::DemCase single_case(const DemOptions& o, const Context& ctx) {
    if (o.case_file.empty()) throw InputError("command line", "case", "", "give a case file (or --all)");
    model::DemCase c = input::load_dem_case(o.case_file, ctx.materials_default());
    if (o.seed) {
        if (*o.seed < 0) throw InputError("command line", "--seed", fmt::format("{}", *o.seed), "must lie in [0, 2^63 - 1]");
        c.seed = static_cast<std::uint64_t>(*o.seed);
    }
    if (o.feed_rate != -1.0) {
        if (!(o.feed_rate > 0.0) || !std::isfinite(o.feed_rate))
            throw InputError("command line", "--feed-rate", fmt::format("{}", o.feed_rate), "must be positive and finite");
        c.feed.rate_per_s = o.feed_rate;
        input::validate(c, input::case_library(c));  // the whole feed must fit the time limit
    }
    if (o.job.dt_s != -1.0 && !(o.job.dt_s > 0.0 && std::isfinite(o.job.dt_s)))
        throw InputError("command line", "--dt-s", fmt::format("{}", o.job.dt_s), "must be positive and finite");
    if (o.no_near_field) c.charging.near_field = false;
    if (o.job.vtk_every < -1) throw InputError("command line", "--vtk-every", fmt::format("{}", o.job.vtk_every), "must be >= 0");
    return c;
}

struct GeometryOptions {
    std::string stl;
    double pitch_deg = 270.0;
    double thickness_mm = 1.0;
    double step_deg = 3.0;
    int segments = 1;
    double segment_angle_deg = 0.0;
    double segment_gap_mm = 0.0;
};
}  // namespace

void add_dem_commands(CLI::App& app, const Context& ctx, std::function<void()>& action) {
    auto o = std::make_shared<DemOptions>();
    CLI::App* dem = app.add_subcommand("dem", "run the 3D DEM charger on a case file and write its records");
    dem->add_option("case", o->case_file, "case file (TOML), e.g. cases/dem/ptfe-1.59-mechanics.toml");
    dem->add_option("--out", o->job.out, "result folder (written under a temporary name, renamed when complete)");
    dem->add_flag("--all", o->all, "every sample of cases/samples in parallel, beside the experiments");
    dem->add_option("--jobs", o->jobs, "worker threads for --all (default: all cores)");
    dem->add_flag("--quiet", o->job.quiet, "no progress on stderr");
    dem->add_option("--seed", o->seed, "override the case's seed");
    dem->add_option("--feed-rate", o->feed_rate, "override the case's feed rate [particles/s]");
    dem->add_option("--vtk-every", o->job.vtk_every, "write a VTK snapshot every N steps (0: none)");
    dem->add_option("--dt-s", o->job.dt_s, "override the time step [s] (at most twice the default rule)");
    dem->add_flag("--force-dt", o->job.force_dt, "run a --dt-s or run.dt_s above twice the default rule, or a run of more than 1e9 steps (max_time_s / dt), anyway");
    dem->add_option("--checkpoint-every-s", o->job.checkpoint_every_s,
                    "write a restart file OUT.checkpoint every this many seconds of wall time, and when stopped by a signal");
    dem->add_option("--engine", o->engine, "tribo (ours, one core) or liggghts (LIGGGHTS in-process; under mpirun -np N "
                                          "it runs on N ranks, rank 0 writes)")
        ->check(CLI::IsMember({"tribo", "liggghts"}))
        ->capture_default_str();
    dem->add_flag("--no-near-field", o->no_near_field, "leave out the near field of Eq. 22 (E_contact = the self field of Eq. 21)");
    dem->add_option("--resume", o->resume, "continue the run of result folder DIR from DIR.checkpoint (same records as "
                                           "an uninterrupted run)");
    dem->callback([o, &ctx, &action] {
        action = [o, &ctx] {
            if (o->all) {
                if (o->engine != "tribo") throw InputError("command line", "--engine", o->engine, "--all runs on our engine only");
                if (!o->case_file.empty())
                    throw InputError("command line", "case", o->case_file, "give a case file or --all, not both");
                // Every sample runs its own case as shipped: an override of one case's run has no
                // meaning across all of them (the near field alone is one reading for all).
                const auto refuse_all = [](const std::string& key, bool given) {
                    if (given)
                        throw InputError("command line", key, "", "--all runs every sample as its case file says: give it "
                                                                  "to a single case's run instead");
                };
                refuse_all("--seed", o->seed.has_value());
                refuse_all("--feed-rate", o->feed_rate != -1.0);
                refuse_all("--dt-s", o->job.dt_s != -1.0);
                refuse_all("--force-dt", o->job.force_dt);
                refuse_all("--checkpoint-every-s", o->job.checkpoint_every_s != 0.0);
                refuse_all("--vtk-every", o->job.vtk_every != -1);
                refuse_all("--resume", !o->resume.empty());
                return write_all_samples(ctx, o->job.out, o->jobs, o->job.quiet, !o->no_near_field);
            }
            if (!(o->job.checkpoint_every_s >= 0.0 && std::isfinite(o->job.checkpoint_every_s)))
                throw InputError("command line", "--checkpoint-every-s", fmt::format("{}", o->job.checkpoint_every_s),
                                 "must be a finite number of seconds >= 0");
            DemJobOptions job = o->job;
            job.engine = o->engine == "liggghts" ? DemEngine::liggghts : DemEngine::tribo;
            job.command_line = ctx.command_line;
            job.stop = &io::install_interrupt_handler();
            job.replace = replace_policy(ctx);
            model::DemCase c;
            if (!o->resume.empty()) {
                if (!o->case_file.empty() || o->seed || o->feed_rate != -1.0 || o->job.dt_s != -1.0)
                    throw InputError("command line", "--resume", o->resume,
                                     "takes the case, seed, feed and time step from the restart file: give none of them");
                if (o->job.vtk_every > 0)
                    throw InputError("command line", "--vtk-every", fmt::format("{}", o->job.vtk_every),
                                     "VTK snapshots are not kept across a restart: a resumed run writes none");
                if (!o->job.out.empty() && o->job.out != o->resume)
                    throw InputError("command line", "--out", o->job.out, "a resumed run writes to its own folder, " + o->resume);
                job.out = o->resume;
                c = case_of_restart(o->resume, job.dt_s, ctx.materials_default());  // the resolved run, overrides included
                if (o->no_near_field && c.charging.near_field)
                    throw InputError("command line", "--no-near-field", "",
                                     "the run of " + o->resume + " included the near field: resume it without the flag");
                job.force_dt = true;  // the time step was accepted when the run began
                job.resume = true;
            } else {
                if (o->job.out.empty()) throw InputError("command line", "--out", "", "give the result folder");
                c = single_case(*o, ctx);
            }
            const DemJobResult r = run_dem_job(c, job);
            if (!r.writer) return;  // another MPI rank: rank 0 reports
            std::cout << records::summary_text(r.summary, r.run) << feed_text(c, r) << charge_text(c, r);
            if (r.run.interrupted)
                throw io::Interrupted("interrupted: what was computed is in " + r.folder + " (" + job.out + " was not touched)" +
                                  (job.checkpoint_every_s > 0.0 ? "; continue with --resume " + job.out : ""));
            std::cout << "wrote " << r.folder << "\n";
            if (!r.summary.failed_checks.empty())
                throw io::ChecksFailed("the run failed a physical check: " + r.summary.failed_checks.front());
            if (!r.summary.incomplete.empty()) throw io::RunIncomplete("the run is incomplete, " + r.summary.incomplete);
        };
    });

    auto g = std::make_shared<GeometryOptions>();
    CLI::App* geo = app.add_subcommand("geometry", "write the baffle and the tube as ASCII STL (metres)");
    geo->add_option("--stl", g->stl, "output file for the baffle; the tube goes to FILE with -tube before .stl")->required();
    geo->add_option("--pitch", g->pitch_deg, "pitch angle: twist of the 45 mm baffle [deg]")->capture_default_str();
    geo->add_option("--thickness-mm", g->thickness_mm, "baffle thickness [mm]")->capture_default_str();
    geo->add_option("--angle-step-deg", g->step_deg, "mesh resolution: twist per slice [deg]")->capture_default_str();
    geo->add_option("--segments", g->segments, "baffle segments in series (1-10)")->capture_default_str();
    geo->add_option("--segment-angle-deg", g->segment_angle_deg, "turn of each segment from the one above [deg]")->capture_default_str();
    geo->add_option("--segment-gap-mm", g->segment_gap_mm, "bare tube between segments [mm]")->capture_default_str();
    geo->callback([g, &action] {
        action = [g] {
            write_geometry_stl(g->stl, g->pitch_deg, g->thickness_mm, g->step_deg, g->segments, g->segment_angle_deg,
                               g->segment_gap_mm);
        };
    });
}

}  // namespace tribo::app
