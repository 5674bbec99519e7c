#include "study/job/dem_job.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/dem_result_files.h"
#include "study/calibration/area_consistent_kappa_case.h"
#include "study/core/run_limits.h"
#include "study/job/dem_job_steps.h"
#include "study/job/dem_restart.h"

#include "input/toml_lines.h"

#include "dem/charging/charging_setup.h"
#include "dem/engine/state_io.h"
#include "dem/geometry/stl_writer.h"
#include "dem/records/contact_stats.h"
#include "dem/records/event_log.h"
#include "dem/records/vtu_writer.h"
#include "dem/run/charger_setup.h"
#include "dem/run/insertion.h"
#include "io/progress.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "numerics/byte_digest.h"
#include "study/core/context.h"
#include "verify/time_step.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string_view>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace fs = std::filesystem;

namespace {

// The case's reading of Eq. 9 (validated by the case loader).
contact::ShearDashpot shear_dashpot_of(const std::string& name) {
    if (name == "while_slipping") return contact::ShearDashpot::while_slipping;
    if (name == "always") return contact::ShearDashpot::always;
    if (name == "never") return contact::ShearDashpot::never;
    return contact::ShearDashpot::while_sticking;
}

// A snapshot of the particles inside, with each channel's charge (dem/records/vtu_writer.h).
records::ParticleSnapshot snapshot_of(const engine::Engine& e, const charging::ChargeTracker* charges) {
    const auto& p = e.particles();
    records::ParticleSnapshot s;
    s.t_s = e.time();
    if (charges)
        for (int c = 0; c < charges->channels(); ++c) s.channels.push_back(charges->channel(c).name);
    s.charge.resize(s.channels.size());
    for (int slot : p.active_slots) {
        s.position.push_back(p.motion[slot].position);
        s.velocity.push_back(p.motion[slot].velocity);
        s.radius.push_back(p.radius[slot]);
        s.species.push_back(p.species[slot]);
        s.id.push_back(p.stats[slot].id);
        s.n_pw_contacts.push_back(p.stats[slot].n_wall_contacts);
        s.n_pp_contacts.push_back(p.stats[slot].n_particle_contacts);
        for (std::size_t c = 0; c < s.channels.size(); ++c) s.charge[c].push_back(charges->charge(static_cast<int>(c), slot));
    }
    return s;
}

}  // namespace

