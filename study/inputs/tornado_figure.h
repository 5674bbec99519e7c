#pragma once
// The tornado plot of a sensitivity study: per quantity, the inputs sorted by mu* (largest
// first, by the mean of mu* over the samples), each sample's mu* as a bar with its 95% CI as an
// error bar, the samples side by side. plots/ has no horizontal-bar style, so the bars stand on a
// categorical x axis (input names, left to right in decreasing order) instead of lying sideways.
#include "plots/figure.h"

#include <string>
#include <vector>

namespace tribo::study {

struct TornadoSample {
    std::string label;                      // the sample's name
    std::vector<double> mu_star, ci95;      // per input (NaN: none)
};

// The inputs in the plot's order: decreasing mean over samples of mu* (NaN counts as 0; ties by index).
std::vector<int> tornado_order(const std::vector<TornadoSample>& samples, std::size_t n_inputs);

// The figure `name`; it has no series if no sample has a finite mu* (the caller then skips it).
plots::Figure tornado_figure(const std::string& name, const std::string& title, const std::string& y_label,
                             const std::vector<std::string>& inputs, const std::vector<TornadoSample>& samples);

}  // namespace tribo::study
