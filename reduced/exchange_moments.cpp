#include "reduced/exchange_moments.h"

#include "dem/charging/transfer.h"
#include "numerics/cvode_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tribo::reduced {

namespace {
// E[h(dA)] over a quantile function: midpoint rule over 2000 levels (the quantile function is
// piecewise linear, h smooth: error far below the Monte Carlo's).
template <class H>
double expect(const EmpiricalDistribution& d, H h) {
    constexpr int n = 2000;
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += h(d.quantile((k + 0.5) / n));
    return s / n;
}

double rate_at(const std::vector<double>& rates, double bin_s, double tau) {
    if (rates.empty()) return 0.0;
    return rates[std::min(rates.size() - 1, static_cast<std::size_t>(std::max(0.0, tau) / bin_s))];
}

struct PairCoefficients {  // expectations over dA for species s meeting p
    double a = 0, b = 0, c = 0, one_minus_a_sq = 0, b_sq = 0, c_sq = 0, one_minus_a_b = 0, one_minus_a_c = 0, bc = 0;
};

double survival(const std::vector<double>& sorted_residence, double tau) {
    const auto above = sorted_residence.end() - std::upper_bound(sorted_residence.begin(), sorted_residence.end(), tau);
    return double(above) / double(sorted_residence.size());
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    if (at <= x.front()) return y.front();
    if (at >= x.back()) return y.back();
    const std::size_t k = std::upper_bound(x.begin(), x.end(), at) - x.begin();
    const double f = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + f * (y[k] - y[k - 1]);
}
}  // namespace

