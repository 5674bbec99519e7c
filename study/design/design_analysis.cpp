#include "study/design/design_analysis.h"

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>

namespace tribo::study {

std::vector<PointSummary> summarise_points(const model::DesignSpec& s, const std::vector<DesignRun>& runs, int n_points,
                                           std::size_t n_outcomes) {
    std::vector<PointSummary> out(static_cast<std::size_t>(n_points));
    std::vector<std::vector<std::vector<double>>> values(out.size(), std::vector<std::vector<double>>(n_outcomes));
    for (const DesignRun& r : runs) {
        if (r.job.role != "design") continue;
        PointSummary& p = out.at(static_cast<std::size_t>(r.job.point));
        p.values = r.job.values;
        ++p.runs;
        if (!r.complete()) {
            p.clogged += r.outcome.incomplete.find("clog") != std::string::npos ? 1 : 0;
            continue;
        }
        ++p.complete;
        for (std::size_t k = 0; k < n_outcomes; ++k)
            if (std::isfinite(r.outcome.values[k])) values[static_cast<std::size_t>(r.job.point)][k].push_back(r.outcome.values[k]);
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i].runs == 0) throw std::logic_error("summarise_points: a point without runs");
        out[i].unit = unit_of(s, out[i].values);
        for (std::size_t k = 0; k < n_outcomes; ++k) out[i].stats.push_back(numerics::mean_ci95(values[i][k]));
    }
    return out;
}

numerics::KrigingPrediction OutcomeSurface::predict(const std::vector<double>& unit) const {
    if (!surface) throw std::logic_error("OutcomeSurface::predict: no surface for " + outcome);
    return surface->predict(Eigen::Map<const Eigen::VectorXd>(unit.data(), static_cast<long>(unit.size())));
}

namespace {

OutcomeSurface fit(const std::vector<std::vector<double>>& X, const std::vector<double>& y, const std::vector<double>& noise,
                   OutcomeSurface s, int seed) {
    s.points = static_cast<int>(y.size());
    if (y.size() < 3) return s;
    Eigen::MatrixXd x(static_cast<long>(X.size()), static_cast<long>(X.front().size()));
    for (std::size_t i = 0; i < X.size(); ++i)
        for (std::size_t d = 0; d < X[i].size(); ++d) x(static_cast<long>(i), static_cast<long>(d)) = X[i][d];
    numerics::KrigingOptions o;
    o.seed = seed;
    s.surface = std::make_shared<numerics::KrigingSurface>(numerics::KrigingSurface::fit(
        x, Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<long>(y.size())),
        Eigen::Map<const Eigen::VectorXd>(noise.data(), static_cast<long>(noise.size())), o));
    s.loo_rmse = s.surface->leave_one_out().rmse;
    return s;
}

}  // namespace

OutcomeSurface fit_outcome_surface(const std::vector<PointSummary>& points, std::size_t k, const std::string& name, int seed) {
    // Pooled within-point variance: sum (n_i - 1) s_i^2 / sum (n_i - 1) (3 replicates give a
    // poor variance per point; the pool is the scatter of one run whatever the point).
    double ss = 0.0, dof = 0.0, reps = 0.0;
    std::vector<std::vector<double>> X;
    std::vector<double> y, n;
    for (const PointSummary& p : points) {
        const numerics::MeanCI& m = p.stats[k];
        if (m.n == 0) continue;
        X.push_back(p.unit);
        y.push_back(m.mean);
        n.push_back(m.n);
        reps += m.n;
        if (m.n > 1) ss += (m.n - 1) * m.stddev * m.stddev, dof += m.n - 1;
    }
    OutcomeSurface s;
    s.outcome = name;
    s.replicate_sd = dof > 0 ? std::sqrt(ss / dof) : std::nan("");
    s.replicates = y.empty() ? 0.0 : reps / static_cast<double>(y.size());
    std::vector<double> noise;
    for (const double ni : n) noise.push_back(dof > 0 ? ss / dof / ni : 0.0);
    return fit(X, y, noise, s, seed);
}

OutcomeSurface fit_clog_surface(const std::vector<PointSummary>& points, int seed) {
    std::vector<std::vector<double>> X;
    std::vector<double> y, noise;
    double runs = 0.0;
    for (const PointSummary& p : points) {
        X.push_back(p.unit);
        y.push_back(static_cast<double>(p.clogged) / p.runs);
        const double pt = (p.clogged + 1.0) / (p.runs + 2.0);
        noise.push_back(pt * (1.0 - pt) / p.runs);
        runs += p.runs;
    }
    OutcomeSurface s;
    s.outcome = "clog_fraction";
    s.replicates = points.empty() ? 0.0 : runs / static_cast<double>(points.size());
    s.replicate_sd = std::nan("");
    return fit(X, y, noise, s, seed);
}

}  // namespace tribo::study
