#include "numerics/morris.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tribo::numerics {

namespace {
struct RngFree {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};
}  // namespace

namespace {
using Points = std::vector<std::vector<double>>;

// Campolongo's distance between trajectories a and b (each k + 1 points from `first`).
double trajectory_distance(const Points& pts, std::size_t a, std::size_t b, std::size_t len) {
    double d = 0.0;
    for (std::size_t i = 0; i < len; ++i)
        for (std::size_t j = 0; j < len; ++j) {
            double s = 0.0;
            const auto& x = pts[a * len + i];
            const auto& y = pts[b * len + j];
            for (std::size_t c = 0; c < x.size(); ++c) s += (x[c] - y[c]) * (x[c] - y[c]);
            d += std::sqrt(s);
        }
    return d;
}
}  // namespace

MorrisDesign morris_design(int k, int r, int p, std::uint64_t seed, int candidates) {
    if (candidates > r) {
        if (r < 2) throw std::invalid_argument("morris_design: needs r >= 2 trajectories (sigma needs two effects)");
        const MorrisDesign all = morris_design(k, candidates, p, seed, 0);
        const std::size_t m = static_cast<std::size_t>(candidates), len = static_cast<std::size_t>(k) + 1;
        std::vector<std::vector<double>> d2(m, std::vector<double>(m, 0.0));
        for (std::size_t a = 0; a < m; ++a)
            for (std::size_t b = a + 1; b < m; ++b) d2[a][b] = d2[b][a] = std::pow(trajectory_distance(all.points, a, b, len), 2);
        std::vector<bool> kept(m, true);
        for (std::size_t left = m; left > static_cast<std::size_t>(r); --left) {
            std::size_t worst = m;
            double least = std::numeric_limits<double>::infinity();
            for (std::size_t a = 0; a < m; ++a) {
                if (!kept[a]) continue;
                double s = 0.0;
                for (std::size_t b = 0; b < m; ++b)
                    if (kept[b]) s += d2[a][b];
                if (s < least) {
                    least = s;
                    worst = a;
                }
            }
            kept[worst] = false;
        }
        MorrisDesign d = all;
        d.r = r;
        d.points.clear();
        d.moved.clear();
        for (std::size_t t = 0; t < m; ++t) {
            if (!kept[t]) continue;
            d.points.insert(d.points.end(), all.points.begin() + t * len, all.points.begin() + (t + 1) * len);
            d.moved.insert(d.moved.end(), all.moved.begin() + t * k, all.moved.begin() + (t + 1) * k);
        }
        return d;
    }

    if (k < 1) throw std::invalid_argument("morris_design: needs k >= 1 inputs");
    if (r < 2) throw std::invalid_argument("morris_design: needs r >= 2 trajectories (sigma needs two effects)");
    if (p < 2 || p % 2 != 0) throw std::invalid_argument("morris_design: needs an even number p >= 2 of levels");
    MorrisDesign d;
    d.k = k;
    d.r = r;
    d.p = p;
    d.seed = seed;
    const int jump = p / 2;  // Delta in grid steps: p / (2 (p - 1)) = (p / 2) / (p - 1)
    d.delta = static_cast<double>(jump) / (p - 1);
    std::unique_ptr<gsl_rng, RngFree> rng(gsl_rng_alloc(gsl_rng_mt19937));
    gsl_rng_set(rng.get(), static_cast<unsigned long>(seed));
    std::vector<int> level(k), order(k);
    for (int t = 0; t < r; ++t) {
        for (int i = 0; i < k; ++i) level[i] = static_cast<int>(gsl_rng_uniform_int(rng.get(), static_cast<unsigned long>(p)));
        std::iota(order.begin(), order.end(), 0);
        gsl_ran_shuffle(rng.get(), order.data(), order.size(), sizeof(int));
        const auto point = [&] {
            std::vector<double> u(k);
            for (int i = 0; i < k; ++i) u[i] = static_cast<double>(level[i]) / (p - 1);
            return u;
        };
        d.points.push_back(point());
        for (int j = 0; j < k; ++j) {
            const int i = order[j];
            level[i] += level[i] + jump <= p - 1 ? jump : -jump;
            d.points.push_back(point());
            d.moved.push_back(i);
        }
    }
    return d;
}

