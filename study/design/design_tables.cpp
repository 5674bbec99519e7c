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
    t.text.header = {"outcome", "points", "replicates", "run SD", "point SE", "LOO RMSE", "LOO / SE", "unit"};
    t.csv.columns = {"outcome", "points", "replicates", "replicate_sd", "point_se", "loo_rmse", "loo_over_se"};
    for (const auto& s : surfaces) {
        const double se = s.replicate_sd / std::sqrt(s.replicates);
        const auto [unit, f] = display_unit(s.outcome);
        t.text.rows.push_back({s.outcome, std::to_string(s.points), fmt::format("{:.2f}", s.replicates), people(s.outcome, s.replicate_sd),
                               people(s.outcome, se), people(s.outcome, s.loo_rmse), fmt::format("{:.2f}", s.loo_rmse / se), unit});
        t.csv.rows.push_back({s.outcome, std::to_string(s.points), fmt::format("{:.3f}", s.replicates), num(s.replicate_sd), num(se),
                              num(s.loo_rmse), num(s.loo_rmse / se)});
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
    t.text.header = {"rank"};
    t.csv.columns = {"rank"};
    for (const auto& v : s.variables) t.text.header.push_back(v.name), t.csv.columns.push_back(variable_column(v.name));
    for (const char* h : {"predicted", "predicted SD", "predicted clog fraction"}) t.text.header.push_back(h);
    for (const char* h : {"predicted", "predicted_sd", "predicted_clog_fraction"}) t.csv.columns.push_back(h);
    for (std::size_t k = 0; k < c.size(); ++k) {
        std::vector<std::string> text{std::to_string(k + 1)}, csv{std::to_string(k + 1)};
        for (const auto& v : s.variables) {
            const double x = c[k].values.at(v.name);
            text.push_back(fmt::format("{:.4g}", v.name.find("_mm") != std::string::npos ? x * 1e3 : x));
            csv.push_back(num(x));
        }
        text.push_back(people(obj, c[k].predicted));
        text.push_back(people(obj, c[k].predicted_sd));
        text.push_back(fmt::format("{:.3f}", c[k].predicted_clog));
        for (const double v : {c[k].predicted, c[k].predicted_sd, c[k].predicted_clog}) csv.push_back(num(v));
        t.text.rows.push_back(text);
        t.csv.rows.push_back(csv);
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
    const std::string& obj = s.objectives.front().outcome;
    const auto [unit, f] = display_unit(obj);
    io::Table t;
    t.title = fmt::format("Confirmation: fresh replicates ({}) at the proposed designs and the paper's", obj);
    t.text.header = {"design", "runs", "clogged", "mean", "95% CI +-", "predicted", "pred. SD", "predicted inside CI", "vs paper",
                     "diff 95% CI", "Welch p", "unit"};
    t.csv.columns = {"design", "runs", "complete", "clogged", "rejected", "mean", "ci95_half_width", "predicted", "predicted_sd",
                     "predicted_inside_ci", "difference_vs_paper", "difference_ci95_low", "difference_ci95_high", "welch_t", "welch_dof",
                     "welch_p"};
    const Confirmation* paper = nullptr;
    for (const auto& x : c)
        if (x.design == "paper") paper = &x;
    for (const auto& x : c) {
        const numerics::MeanCI m = numerics::mean_ci95(x.objective_values);
        const bool inside = std::abs(x.predicted - m.mean) <= m.half_width;
        double diff = std::nan(""), lo = std::nan(""), hi = std::nan("");
        numerics::WelchTest w{std::nan(""), std::nan(""), std::nan("")};
        if (paper && &x != paper && x.objective_values.size() > 1 && paper->objective_values.size() > 1) {
            const numerics::MeanCI p = numerics::mean_ci95(paper->objective_values);
            w = numerics::welch_t_test(x.objective_values, paper->objective_values);
            diff = m.mean - p.mean;
            // Welch's interval: diff +- t_{0.975, dof} sqrt(s_a^2/n_a + s_b^2/n_b).
            const double se = std::sqrt(m.stddev * m.stddev / m.n + p.stddev * p.stddev / p.n);
            const double tq = gsl_cdf_tdist_Pinv(0.975, w.dof);
            lo = diff - tq * se, hi = diff + tq * se;
        }
        t.text.rows.push_back({x.design + (x.rejected ? " (rejected: a replicate clogged)" : ""), std::to_string(x.runs),
                               std::to_string(x.clogged), people(obj, m.mean), people(obj, m.half_width), people(obj, x.predicted),
                               people(obj, x.predicted_sd), inside ? "yes" : "no", people(obj, diff),
                               std::isfinite(lo) ? fmt::format("[{}, {}]", people(obj, lo), people(obj, hi)) : "-",
                               std::isfinite(w.p_value) ? fmt::format("{:.3g}", w.p_value) : "-", unit});
        t.csv.rows.push_back({x.design, std::to_string(x.runs), std::to_string(x.complete), std::to_string(x.clogged),
                              x.rejected ? "1" : "0", num(m.mean), num(m.half_width), num(x.predicted), num(x.predicted_sd),
                              inside ? "1" : "0", num(diff), num(lo), num(hi), num(w.t), num(w.dof), num(w.p_value)});
    }
    (void)f;
    return t;
}

}  // namespace tribo::study
