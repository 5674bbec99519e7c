#include "dem/records/run_summary.h"

#include "io/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tribo::records {

RunSummary summarize(const run::RunResult& r) {
    RunSummary s;
    std::vector<double> pw, pp, res, npw, npp;
    for (const engine::ParticleStats& p : r.particles) {
        if (p.t_exit < 0.0) continue;  // still inside, or escaped (see run_charger): did not leave through the bottom
        const double t = p.t_exit - p.t_insert;
        if (!(t > 0.0)) continue;
        res.push_back(t);
        pw.push_back(p.area_wall / t);
        pp.push_back(p.area_particle / t);
        npw.push_back(p.n_wall_contacts / t);
        npp.push_back(p.n_particle_contacts / t);
    }
    s.particles = static_cast<int>(res.size());
    s.clogged = r.clogged;
    s.incomplete = run::incomplete_reason(r);
    s.pw_area_rate_m2_s = numerics::mean_ci95(pw);
    s.pp_area_rate_m2_s = numerics::mean_ci95(pp);
    s.pw_over_pp = s.pp_area_rate_m2_s.mean > 0 ? s.pw_area_rate_m2_s.mean / s.pp_area_rate_m2_s.mean : INFINITY;
    s.residence_s = numerics::mean_ci95(res);
    s.pw_contacts_per_s = numerics::mean_ci95(npw);
    s.pp_contacts_per_s = numerics::mean_ci95(npp);
    double sum = 0.0;
    for (const run::HoldupSample& h : r.holdup) {
        sum += h.particles;
        s.max_holdup = std::max(s.max_holdup, h.particles);
    }
    s.mean_holdup = r.holdup.empty() ? 0.0 : sum / r.holdup.size();
    const engine::EnergyAccount& a = r.energy_start;
    const engine::EnergyAccount& b = r.energy_end;
    const double balance = b.balance() - a.balance();
    const double scale = std::max(b.inflow, a.mechanical());
    s.energy_residual = !r.engine_diagnostics ? std::nan("") : scale > 0 ? balance / scale : 0.0;
    s.failed_checks = physical_checks(s, r);
    return s;
}

std::vector<std::string> physical_checks(const RunSummary& s, const run::RunResult& r) {
    // The shipped runs give residuals near 1e-3 and overlap ratios up to 0.92: the limits are far
    // outside both, so that only a broken run trips them.
    constexpr double max_energy_residual = 0.05;
    constexpr double max_overlap_ratio = 1.5;
    std::vector<std::string> failed;
    if (r.escaped > 0)
        failed.push_back(fmt::format("{} particles escaped through a wall (a time step too large, or a geometry fault)",
                                     r.escaped));
    if (!r.engine_diagnostics) {  // another engine: no energy account or overlap check to test
        if (s.particles == 0 && !r.interrupted)
            failed.push_back("no particle left through the bottom: the run gives no residence time or area rate");
        return failed;
    }
    if (!(std::abs(s.energy_residual) <= max_energy_residual))
        failed.push_back(fmt::format("energy residual {:.3g} of the energy fed in (limit {})", s.energy_residual,
                                     max_energy_residual));
    if (!(r.worst_overlap_ratio <= max_overlap_ratio))
        failed.push_back(fmt::format("worst overlap {:.3g} times the energy bound of an isolated contact (limit {})",
                                     r.worst_overlap_ratio, max_overlap_ratio));
    if (s.particles == 0 && !r.interrupted)
        failed.push_back("no particle left through the bottom: the run gives no residence time or area rate");
    return failed;
}

namespace {
// A figure that has no value (a mean over no particle, a ratio over no particle-particle
// contact) is written as "-" in text and as an empty cell in CSV, never as nan or inf.
std::string shown(double v, const char* fmtspec) { return std::isfinite(v) ? fmt::format(fmt::runtime(fmtspec), v) : "-"; }
std::string ci(const MeanCI& m, const char* fmtspec = "{:.4e}") {
    return shown(m.mean, fmtspec) + " +- " + shown(m.half_width, fmtspec);
}
}  // namespace

