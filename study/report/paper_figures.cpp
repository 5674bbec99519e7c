#include "study/report/paper_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tribo::study::figures {

using plots::Figure;
using plots::Series;
using plots::Style;

namespace {
constexpr double kNano = 1e9, kPico = 1e12, kMicro = 1e6;

Series series(const std::string& label, Style style) {
    Series s;
    s.label = label;
    s.style = style;
    return s;
}
void add_range(Series& s, double x, const std::array<double, 3>& v, double scale) {
    s.x.push_back(x);
    s.y.push_back(v[1] * scale);
    s.y_low.push_back(std::min(v[0], v[2]) * scale);
    s.y_high.push_back(std::max(v[0], v[2]) * scale);
}
}  // namespace

namespace {
// One quantity of an impact against time: CVODE's steps as a line, the stepper's as points.
template <class Cvode, class Step>
Figure contact_curve(const verify::NormalImpactResult& cvode, const verify::StepperCollisionResult& stepper, Cvode of_cvode,
                     Step of_step) {
    Figure f;
    f.x_label = "time since first touch (µs)";
    Series a = series("CVODE (rtol 1e-12)", Style::lines), b = series("DEM velocity Verlet", Style::points);
    for (const auto& p : cvode.trajectory) a.x.push_back(p.t_s * 1e6), a.y.push_back(of_cvode(p));
    for (const auto& p : stepper.samples) b.x.push_back(p.t_s * 1e6), b.y.push_back(of_step(p));
    f.series = {a, b};
    return f;
}
}  // namespace

Figure contact_overlap(const verify::NormalImpactResult& cvode, const verify::StepperCollisionResult& stepper,
                       const std::string& what) {
    Figure f = contact_curve(cvode, stepper, [](const auto& p) { return p.overlap_m * 1e6; },
                             [](const auto& p) { return p.overlap_m * 1e6; });
    f.name = "contact-overlap";
    f.title = "Overlap during one normal impact: " + what;
    f.y_label = "overlap δ (µm)";
    return f;
}

Figure contact_force(const verify::NormalImpactResult& cvode, const verify::StepperCollisionResult& stepper,
                     const std::string& what) {
    Figure f = contact_curve(cvode, stepper, [](const auto& p) { return p.normal_force_N; },
                             [](const auto& p) { return p.normal_force_N; });
    f.name = "contact-force";
    f.title = "Normal force (Hertz + dashpot) during one normal impact: " + what;
    f.y_label = "normal force (N)";
    return f;
}

Figure area_convergence(const std::vector<std::pair<std::string, verify::ConvergenceStudy>>& studies) {
    Figure f;
    f.name = "contact-area-convergence";
    f.title = "Convergence of the summed contact-area increase ΔA with the time step (against CVODE)";
    f.x_label = "time step Δt (s)";
    f.y_label = "relative error of ΣΔA";
    f.log_x = f.log_y = true;
    for (const auto& [label, st] : studies) {
        Series s = series(label, Style::linespoints);
        for (const auto& l : st.levels)
            if (l.err_delta_area_sum > 0.0) s.x.push_back(l.dt_s), s.y.push_back(l.err_delta_area_sum);
        if (s.x.empty()) continue;
        f.labels.push_back({s.x.back(), s.y.back(), fmt::format("  order {:.2f}", st.order_delta_area_sum)});
        f.series.push_back(s);
    }
    return f;
}