namespace job_steps {

std::function<void(const records::ParticleSnapshot&, long)> vtu_series(const io::StagedDirectory& dir,
                                                                         const run::ChargerModel& model) {
    fs::create_directories(dir.file("vtk"));
    if (model.walls.baffle) geometry::write_baffle_stl(dir.file("baffle.stl"), *model.walls.baffle);
    geometry::write_tube_stl(dir.file("tube.stl"), *model.walls.tube);
    auto series = std::make_shared<records::PvdSeries>();
    return [vtk = dir.file("vtk"), series](const records::ParticleSnapshot& snap, long step) {
        const std::string name = fmt::format("particles_{:09d}.vtu", step);
        records::write_vtu((vtk / name).string(), snap);
        series->add("vtk/" + name, snap.t_s);
        series->write((vtk.parent_path() / "particles.pvd").string());  // a series whole after every snapshot
    };
}

// The time step of a job: the user's (checked against the default rule) or the rule's.
void choose_time_step(const model::DemCase& c, const DemJobOptions& o, const run::ChargerModel& model,
                      engine::EngineSettings& settings, DemJobResult& result) {
    const double dt_case = o.dt_s >= 0.0 ? o.dt_s : c.run.dt_s;
    const verify::TimeStepChoice t =
        verify::default_time_step(model, c.run.impact_speed_bound_m_s, settings.contact, settings.dashpot_velocity);
    if (dt_case > 0.0) {
        // Above twice the rule the contacts are resolved by too few steps for the area bookkeeping
        // (verify's 1% rule) or for stability (Rayleigh): refused unless the user insists.
        if (dt_case > 2.0 * t.dt_s && !o.force_dt)
            throw InputError(o.dt_s >= 0.0 ? "command line" : c.path, o.dt_s >= 0.0 ? "--dt-s" : "run.dt_s",
                             fmt::format("{}", dt_case),
                             fmt::format("is {:.3g} times the default rule's {:.4e} s (0.2 Rayleigh times and the 1% "
                                         "contact-area rule); at most twice it, or pass --force-dt",
                                         dt_case / t.dt_s, t.dt_s));
        settings.dt_s = dt_case;
        result.dt_rule = "given";
    } else {
        settings.dt_s = t.dt_s;
        result.dt_rule = fmt::format("default: min(0.2 Rayleigh = {:.4e} s, contact-area rule = {:.4e} s), set by {}",
                                     t.rayleigh_limit_s, t.contact_limit_s, t.binding);
    }
    check_step_budget({c.run.max_time_s, settings.dt_s, c.path, dt_case > 0.0 ? (o.dt_s >= 0.0 ? "--dt-s" : "run.dt_s") : t.binding,
                       dt_case > 0.0, o.force_dt});
}

// The bulk and per-species exit charges of each channel, from the charge of each particle id.
void collect_charges(const model::DemCase& c, const std::vector<std::string>& channel_names,
                     const std::function<double(int channel, int id)>& exit_charge, DemJobResult& result) {
    for (std::size_t ch = 0; ch < channel_names.size(); ++ch) {
        ChargeResult cr;
        cr.channel = channel_names[ch];
        std::vector<double> sum(c.species.size(), 0.0);
        std::vector<int> count(c.species.size(), 0);
        for (const engine::ParticleStats& p : result.run.particles) {
            // Only particles that left through the bottom have an exit charge (escaped ones: NaN).
            const double q = p.t_exit >= 0.0 ? exit_charge(static_cast<int>(ch), p.id) : std::nan("");
            cr.exit_C.push_back(q);
            if (std::isnan(q)) continue;
            cr.bulk_exit_C += q;
            sum[p.species] += q;
            ++count[p.species];
        }
        for (std::size_t s2 = 0; s2 < sum.size(); ++s2)
            cr.species_mean_exit_C.push_back(count[s2] ? sum[s2] / count[s2] : std::nan(""));
        result.charges.push_back(cr);
    }
}

// The records of a finished (or interrupted) run into its staged folder, then the folder put in place.
void write_records(StagedDirectory& dir, const model::DemCase& c, const DemJobOptions& o,
                   const std::vector<std::string>& names, const std::vector<engine::ContactEventRecord>& events,
                   double dt_s, const std::string& engine_name, const Restart* resumed, DemJobResult& result) {
    std::vector<std::string> extra_names;
    std::vector<std::vector<double>> extra;
    for (const ChargeResult& cr : result.charges) {
        extra_names.push_back("q_exit_" + cr.channel + "_C");
        extra.push_back(cr.exit_C);
    }
    dir.write(std::string(model::particles_file), records::particles_csv(result.run, names, extra_names, extra));
    if (!result.charges.empty()) dir.write("charge.txt", charge_text(c, result));
    dir.write("holdup.csv", records::holdup_csv(result.run));
    dir.write(std::string(model::contact_stats_file), records::contact_stats_csv(records::contact_statistics(result.run, events, names)));
    dir.write(std::string(model::dA_distribution_file), records::dA_distribution_csv(result.run, events, names));
    dir.write(std::string(model::summary_file), records::summary_csv(result.summary, result.run));
    dir.write("summary.txt", records::summary_text(result.summary, result.run) + feed_text(c, result));
    // A resumed run's case as the run that began wrote it (its paths as given then).
    dir.write("case.toml", resumed ? resumed->case_toml : input::resolved_toml(c));
    dir.write("materials.toml", read_bytes(c.materials_path));
    input::TomlLines run_toml;
    run_toml.comment("provenance")
        .add("program", "tribo")
        .add("version", program_version())
        .add("command_line", resumed ? resumed->command_line : o.command_line)
        .add("seed", c.seed)
        .add("dt_s", dt_s, 9)
        .add("dt_rule", result.dt_rule)
        .add("interrupted", result.run.interrupted);
    if (resumed)
        run_toml.add("resumed", true)
            .add("resumed_from", fs::absolute(restart_path(o.out)).lexically_normal().string())
            .add("resume_command_line", o.command_line);
    run_toml.add("engine", engine_name).add("ranks", result.ranks);
    if (engine_name == "liggghts") run_toml.add("bookkeeping_seconds", result.bookkeeping_seconds, 4);  // in our fixes, over ranks
    dir.write("run.toml", run_toml.str());
    if (result.run.interrupted) {
        result.folder = dir.commit_interrupted().string();
    } else {
        dir.commit();
        result.folder = dir.final_path().string();
        remove_restart(o.out);  // the run is complete: nothing to resume
    }
}

charging::NearFieldSettings near_field_of(const model::DemCase& c) {
    charging::NearFieldSettings nf;
    nf.enabled = c.charging.near_field;
    nf.cutoff_m = c.charging.near_field_cutoff_m;
    nf.baffle_images = c.charging.baffle_images;
    nf.tube_images = c.charging.tube_images;
    return nf;
}

}  // namespace job_steps

