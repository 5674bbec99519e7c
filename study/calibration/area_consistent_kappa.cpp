#include "study/calibration/area_consistent_kappa.h"

#include "dem/charging/area_ratio.h"

#include <cmath>
#include <numbers>

namespace tribo::study {

double self_area_ratio(const SpeciesRow& paper, double our_self_area_m2) {
    const double paper_area = 4.0 * std::numbers::pi * paper.radius_m * paper.radius_m / paper.kappa_pp_self.avg;  // Eq. 19
    return paper_area / our_self_area_m2;
}

ParameterRange rescale(const ParameterRange& kappa, double ratio) {
    return {kappa.min * ratio, kappa.avg * ratio, kappa.max * ratio};  // kappa ~ 1/dA (Eqs. 16-18)
}

SpeciesRow consistent_species(const SpeciesRow& paper, double self_ratio, double wall_area_ratio) {
    SpeciesRow r = paper;
    r.kappa_pp_self = rescale(paper.kappa_pp_self, self_ratio);
    r.kappa_pw = rescale(paper.kappa_pw, wall_area_ratio);
    return r;
}

double pair_area_ratio(double self_ratio_a, double self_ratio_b) { return charging::pair_area_ratio(self_ratio_a, self_ratio_b); }

PairRow consistent_pair(const PairRow& paper, double self_ratio_a, double self_ratio_b) {
    PairRow r = paper;
    r.kappa_pp = rescale(paper.kappa_pp, pair_area_ratio(self_ratio_a, self_ratio_b));
    return r;
}

}  // namespace tribo::study