Figure sweep_metric(const input::CsvTable& sweep, const std::string& name, const std::string& mean, const std::string& ci,
                    double scale, const std::string& y_label, const std::string& title) {
    Figure f;
    f.name = name;
    f.title = title;
    f.x_label = "pitch angle of the baffle (°)";
    f.y_label = y_label;
    // The means are over each design's complete runs; a label above each point says how many of
    // its runs that is and how many clogged (sweep.h). A design without a complete run has no
    // point, one complete run no error bar.
    const bool counted = sweep.has_column("runs_averaged");
    Series s = series(counted ? "DEM, mean over complete runs ± 95% CI" : "DEM, mean over seeds ± 95% CI", Style::y_error_bars);
    Series l = series("", Style::lines);
    l.label = "mean";
    std::vector<plots::TextLabel> counts;
    for (std::size_t k = 0; k < sweep.rows(); ++k) {
        const double x = sweep.number(k, "pitch_deg");
        if (sweep.empty(k, mean)) {
            counts.push_back({x, 0.0, "no complete run"});
            continue;
        }
        const double y = sweep.number(k, mean) * scale, h = sweep.empty(k, ci) ? 0.0 : sweep.number(k, ci) * scale;
        s.x.push_back(x), s.y.push_back(y), s.y_low.push_back(y - h), s.y_high.push_back(y + h);
        l.x.push_back(x), l.y.push_back(y);
        if (counted) {
            const std::string clogged = sweep.text(k, "clogged_runs");
            counts.push_back({x, y + h, fmt::format("{}/{} runs{}", sweep.text(k, "runs_averaged"), sweep.text(k, "runs"),
                                                    clogged == "0" ? "" : ", " + clogged + " clogged")});
        }
    }
    // Labels sit just above the error bar, starting a little left of it (the last point's must
    // fit in the frame); one without a point goes at the lowest bar's foot.
    double span = 0.0, low = 0.0, x_span = 0.0;
    if (!s.y.empty()) {
        low = *std::min_element(s.y_low.begin(), s.y_low.end());
        span = *std::max_element(s.y_high.begin(), s.y_high.end()) - low;
        x_span = *std::max_element(s.x.begin(), s.x.end()) - *std::min_element(s.x.begin(), s.x.end());
    }
    for (plots::TextLabel& c : counts) {
        if (c.text == "no complete run") c.y = low;
        else c.y += 0.04 * span;
        c.x -= 0.08 * x_span;
        f.labels.push_back(c);
    }
    if (s.x.empty()) throw std::runtime_error(name + ": the sweep has no complete run in any design, nothing to plot");
    f.series = {l, s};
    return f;
}

Figure bulk_comparison(const std::string& name, const std::string& title, const std::vector<BulkRow>& rows) {
    Figure f;
    f.name = name;
    f.title = title;
    f.x_label = "sample";
    f.y_label = "bulk charge at the exit (nC)";
    Series e = series("experiment ± 95% CI", Style::y_error_bars), d = series("DEM (avg; bar: min-max sets)", Style::y_error_bars),
           p = series("population balance (avg; min-max)", Style::y_error_bars),
           q = series("linear-combination predictor (avg; min-max)", Style::y_error_bars);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const BulkRow& r = rows[k];
        f.x_tick_labels.push_back(r.label);
        const double x = static_cast<double>(k);
        if (r.experiment.has) {
            const double v = r.experiment.value_C * kNano, c = r.experiment.ci95_C * kNano;
            e.x.push_back(x - 0.24), e.y.push_back(v), e.y_low.push_back(v - c), e.y_high.push_back(v + c);
        }
        if (r.has_dem) add_range(d, x - 0.08, r.dem, kNano);
        if (r.has_population) add_range(p, x + 0.08, r.population, kNano);
        if (r.has_predictor) add_range(q, x + 0.24, r.predictor, kNano);
    }
    for (Series* s : {&e, &d, &p, &q})
        if (!s->x.empty()) f.series.push_back(*s);
    return f;
}

Figure surface_density_change(const std::vector<DensityRow>& rows) {
    Figure f;
    f.name = "fig11-surface-density-change";
    f.title = "Change in surface charge density of PTFE by size (Fig. 11): (Q/N - q0) / (4πr²)";
    f.x_label = "particle radius (mm)";
    f.y_label = "Δσ (µC/m²)";
    Series e = series("experiment ± 95% CI", Style::y_error_bars), d = series("DEM (avg; min-max sets)", Style::y_error_bars),
           p = series("population balance (avg; min-max)", Style::y_error_bars);
    for (const auto& r : rows) {
        const double x = r.radius_m * 1e3;
        if (r.has_experiment) {
            const double v = r.experiment * kMicro, c = r.experiment_ci * kMicro;
            e.x.push_back(x - 0.03), e.y.push_back(v), e.y_low.push_back(v - c), e.y_high.push_back(v + c);
        }
        add_range(d, x, r.dem, kMicro);
        add_range(p, x + 0.03, r.population, kMicro);
    }
    for (Series* s : {&e, &d, &p})
        if (!s->x.empty()) f.series.push_back(*s);
    return f;
}