MorrisResult morris_analyse(const MorrisDesign& d, const std::vector<std::vector<double>>& outputs) {
    const std::size_t n_points = static_cast<std::size_t>(d.r) * (d.k + 1);
    if (d.points.size() != n_points || d.moved.size() != static_cast<std::size_t>(d.r) * d.k)
        throw std::invalid_argument("morris_analyse: the design is not a Morris design");
    if (outputs.size() != n_points)
        throw std::invalid_argument("morris_analyse: " + std::to_string(outputs.size()) + " outputs for " +
                                    std::to_string(n_points) + " design points");
    const std::size_t nq = outputs.front().size();
    for (const auto& o : outputs)
        if (o.size() != nq) throw std::invalid_argument("morris_analyse: points differ in their count of outputs");

    MorrisResult res;
    res.elementary.assign(nq, std::vector<std::vector<double>>(d.k));
    for (int t = 0; t < d.r; ++t)
        for (int j = 0; j < d.k; ++j) {
            const std::size_t before = static_cast<std::size_t>(t) * (d.k + 1) + j, after = before + 1;
            const int i = d.moved[static_cast<std::size_t>(t) * d.k + j];
            const double du = d.points[after][i] - d.points[before][i];
            for (std::size_t q = 0; q < nq; ++q) {
                const double y0 = outputs[before][q], y1 = outputs[after][q];
                if (std::isfinite(y0) && std::isfinite(y1)) res.elementary[q][i].push_back((y1 - y0) / du);
            }
        }

    const double nan = std::numeric_limits<double>::quiet_NaN();
    res.effects.assign(nq, std::vector<MorrisEffect>(d.k));
    for (std::size_t q = 0; q < nq; ++q)
        for (int i = 0; i < d.k; ++i) {
            const std::vector<double>& ee = res.elementary[q][i];
            MorrisEffect& e = res.effects[q][i];
            e.n = static_cast<int>(ee.size());
            if (ee.empty()) {
                e.mu = e.mu_star = e.sigma = e.mu_star_ci95 = nan;
                continue;
            }
            double s = 0.0, sa = 0.0;
            for (double x : ee) {
                s += x;
                sa += std::abs(x);
            }
            e.mu = s / e.n;
            e.mu_star = sa / e.n;
            if (e.n < 2) {
                e.sigma = e.mu_star_ci95 = nan;
                continue;
            }
            double v = 0.0, va = 0.0;
            for (double x : ee) {
                v += (x - e.mu) * (x - e.mu);
                va += (std::abs(x) - e.mu_star) * (std::abs(x) - e.mu_star);
            }
            e.sigma = std::sqrt(v / (e.n - 1));
            e.mu_star_ci95 = gsl_cdf_tdist_Pinv(0.975, e.n - 1.0) * std::sqrt(va / (e.n - 1)) / std::sqrt(double(e.n));
        }
    return res;
}

double morris_spread(const MorrisDesign& d) {
    const std::size_t len = static_cast<std::size_t>(d.k) + 1;
    double s = 0.0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(d.r); ++a)
        for (std::size_t b = a + 1; b < static_cast<std::size_t>(d.r); ++b) s += std::pow(trajectory_distance(d.points, a, b, len), 2);
    return std::sqrt(s);
}

std::vector<int> morris_ranking(const MorrisResult& result, int q) {
    const auto& eff = result.effects.at(static_cast<std::size_t>(q));
    std::vector<int> order(eff.size());
    std::iota(order.begin(), order.end(), 0);
    // NaN (no effects) ranks last.
    const auto key = [&](int i) { return std::isfinite(eff[i].mu_star) ? eff[i].mu_star : -1.0; };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) > key(b); });
    return order;
}

}  // namespace tribo::numerics