std::string summary_csv(const RunSummary& s, const run::RunResult& r) {
    io::Table t;
    t.comment = "run summary: means over particles that left through the bottom, +- 95% CI half-widths";
    t.columns = {io::csv_column("key"), io::csv_column("value", io::finite_or(io::spec_format("{:.9g}"), ""))};
    auto kv = [&](const std::string& k, double v) { t.add({k, v}); };
    kv("particles_inserted", r.inserted);
    kv("particles_exited", r.exited);
    kv("particles_escaped", r.escaped);
    kv("pw_area_rate_mean_m2_s", s.pw_area_rate_m2_s.mean);
    kv("pw_area_rate_ci95_m2_s", s.pw_area_rate_m2_s.half_width);
    kv("pp_area_rate_mean_m2_s", s.pp_area_rate_m2_s.mean);
    kv("pp_area_rate_ci95_m2_s", s.pp_area_rate_m2_s.half_width);
    kv("pw_over_pp", s.pw_over_pp);
    kv("residence_mean_s", s.residence_s.mean);
    kv("residence_ci95_s", s.residence_s.half_width);
    kv("pw_contacts_per_s_mean", s.pw_contacts_per_s.mean);
    kv("pp_contacts_per_s_mean", s.pp_contacts_per_s.mean);
    kv("holdup_mean", s.mean_holdup);
    kv("holdup_max", s.max_holdup);
    kv("energy_residual_relative", s.energy_residual);
    kv("energy_damping_work_J", r.energy_end.damping_work);
    kv("energy_friction_work_J", r.energy_end.friction_work);
    kv("energy_inflow_J", r.energy_end.inflow);
    kv("energy_outflow_J", r.energy_end.outflow);
    kv("dt_s", r.dt_s);
    kv("steps", static_cast<double>(r.steps));
    kv("simulated_time_s", r.sim_time_s);
    kv("wall_time_s", r.wall_seconds);
    kv("contact_evaluations", static_cast<double>(r.contact_evaluations));
    kv("worst_overlap_over_energy_bound", r.engine_diagnostics ? r.worst_overlap_ratio : std::nan(""));
    kv("isolated_contacts", static_cast<double>(r.isolated_contacts));
    kv("shared_contacts", static_cast<double>(r.shared_contacts));
    kv("energy_stiffness_work_J", r.energy_end.stiffness_work);
    kv("delayed_insertions", static_cast<double>(r.delayed_insertions));
    kv("interrupted", r.interrupted ? 1 : 0);
    kv("time_limit_reached", r.time_limit_reached ? 1 : 0);
    kv("clogged", r.clogged ? 1 : 0);
    kv("particles_left_inside", r.inserted - r.exited - r.escaped);
    return t.csv_rows().str();
}