using namespace job_steps;

std::string restart_path(const std::string& out) {
    fs::path p = out;
    if (p.filename().empty()) p = p.parent_path();
    return p.string() + ".checkpoint";
}

model::DemCase case_of_restart(const std::string& out, double& dt_s, const input::MaterialsDefault& materials) {
    const Restart s = read_restart(out, "");  // either engine; its input files checked unchanged
    // The resolved run: the case file (absolute, so from any working directory) with the
    // command line's overrides it ran with; run_dem_job compares the resolved case.
    model::DemCase c = input::load_dem_case(s.case_path, materials);
    c.seed = s.seed;
    c.feed.rate_per_s = s.feed_rate;
    if (!s.near_field) c.charging.near_field = false;
    input::validate(c, input::case_library(c));  // as the command line's overrides are (app/cli_dem.cpp)
    dt_s = s.dt_s;
    return c;
}

// The run's progress: the progress line (unless quiet), then the caller's own callback, if any.
decltype(run::RunOptions::progress) progress_of(const DemJobOptions& o) {
    decltype(run::RunOptions::progress) shown;
    if (!o.quiet) {
        const std::string label = o.progress_label;
        shown = [label](const run::RunProgress& p) {
            std::cerr << label
                      << progress_line(double(p.exited) / std::max(1, p.total), p.wall_seconds,
                                       fmt::format("{}/{} out, t = {:.3f} s", p.exited, p.total, p.sim_time_s))
                      << std::flush;
        };
    }
    if (!o.on_progress) return shown;
    return [shown = std::move(shown), also = o.on_progress](const run::RunProgress& p) {
        if (shown) shown(p);
        also(p);
    };
}