Figure residence_bands(const SampleSurrogate& s, std::size_t species) {
    const auto& sets = s.prediction.sets;
    std::vector<std::string> names;
    for (const auto& set : sets) names.push_back(set.channel);
    const int found = reduced::channel_index(names, "avg");
    const std::size_t avg = found < 0 ? sets.size() / 2 : static_cast<std::size_t>(found);
    const int dem_avg = reduced::channel_index(s.dem.channels, sets.at(avg).channel);
    const auto& band = sets.at(avg).bands.at(species);
    const std::string sp = s.c.species[species].name;
    Figure f;
    f.name = "residence-" + s.c.name + "-" + sp;
    f.title = fmt::format("Charge versus time since entry, {} in {} ({} set)", sp, s.c.name, sets[avg].channel);
    f.x_label = "time since entry (s)";
    f.y_label = "particle charge (pC)";
    Series outer = series("population balance 5-95%", Style::band), inner = series("population balance 25-75%", Style::band),
           median = series("population balance median", Style::lines),
           dem = series("DEM particles at their exit", Style::points);
    for (std::size_t g = 0; g < band.tau_s.size(); ++g) {
        if (band.count[g] < 20) continue;  // quantiles of fewer particles are noise
        const auto& q = band.quantile_C[g];
        const double t = band.tau_s[g];
        outer.x.push_back(t), outer.y_low.push_back(q[0] * kPico), outer.y_high.push_back(q[4] * kPico);
        inner.x.push_back(t), inner.y_low.push_back(q[1] * kPico), inner.y_high.push_back(q[3] * kPico);
        median.x.push_back(t), median.y.push_back(q[2] * kPico);
    }
    for (const auto& p : s.dem_particles)
        if (p.species == static_cast<int>(species) && dem_avg >= 0)
            dem.x.push_back(p.residence_s), dem.y.push_back(p.exit_C[dem_avg] * kPico);
    for (Series* x : {&outer, &inner, &median, &dem})
        if (!x->x.empty()) f.series.push_back(*x);
    return f;
}

Figure feed_rate(const FeedStudyResult& r, const std::string& sample) {
    Figure f;
    f.name = "feed-rate";
    f.title = "Bulk charge of " + sample + " versus feed rate (population balance on DEM rates fitted against hold-up)";
    f.x_label = "feed rate (particles/s)";
    f.y_label = "bulk charge at the exit (nC)";
    Series band = series("population balance, min-max sets", Style::band), line = series("population balance, avg set", Style::lines),
           dem = series("DEM runs (avg set)", Style::points), e = series("experiment ± 95% CI (at the sample's feed)", Style::y_error_bars);
    for (const auto& p : r.points) {
        if (p.mean_C.size() != 3) continue;
        band.x.push_back(p.feed_per_s);
        band.y_low.push_back(std::min(p.mean_C[0], p.mean_C[2]) * kNano);
        band.y_high.push_back(std::max(p.mean_C[0], p.mean_C[2]) * kNano);
        line.x.push_back(p.feed_per_s), line.y.push_back(p.mean_C[1] * kNano);
    }
    for (const auto& run : r.runs)
        if (const int k = reduced::channel_index(run.channels, "avg"); k >= 0)
            dem.x.push_back(run.feed_rate_per_s), dem.y.push_back(run.dem_bulk_C[k] * kNano);
    if (r.has_experiment) {
        const double v = r.experiment_C * kNano, c = r.experiment_ci95_C * kNano;
        e.x = {r.measured_feed_per_s}, e.y = {v}, e.y_low = {v - c}, e.y_high = {v + c};
    }
    for (Series* x : {&band, &line, &dem, &e})
        if (!x->x.empty()) f.series.push_back(*x);
    return f;
}

}  // namespace tribo::study::figures
