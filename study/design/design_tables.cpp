#include "study/design/design_tables.h"

#include "numerics/statistics.h"

#include <fmt/format.h>
#include <gsl/gsl_cdf.h>

#include <cmath>

namespace tribo::study {

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.9e}", v) : ""; }

std::string ends_with_unit(const std::string& n, const std::string& suffix) {
    return n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0 ? suffix : "";
}

// A variable's column: its name with the model's unit (mm variables hold metres).
std::string variable_column(const std::string& name) {
    const auto mm = name.rfind("_mm");
    return mm != std::string::npos && mm + 3 == name.size() ? name.substr(0, mm) + "_m" : name;
}

std::vector<std::string> variable_columns(const model::DesignSpec& s) {
    std::vector<std::string> c;
    for (const auto& v : s.variables) c.push_back(variable_column(v.name));
    return c;
}

void add_values(std::vector<std::string>& row, const model::DesignSpec& s, const DesignPoint& p) {
    for (const auto& v : s.variables) row.push_back(num(p.at(v.name)));
}

std::string people(const std::string& outcome, double v) {
    const auto [unit, f] = display_unit(outcome);
    return std::isfinite(v) ? fmt::format("{:.4g}", v * f) : "-";
}

}  // namespace

std::pair<std::string, double> display_unit(const std::string& outcome) {
    if (!ends_with_unit(outcome, "_C_kg").empty()) return {"uC/kg", 1e6};
    if (!ends_with_unit(outcome, "_C").empty()) return {"nC", 1e9};
    return {"", 1.0};
}

io::CsvRows runs_csv(const model::DesignSpec& s, const std::vector<std::string>& outcomes, const std::vector<DesignRun>& runs) {
    io::CsvRows t;
    t.comment = "every DEM run of the design study; SI units; an incomplete run's outcomes are empty (never averaged)";
    t.columns = {"role", "point", "replicate", "seed"};
    for (const auto& c : variable_columns(s)) t.columns.push_back(c);
    for (const char* c : {"complete", "incomplete", "wall_time_s"}) t.columns.push_back(c);
    for (const auto& o : outcomes) t.columns.push_back(o);
    for (const DesignRun& r : runs) {
        std::vector<std::string> row{r.job.role, std::to_string(r.job.point), std::to_string(r.job.replicate), std::to_string(r.job.seed)};
        add_values(row, s, r.job.values);
        row.push_back(r.complete() ? "1" : "0");
        row.push_back(r.outcome.incomplete);
        row.push_back(fmt::format("{:.3f}", r.outcome.wall_s));
        for (const double v : r.outcome.values) row.push_back(r.complete() ? num(v) : "");
        t.rows.push_back(row);
    }
    return t;
}

io::CsvRows points_csv(const model::DesignSpec& s, const std::vector<std::string>& outcomes, const std::vector<PointSummary>& p) {
    io::CsvRows t;
    t.comment = "per design point: the mean of each outcome over its complete replicates; SI units";
    t.columns = {"point"};
    for (const auto& c : variable_columns(s)) t.columns.push_back(c);
    for (const char* c : {"runs", "complete", "clogged"}) t.columns.push_back(c);
    for (const auto& o : outcomes) t.columns.push_back(o);
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::vector<std::string> row{std::to_string(i)};
        add_values(row, s, p[i].values);
        row.push_back(std::to_string(p[i].runs));
        row.push_back(std::to_string(p[i].complete));
        row.push_back(std::to_string(p[i].clogged));
        for (const auto& m : p[i].stats) row.push_back(m.n > 0 ? num(m.mean) : "");
        t.rows.push_back(row);
    }
    return t;
}

io::Table surface_table(const std::vector<OutcomeSurface>& surfaces) {
    io::Table t;
    t.title = "Response surfaces (Kriging, Matern 5/2, constant trend, noise = pooled replicate variance / replicates)";
    const io::Format e9 = io::finite_or(io::spec_format("{:.9e}"), ""), g4 = io::finite_or(io::spec_format("{:.4g}"), "-");
    t.columns = {io::Column("outcome", "outcome"), io::Column("points", "points"),
                 io::Column("replicates", "replicates", io::spec_format("{:.3f}"), io::spec_format("{:.2f}")),
                 io::Column("replicate_sd", "run SD", e9, g4), io::Column("point_se", "point SE", e9, g4),
                 io::Column("loo_rmse", "LOO RMSE", e9, g4), io::Column("loo_over_se", "LOO / SE", e9, io::spec_format("{:.2f}")),
                 io::Column("unit", "unit").text_only()};
    for (const auto& s : surfaces) {
        const double se = s.replicate_sd / std::sqrt(s.replicates);
        const auto [unit, f] = display_unit(s.outcome);
        t.add({s.outcome, s.points, s.replicates, io::differ(people(s.outcome, s.replicate_sd), s.replicate_sd),
               io::differ(people(s.outcome, se), se), io::differ(people(s.outcome, s.loo_rmse), s.loo_rmse), s.loo_rmse / se, unit});
    }
    t.notes.push_back("LOO / SE near 1: the surface predicts a left-out point as well as its own replicates measure it; "
                      "well above 1: the surface misses structure (or the design is too sparse there).");
    return t;
}