ExchangeMoments exchange_moments(const PopulationInput& in, const model::ChargeChannel& ch, int grid_points) {
    const std::size_t ns = in.species.size();
    if (ch.species.size() != ns || ch.pairs.size() != ns * ns) throw std::invalid_argument("exchange moments: parameter set does not match");
    if (grid_points < 3) throw std::invalid_argument("exchange moments: at least 3 grid points");
    check_population_input(in);
    // Ages, survival, hold-up shares.
    std::vector<std::vector<double>> residence(ns);
    std::vector<double> count(ns, 0.0), mean_res(ns, 0.0);
    double longest = 0.0;
    for (std::size_t s = 0; s < ns; ++s) {
        residence[s] = in.species[s].residence_s;
        if (residence[s].empty()) throw std::invalid_argument("exchange moments: a species without residence times");
        std::sort(residence[s].begin(), residence[s].end());
        for (double r : residence[s]) mean_res[s] += r / residence[s].size();
        longest = std::max(longest, residence[s].back());
    }
    for (int k : in.feed_species) count[k] += 1.0;
    std::vector<double> tau(grid_points);
    for (int g = 0; g < grid_points; ++g) tau[g] = longest * g / (grid_points - 1);
    std::vector<std::vector<double>> S(ns, std::vector<double>(grid_points));
    for (std::size_t s = 0; s < ns; ++s)
        for (int g = 0; g < grid_points; ++g) S[s][g] = survival(residence[s], tau[g]);
    auto age_average = [&](std::size_t s, auto value) {  // trapezoid of value(g) S(tau_g) over S
        double num = 0.0, den = 0.0;
        for (int g = 0; g + 1 < grid_points; ++g) {
            const double w = 0.5 * (tau[g + 1] - tau[g]);
            num += w * (value(g) * S[s][g] + value(g + 1) * S[s][g + 1]);
            den += w * (S[s][g] + S[s][g + 1]);
        }
        return den > 0.0 ? num / den : 0.0;
    };

    // Wall and pair coefficients (expectations over dA).
    std::vector<double> surface(ns), f1(ns, 1.0), f2(ns, 1.0), f_1mf(ns, 0.0), omf_sq(ns, 0.0);
    for (std::size_t s = 0; s < ns; ++s) {
        surface[s] = charging::sphere_surface(in.species[s].radius_m);
        const auto& d = in.species[s].wall_dA;
        if (d.empty()) continue;
        const double k = ch.species[s].kappa_pw / surface[s];
        f1[s] = expect(d, [&](double dA) { return std::exp(-k * dA); });
        f2[s] = expect(d, [&](double dA) { return std::exp(-2.0 * k * dA); });
        f_1mf[s] = f1[s] - f2[s];
        omf_sq[s] = 1.0 - 2.0 * f1[s] + f2[s];
    }
    std::vector<std::vector<PairCoefficients>> pc(ns, std::vector<PairCoefficients>(ns));
    for (std::size_t s = 0; s < ns; ++s)
        for (std::size_t p = 0; p < ns; ++p) {
            // The event's dA distribution as the initiator sees it (the lower species index starts).
            const std::size_t lo = std::min(s, p), hi = std::max(s, p);
            if (hi >= in.species[lo].pair_dA.size() || in.species[lo].pair_dA[hi].empty()) continue;
            const auto& d = in.species[lo].pair_dA[hi];
            const double inv = 1.0 / surface[s] + 1.0 / surface[p];
            const double kappa = s == p ? ch.species[s].kappa_pp_self : ch.pairs[s * ns + p].kappa_pp;
            const double e0g = s == p ? 0.0 : ch.pairs[s * ns + p].eps0_gamma;
            auto one_minus_g = [&](double dA) { return -std::expm1(-kappa * dA * inv); };
            PairCoefficients& c = pc[s][p];
            const double as = 1.0 / (inv * surface[s]), bs = 1.0 / (inv * surface[p]), cs = e0g / inv;
            const double e1 = expect(d, one_minus_g), e2 = expect(d, [&](double dA) { const double x = one_minus_g(dA); return x * x; });
            c.a = as * e1, c.b = bs * e1, c.c = cs * e1;
            c.one_minus_a_sq = 1.0 - 2.0 * as * e1 + as * as * e2;
            c.b_sq = bs * bs * e2, c.c_sq = cs * cs * e2;
            c.one_minus_a_b = bs * e1 - as * bs * e2, c.one_minus_a_c = cs * e1 - as * cs * e2, c.bc = bs * cs * e2;
        }
    // Receiving rates: H_p <lambda_ps> / H_s for p < s, <lambda_ss>/2 for p = s.
    std::vector<std::vector<double>> received(ns, std::vector<double>(ns, 0.0));
    for (std::size_t s = 0; s < ns; ++s)
        for (std::size_t p = 0; p <= s; ++p) {
            const auto& st = in.species[p];
            if (s >= st.pair_rate_per_s.size()) continue;
            const double mean_rate = age_average(p, [&](int g) { return rate_at(st.pair_rate_per_s[s], st.bin_s, tau[g]); });
            received[s][p] = p == s ? 0.5 * mean_rate : (count[p] * mean_res[p]) / (count[s] * mean_res[s]) * mean_rate;
        }
    auto started = [&](std::size_t s, std::size_t p, double t) {
        const auto& st = in.species[s];
        if (p < s || p >= st.pair_rate_per_s.size()) return 0.0;
        return (p == s ? 0.5 : 1.0) * rate_at(st.pair_rate_per_s[p], st.bin_s, t);
    };

    // Fixed point over the partner moments.
    std::vector<double> Q(ns), Q2(ns);
    for (std::size_t s = 0; s < ns; ++s) Q[s] = ch.species[s].initial_charge, Q2[s] = Q[s] * Q[s];
    double scale = 1e-30;
    for (std::size_t s = 0; s < ns; ++s) scale = std::max({scale, std::abs(ch.species[s].initial_charge), std::abs(surface[s] * ch.species[s].sigma_sat_pw)});
    ExchangeMoments out;
    out.species.assign(ns, MomentCurve{tau, std::vector<double>(grid_points), std::vector<double>(grid_points)});
    std::vector<std::vector<double>> m(ns, std::vector<double>(grid_points)), M(ns, std::vector<double>(grid_points));
    // The right-hand side jumps at every species' bin edges: the next one after t.
    auto next_edge = [&](double t) {
        double e = std::numeric_limits<double>::infinity();
        for (const auto& st : in.species) e = std::min(e, (std::floor(t / st.bin_s + 1e-9) + 1.0) * st.bin_s);
        return e;
    };
    bool converged = false;
    for (int it = 0; it < 100; ++it) {
        out.iterations = it + 1;
        double t_now = 0.0;
        auto rhs = [&](double t, const double* y, double* yd) {
            for (std::size_t s = 0; s < ns; ++s) {
                const double mm = y[2 * s] * scale, MM = y[2 * s + 1] * scale * scale;
                const double qs = surface[s] * ch.species[s].sigma_sat_pw;
                const double lw = in.species[s].wall_dA.empty() ? 0.0 : rate_at(in.species[s].wall_rate_per_s, in.species[s].bin_s, t);
                double dm = lw * (1.0 - f1[s]) * (qs - mm);
                double dM = lw * (f2[s] * MM + 2.0 * f_1mf[s] * qs * mm + omf_sq[s] * qs * qs - MM);
                for (std::size_t p = 0; p < ns; ++p) {
                    const double r = started(s, p, t) + received[s][p];
                    if (r == 0.0) continue;
                    const PairCoefficients& c = pc[s][p];
                    dm += r * (-c.a * mm + c.b * Q[p] + c.c);
                    dM += r * (c.one_minus_a_sq * MM + c.b_sq * Q2[p] + c.c_sq + 2.0 * c.one_minus_a_b * mm * Q[p] +
                               2.0 * c.one_minus_a_c * mm + 2.0 * c.bc * Q[p] - MM);
                }
                yd[2 * s] = dm / scale;
                yd[2 * s + 1] = dM / (scale * scale);
            }
        };
        std::vector<double> y(2 * ns);
        for (std::size_t s = 0; s < ns; ++s) y[2 * s] = ch.species[s].initial_charge / scale, y[2 * s + 1] = y[2 * s] * y[2 * s];
        numerics::CvodeSolver solver(static_cast<int>(2 * ns), rhs, [](double, const double*, double*) {}, {}, 1e-10,
                                   std::vector<double>(2 * ns, 1e-14));
        for (std::size_t s = 0; s < ns; ++s) m[s][0] = y[2 * s] * scale, M[s][0] = y[2 * s + 1] * scale * scale;
        for (int g = 1; g < grid_points; ++g) {
            while (t_now < tau[g]) {  // restart at the rate bins' edges (the right-hand side jumps there)
                const double stop = std::min(tau[g], next_edge(t_now));
                solver.start(t_now, y);
                solver.advance_to(stop, y);
                t_now = stop;
            }
            for (std::size_t s = 0; s < ns; ++s) m[s][g] = y[2 * s] * scale, M[s][g] = y[2 * s + 1] * scale * scale;
        }
        double change = 0.0;
        for (std::size_t s = 0; s < ns; ++s) {
            const double q = age_average(s, [&](int g) { return m[s][g]; }), q2 = age_average(s, [&](int g) { return M[s][g]; });
            change = std::max(change, std::abs(q - Q[s]) / scale);
            Q[s] = q, Q2[s] = q2;
        }
        if (change < 1e-12) {
            converged = true;
            break;
        }
    }
    if (!converged) throw std::runtime_error("exchange moments: the partner moments did not converge in 100 iterations");
    for (std::size_t s = 0; s < ns; ++s) {
        out.species[s].mean_C = m[s];
        for (int g = 0; g < grid_points; ++g) out.species[s].variance_C2[g] = std::max(0.0, M[s][g] - m[s][g] * m[s][g]);
        double e1 = 0.0, e2 = 0.0;
        for (double r : residence[s]) e1 += interpolate(tau, m[s], r), e2 += interpolate(tau, M[s], r);
        e1 /= residence[s].size(), e2 /= residence[s].size();
        out.exit_mean_C.push_back(e1);
        out.exit_variance_C2.push_back(std::max(0.0, e2 - e1 * e1));
        out.bulk_C += count[s] * e1;
    }
    return out;
}

}  // namespace tribo::reduced
