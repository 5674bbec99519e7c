#pragma once
// The Pareto front of two objectives: the points no other point dominates. Point j dominates
// point i when j is at least as good as i in both objectives and strictly better in one (each
// objective maximised or minimised as declared). Equal points do not dominate each other, so
// all copies of a front point are on the front.
//
// O(n log n): sort by the first objective (best first, ties by the second, best first), then one
// sweep keeping the best second objective seen at a strictly better first objective (Kung, Luccio
// & Preparata, J. ACM 22 (1975) 469-476, for two objectives).
#include <vector>

namespace tribo::numerics {

enum class Sense { maximise, minimise };

// Indices of the non-dominated points, ordered by the first objective from best to worst (ties
// in index order). Throws std::invalid_argument when the sizes differ or a value is NaN.
std::vector<int> pareto_front(const std::vector<double>& first, Sense first_sense,
                              const std::vector<double>& second, Sense second_sense);

}  // namespace tribo::numerics