DemJobResult run_dem_job(const model::DemCase& given, const DemJobOptions& o) {
    const input::MaterialLibrary lib = input::case_library(given);  // the declared inputs in force
    const model::DemCase c = with_pp_area_ratios(given, lib);       // the PP reading's ratios, if any
    const run::ChargerModel model = run::build_charger(c, lib);
    engine::EngineSettings settings;
    settings.contact.shear_dashpot = shear_dashpot_of(c.contact.shear_dashpot);
    DemJobResult result;
    choose_time_step(c, o, model, settings, result);
    if (o.engine == DemEngine::liggghts) return run_liggghts_job(c, o, lib, model, settings.dt_s, std::move(result));
    if (!o.quiet)
        std::cerr << fmt::format("{}{}: dt = {:.4e} s ({}), {} particles, seed {}\n", o.progress_label, c.name,
                                 settings.dt_s, result.dt_rule, c.total_particles(), c.seed);
    const long vtk_every = o.vtk_every >= 0 ? o.vtk_every : c.run.vtk_every_steps;
    if (o.resume && vtk_every > 0)
        throw InputError("command line", "--vtk-every", fmt::format("{}", vtk_every),
                         "VTK snapshots are not kept across a restart: a resumed run writes none");
    std::unique_ptr<StagedDirectory> dir;
    std::unique_ptr<records::EventLog> events;
    std::vector<std::string> names;
    for (const auto& s : model.species) names.push_back(s.name);
    if (!o.out.empty()) {
        dir = std::make_unique<StagedDirectory>(o.out, o.replace);
        events = std::make_unique<records::EventLog>(dir->file("events.csv").string(), names, &model.walls);
    }
    run::RunOptions ro;
    ro.seed = c.seed;
    ro.stop = o.stop;
    Restart saved;
    if (o.resume) {
        saved = read_restart(o.out, "tribo");
        check_restart_matches(saved, c, settings.dt_s, o.out);
        check_restart_events(saved, c, model.walls.count(), o.out);
        ro.resume = &saved.run_state;
        result.dt_rule = saved.dt_rule;  // the rule that chose the time step when the run began
    }
    ro.progress = progress_of(o);
    std::unique_ptr<charging::ChargeTracker> tracker;
    if (c.charging.enabled) {
        tracker = std::make_unique<charging::ChargeTracker>(charging::load_channels(c), true, near_field_of(c));
        if (c.charging.electrostatic_forces) tracker->enable_forces(c.charging.force_update_steps);
    }
    if (dir && vtk_every > 0) {
        ro.snapshot_every = vtk_every;
        const charging::ChargeTracker* charges = tracker.get();
        ro.snapshot = [write = vtu_series(*dir, model), charges](const engine::Engine& e) {
            write(snapshot_of(e, charges), e.steps());
        };
    }
    engine::ObserverList observers;
    records::EventCollector collected;
    if (events) observers.add(events.get());
    if (dir) observers.add(&collected);
    if (tracker) observers.add(tracker.get());
    if (o.resume) {
        // The records of the steps before the checkpoint, as the first run had them.
        for (const engine::ContactEventRecord& e : saved.events) {
            if (events) events->on_contact_end(e);
            if (dir) collected.events.push_back(e);
        }
        if (tracker) {
            engine::StateReader r(saved.charges);
            try {
                tracker->load_state(r);
                if (!r.done()) throw engine::StateError("restart state: trailing bytes after the charges");
            } catch (const engine::StateError& e) {
                throw InputError(restart_path(o.out), "(restart file)", o.out, e.what());
            }
        }
    }
    if (o.checkpoint_every_s > 0.0) {
        if (!dir) throw InputError("command line", "--checkpoint-every-s", fmt::format("{}", o.checkpoint_every_s), "needs --out");
        if (vtk_every > 0)
            throw InputError("command line", "--checkpoint-every-s", fmt::format("{}", o.checkpoint_every_s),
                             "VTK snapshots are not kept across a restart: give --vtk-every 0");
        ro.checkpoint_every_s = o.checkpoint_every_s;
        const std::string file = restart_path(o.out);
        // What does not change during the run, gathered once.
        const Restart fixed = o.resume ? Restart(saved) : restart_header(c, settings.dt_s, "tribo", o.command_line, result.dt_rule);
        ro.checkpoint = [&, file, fixed](const std::string& run_state) {
            Restart s = fixed;
            s.run_state = run_state;
            if (tracker) {
                engine::StateWriter w;
                tracker->save_state(w);
                s.charges = w.bytes();
            }
            s.events = collected.events;
            write_file_atomically(file, restart_bytes(s));
        };
    }
    ro.body_forces = tracker.get();  // electrostatic forces, when the case enables them
    try {
        result.run = run::run_charger(c, model, settings, &observers, ro);
    } catch (const engine::StateError& e) {  // the restart state does not fit this case
        throw InputError(restart_path(o.out), "(restart file)", o.out, e.what());
    }
    if (tracker) {
        std::vector<std::string> channel_names;
        for (int ch = 0; ch < tracker->channels(); ++ch) channel_names.push_back(tracker->channel(ch).name);
        collect_charges(c, channel_names, [&](int ch, int id) { return tracker->exit_charge(ch, id); }, result);
        result.max_force_to_weight = tracker->max_force_to_weight();
        result.near_field = c.charging.near_field || c.charging.electrostatic_forces;
        result.forces_applied = c.charging.electrostatic_forces;
    }
    if (!o.quiet) std::cerr << "\n";
    result.summary = records::summarize(result.run);
    if (dir) {
        events->flush();
        write_records(*dir, c, o, names, collected.events, settings.dt_s, "tribo", o.resume ? &saved : nullptr, result);
    }
    return result;
}