std::string summary_text(const RunSummary& s, const run::RunResult& r) {
    std::string o;
    o += fmt::format("particles: {} inserted, {} left through the bottom, {} escaped{}{}{}\n", r.inserted, r.exited,
                     r.escaped, r.interrupted ? " (INTERRUPTED)" : "", r.time_limit_reached ? " (TIME LIMIT)" : "",
                     r.clogged ? fmt::format(" (CLOGGED: {} particles stuck, none left for the stall time)",
                                             r.inserted - r.exited - r.escaped)
                               : "");
    o += fmt::format("contact area per particle per second of residence (mean +- 95% CI):\n");
    o += fmt::format("  particle-wall      {} m^2/s\n", ci(s.pw_area_rate_m2_s));
    o += fmt::format("  particle-particle  {} m^2/s\n", ci(s.pp_area_rate_m2_s));
    o += "  PW / PP            " + shown(s.pw_over_pp, "{:.3f}") + "\n";
    o += fmt::format("residence time       {} s\n", ci(s.residence_s, "{:.4f}"));
    o += "contacts per second  PW " + shown(s.pw_contacts_per_s.mean, "{:.2f}") + ", PP " + shown(s.pp_contacts_per_s.mean, "{:.2f}") + "\n";
    o += fmt::format("hold-up              mean {:.1f}, max {}\n", s.mean_holdup, s.max_holdup);
    if (!r.engine_diagnostics) {
        o += "energy balance       - (not kept on this engine)\n";
        o += fmt::format("run                  dt {:.4e} s, {} steps, {:.3f} s simulated, {:.2f} s wall\n", r.dt_s, r.steps,
                         r.sim_time_s, r.wall_seconds);
    } else {
        o += fmt::format("energy balance       residual {:.2e} of the energy fed in (damping {:.3e} J, friction {:.3e} J)\n",
                         s.energy_residual, r.energy_end.damping_work, r.energy_end.friction_work);
        o += fmt::format("run                  dt {:.4e} s, {} steps, {:.3f} s simulated, {:.2f} s wall, worst overlap / "
                         "energy bound {:.3f} (over {} isolated contacts; {} shared with a third body)\n",
                         r.dt_s, r.steps, r.sim_time_s, r.wall_seconds, r.worst_overlap_ratio, r.isolated_contacts,
                         r.shared_contacts);
    }
    if (s.failed_checks.empty() && !r.engine_diagnostics) {
        o += "physical checks      passed (no escapes; energy and overlap checks are our engine's)\n";
    } else if (s.failed_checks.empty()) {
        o += "physical checks      passed (no escapes, energy residual and overlaps within their limits)\n";
    } else {
        for (const std::string& f : s.failed_checks) o += "PHYSICAL CHECK FAILED: " + f + "\n";
    }
    if (!s.incomplete.empty())
        o += "RUN INCOMPLETE: " + s.incomplete + "; the figures above cover only the particles that left, and no "
             "sweep, fit, sensitivity or design statistic uses this run\n";
    return o;
}

std::string particles_csv(const run::RunResult& r, const std::vector<std::string>& names,
                          const std::vector<std::string>& extra_columns, const std::vector<std::vector<double>>& extra) {
    const io::Format e9 = io::spec_format("{:.9e}"), e6 = io::spec_format("{:.6e}");
    io::Table t;
    t.comment = "one line per particle; t_exit_s empty for a particle still inside; SI units";
    t.columns = {io::csv_column("id"), io::csv_column("species"), io::csv_column("t_insert_s", e9),
                 io::csv_column("t_exit_s", e9), io::csv_column("residence_s", e9), io::csv_column("n_pw_contacts"),
                 io::csv_column("n_pp_contacts"), io::csv_column("dA_pw_m2", e6), io::csv_column("dA_pp_m2", e6),
                 io::csv_column("max_impact_speed_m_s", e6)};
    for (const auto& c : extra_columns) t.columns.push_back(io::csv_column(c, {"{:.9e}", "", std::nullopt}));  // NaN: empty
    for (std::size_t k = 0; k < r.particles.size(); ++k) {
        const engine::ParticleStats& p = r.particles[k];
        const bool out = p.t_exit >= 0.0;
        std::vector<io::Cell> cells{p.id, names[p.species], p.t_insert, out ? io::Cell(p.t_exit) : io::Cell(),
                                    out ? io::Cell(p.t_exit - p.t_insert) : io::Cell(), p.n_wall_contacts,
                                    p.n_particle_contacts, p.area_wall, p.area_particle, p.max_impact_speed};
        for (const auto& col : extra) cells.push_back(col[k]);
        t.add(std::move(cells));
    }
    return t.csv_rows().str();
}

std::string holdup_csv(const run::RunResult& r) {
    io::Table t;
    t.comment = "particles in the charger over time";
    t.columns = {io::csv_column("t_s", io::spec_format("{:.6e}")), io::csv_column("particles")};
    for (const run::HoldupSample& h : r.holdup) t.add({h.t_s, h.particles});
    return t.csv_rows().str();
}

}  // namespace tribo::records
