#include "numerics/surface/pareto.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tribo::numerics {

std::vector<int> pareto_front(const std::vector<double>& first, Sense first_sense,
                              const std::vector<double>& second, Sense second_sense) {
    if (first.size() != second.size())
        throw std::invalid_argument("pareto_front: " + std::to_string(first.size()) + " values of the first objective, " +
                                    std::to_string(second.size()) + " of the second");
    const int n = static_cast<int>(first.size());
    // Both objectives turned into maximised ones.
    std::vector<double> a(n), b(n);
    for (int i = 0; i < n; ++i) {
        if (std::isnan(first[i]) || std::isnan(second[i]))
            throw std::invalid_argument("pareto_front: point " + std::to_string(i) + " has a NaN objective");
        a[i] = first_sense == Sense::maximise ? first[i] : -first[i];
        b[i] = second_sense == Sense::maximise ? second[i] : -second[i];
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int i, int j) {
        if (a[i] != a[j]) return a[i] > a[j];
        if (b[i] != b[j]) return b[i] > b[j];
        return i < j;
    });
    std::vector<int> front;
    bool any_better_first = false;
    double best_second = 0.0;  // the best b among points with a strictly better a (when any)
    for (int g = 0; g < n;) {
        int end = g;  // the group [g, end) of equal a; its best b comes first
        while (end < n && a[order[end]] == a[order[g]]) ++end;
        const double group_best = b[order[g]];
        if (!any_better_first || group_best > best_second)
            for (int k = g; k < end && b[order[k]] == group_best; ++k) front.push_back(order[k]);
        if (!any_better_first || group_best > best_second) best_second = group_best;
        any_better_first = true;
        g = end;
    }
    return front;
}

}  // namespace tribo::numerics