io::Table candidates_table(const model::DesignSpec& s, const std::vector<Candidate>& c) {
    io::Table t;
    const std::string& obj = s.objectives.front().outcome;
    t.title = fmt::format("Best designs by the surfaces ({} {}), one per combination of the discrete variables",
                          s.objectives.front().maximise ? "maximise" : "minimise", obj);
    const io::Format e9 = io::finite_or(io::spec_format("{:.9e}"), ""), g4 = io::finite_or(io::spec_format("{:.4g}"), "-");
    t.columns.push_back(io::Column("rank", "rank"));
    for (const auto& v : s.variables)
        t.columns.push_back(io::Column(variable_column(v.name), v.name, e9, g4).scaled_in_text(v.name.find("_mm") != std::string::npos ? 1e3 : 1.0));
    const auto [unit, f] = display_unit(obj);
    t.columns.push_back(io::Column("predicted", "predicted" + (unit.empty() ? "" : " [" + unit + "]"), e9, g4).scaled_in_text(f));
    t.columns.push_back(io::Column("predicted_sd", "predicted SD", e9, g4).scaled_in_text(f));
    t.columns.push_back(io::Column("predicted_clog_fraction", "predicted clog fraction", e9, io::spec_format("{:.3f}")));
    for (std::size_t k = 0; k < c.size(); ++k) {
        std::vector<io::Cell> row{static_cast<int>(k + 1)};
        for (const auto& v : s.variables) row.push_back(c[k].values.at(v.name));
        for (const double v : {c[k].predicted, c[k].predicted_sd, c[k].predicted_clog}) row.push_back(v);
        t.add(row);
    }
    return t;
}

io::CsvRows front_csv(const model::DesignSpec& s, const std::vector<FrontPoint>& front) {
    io::CsvRows t;
    t.comment = "the predicted Pareto front of the two objectives over quasi-random feasible designs; SI units";
    t.columns = variable_columns(s);
    const std::string &a = s.objectives[0].outcome, &b = s.objectives[1].outcome;
    for (const auto& c : {a, a + "_sd", b, b + "_sd"}) t.columns.push_back(c);
    for (const auto& f : front) {
        std::vector<std::string> row;
        add_values(row, s, f.values);
        for (const double v : {f.first, f.first_sd, f.second, f.second_sd}) row.push_back(num(v));
        t.rows.push_back(row);
    }
    return t;
}

io::Table confirmation_table(const model::DesignSpec& s, const std::vector<Confirmation>& c) {
    const io::Format e9 = io::finite_or(io::spec_format("{:.9e}"), ""), g4 = io::finite_or(io::spec_format("{:.4g}"), "-");
    io::Table t;
    t.title = "Confirmation: fresh replicates at the proposed designs and the paper's, each objective";
    t.columns = {io::Column("design", "design"), io::Column("objective", "objective"), io::Column("runs", "runs"),
                 io::Column("complete", "complete").csv_only(), io::Column("clogged", "clogged"), io::Column("rejected", "rejected").csv_only(),
                 io::Column("mean", "mean", e9, g4), io::Column("ci95_half_width", "95% CI +-", e9, g4),
                 io::Column("predicted", "predicted", e9, g4), io::Column("predicted_sd", "pred. SD", e9, g4),
                 io::Column("predicted_inside_ci", "pred. inside CI"), io::Column("difference_vs_paper", "vs paper", e9, g4),
                 io::Column("difference_ci95_low", "diff CI low", e9, g4), io::Column("difference_ci95_high", "diff CI high", e9, g4),
                 io::Column("welch_t", "Welch t", e9, g4).csv_only(), io::Column("welch_dof", "Welch dof", e9, g4).csv_only(),
                 io::Column("welch_p", "Welch p", e9, io::finite_or(io::spec_format("{:.3g}"), "-")), io::Column("unit", "unit").text_only()};
    const Confirmation* paper = nullptr;
    for (const auto& x : c)
        if (x.design == "paper") paper = &x;
    for (const auto& x : c)
        for (std::size_t k = 0; k < s.objectives.size(); ++k) {
            const std::string& obj = s.objectives[k].outcome;
            const auto [unit, f] = display_unit(obj);
            const std::vector<double>& v = x.objective_values[k];
            const numerics::MeanCI m = numerics::mean_ci95(v);
            const bool inside = std::abs(x.predicted[k] - m.mean) <= m.half_width;
            double diff = std::nan(""), lo = std::nan(""), hi = std::nan("");
            numerics::WelchTest w{std::nan(""), std::nan(""), std::nan("")};
            if (paper && &x != paper && v.size() > 1 && paper->objective_values[k].size() > 1) {
                const numerics::MeanCI p = numerics::mean_ci95(paper->objective_values[k]);
                w = numerics::welch_t_test(v, paper->objective_values[k]);
                diff = m.mean - p.mean;
                // Welch's interval: diff +- t_{0.975, dof} sqrt(s_a^2/n_a + s_b^2/n_b).
                const double se = std::sqrt(m.stddev * m.stddev / m.n + p.stddev * p.stddev / p.n);
                const double tq = gsl_cdf_tdist_Pinv(0.975, w.dof);
                lo = diff - tq * se, hi = diff + tq * se;
            }
            const std::string label = x.design + (x.rejected ? " (rejected: a replicate clogged or stopped)" : "") +
                                      (x.outside_ranges ? " (outside the design's ranges: the surface extrapolates)" : "");
            auto shown = [&](double y) { return io::differ(people(obj, y), y); };
            t.add({io::differ(label, x.design), obj, x.runs, x.complete, x.clogged, x.rejected ? 1 : 0, shown(m.mean), shown(m.half_width),
                   shown(x.predicted[k]), shown(x.predicted_sd[k]), io::yes_no(inside), shown(diff), shown(lo), shown(hi), w.t, w.dof,
                   w.p_value, unit});
        }
    return t;
}

}  // namespace tribo::study
