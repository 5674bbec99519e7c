#pragma once
// kappa_c moved to another contact model's areas: kappa_c ~ 1/dA for a measured charge (Eqs. 16-18),
// so a kappa_c fitted through the paper's dA acts in our DEM times dA_paper / dA_ours.
// Dissimilar pairs: the geometric mean of the two species' self ratios (study/calibration/area_consistent_kappa.h
// says why: symmetric, and the identity where both species' areas agree).
#include <cmath>

namespace tribo::charging {

inline double pair_area_ratio(double self_ratio_a, double self_ratio_b) { return std::sqrt(self_ratio_a * self_ratio_b); }

}  // namespace tribo::charging
