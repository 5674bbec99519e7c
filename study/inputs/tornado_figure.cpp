#include "study/inputs/tornado_figure.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tribo::study {

std::vector<int> tornado_order(const std::vector<TornadoSample>& samples, std::size_t n_inputs) {
    std::vector<double> key(n_inputs, 0.0);
    for (const TornadoSample& s : samples)
        for (std::size_t i = 0; i < n_inputs; ++i)
            if (std::isfinite(s.mu_star.at(i))) key[i] += s.mu_star[i] / static_cast<double>(samples.size());
    std::vector<int> order(n_inputs);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] > key[b]; });
    return order;
}

plots::Figure tornado_figure(const std::string& name, const std::string& title, const std::string& y_label,
                             const std::vector<std::string>& inputs, const std::vector<TornadoSample>& samples) {
    plots::Figure f;
    f.name = name;
    f.title = title;
    f.x_label = "declared input (largest μ* first)";
    f.y_label = y_label;
    const std::vector<int> order = tornado_order(samples, inputs.size());
    for (int i : order) f.x_tick_labels.push_back(inputs[i]);
    const double n = static_cast<double>(samples.size());
    const double slot = 0.8 / n, half = 0.4 * slot;  // each sample's bar: 80% of its slot
    for (std::size_t s = 0; s < samples.size(); ++s) {
        // A bar is a band from 0 to mu* over [x - half, x + half]; consecutive bars of one series
        // are joined at height zero, so one series (one colour) draws every bar of a sample.
        plots::Series bars{samples[s].label + ": μ*", plots::Style::band, {}, {}, {}, {}};
        plots::Series ci{samples[s].label + ": 95% CI of μ*", plots::Style::y_error_bars, {}, {}, {}, {}};
        for (std::size_t k = 0; k < order.size(); ++k) {
            const int i = order[k];
            const double m = samples[s].mu_star.at(i), c = samples[s].ci95.at(i);
            if (!std::isfinite(m)) continue;
            const double x = static_cast<double>(k) - 0.4 + slot * (static_cast<double>(s) + 0.5);
            for (const auto& [dx, top] : {std::pair{-half, 0.0}, {-half, m}, {half, m}, {half, 0.0}}) {
                bars.x.push_back(x + dx);
                bars.y_low.push_back(std::min(0.0, top));
                bars.y_high.push_back(std::max(0.0, top));
            }
            if (std::isfinite(c)) {
                ci.x.push_back(x);
                ci.y.push_back(m);
                ci.y_low.push_back(m - c);
                ci.y_high.push_back(m + c);
            }
        }
        if (!bars.x.empty()) f.series.push_back(std::move(bars));
        if (!ci.x.empty()) f.series.push_back(std::move(ci));
    }
    return f;
}

}  // namespace tribo::study