std::string feed_text(const model::DemCase& c, const DemJobResult& r) {
    const model::FeedSpec& f = c.feed;
    std::string mode;
    switch (f.mode) {
        case model::FeedMode::plane:
            mode = f.stream_height_m > 0.0
                       ? fmt::format("plane, {} particles/s, slab {} mm above the inlet when the plane is full",
                                     f.rate_per_s, f.stream_height_m * 1e3)
                       : fmt::format("plane, {} particles/s, the plane only (no slab)", f.rate_per_s);
            break;
        case model::FeedMode::holdup:
            mode = fmt::format("holdup, {} particles kept inside", f.target_holdup);
            break;
        case model::FeedMode::region: {
            const run::Region g = run::region_of(c);
            mode = fmt::format("region, the sample generated at t = 0 in z = {:.2f}..{:.2f} mm (solid fraction {}), "
                               "released from rest",
                               g.z_bottom * 1e3, g.z_top * 1e3, f.region_solid_fraction);
            break;
        }
    }
    if (f.inlet_lateral_speed_m_s > 0.0) mode += fmt::format(", lateral spread {} m/s", f.inlet_lateral_speed_m_s);
    const double per_s = r.run.sim_time_s > 0.0 ? r.run.wall_seconds / r.run.sim_time_s : std::nan("");
    return fmt::format("feed                 mode {}; {} delayed insertions\n"
                       "speed                {} s wall per simulated second\n",
                       mode, r.run.delayed_insertions, std::isfinite(per_s) ? fmt::format("{:.2f}", per_s) : "-");
}

std::string charge_text(const model::DemCase& c, const DemJobResult& r) {
    if (r.charges.empty()) return "";
    std::string s = "bulk charge at the exit (particles that left), per parameter set:\n";
    for (const ChargeResult& cr : r.charges) {
        s += fmt::format("  {:3}  {:.4e} C", cr.channel, cr.bulk_exit_C);
        for (std::size_t k = 0; k < c.species.size(); ++k)
            s += std::isfinite(cr.species_mean_exit_C[k])
                     ? fmt::format("   {} mean {:.4e} C", c.species[k].name, cr.species_mean_exit_C[k])
                     : fmt::format("   {} mean - (none left)", c.species[k].name);
        s += "\n";
    }
    s += r.near_field ? fmt::format("near field (Eq. 22, modified direct truncation with baffle screening and images) "
                                    "included; largest |q E_near| / weight at a contact: {:.3e} (electrostatic forces "
                                    "{})\n",
                                    r.max_force_to_weight,
                                    r.forces_applied ? "act on the motion" : "are not applied to the motion")
                      : "near field off: E_contact is the self field of Eq. 21\n";
    return s;
}

}  // namespace tribo::study
