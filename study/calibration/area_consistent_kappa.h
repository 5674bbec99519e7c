#pragma once
// Area-consistent charging efficiencies: the paper fitted kappa_c (Eqs. 16-18) through its own DEM
// contact area dA, and kappa_c ~ 1/dA for a measured charge; so a kappa_c used with another contact
// model must be rescaled by the ratio of the two areas of the same apparatus collision,
//     kappa' = kappa * dA_paper / dA_ours,
// for it to move the same charge in that collision. Pure functions of the ratios.
//   similar PP (Table 3 kappa_pp_self): dA_paper = 4 pi r^2 / kappa_pp_self,avg (Eq. 19, the paper's
//     rule for neutral similar particles), dA_ours = our same-species collision at the apparatus
//     impact. One ratio per species for min, avg and max: the area belongs to the collision, the
//     spread to the measurement, so the paper's relative spread is kept (and kappa'_avg is Eq. 19
//     with our area).
//   PW (kappa_pw): the paper gives no wall area; the ratio is a declared input, wall_area_ratio.
//   dissimilar PP (Tables 4-6): the geometric mean of the two species' self ratios. It is symmetric
//     in a and b, the identity when both species' areas agree, and it equals either one when they
//     agree with each other; the paper publishes no pair area to do better (its kappa_pp of
//     dissimilar pairs came from measured charges that are not published).
#include "study/calibration/charging_table_rows.h"

#include <vector>

namespace tribo::study {

// dA_paper / dA_ours of a species' similar contact: (4 pi r^2 / kappa_pp_self,avg) / our_area (Eq. 19).
double self_area_ratio(const SpeciesRow& paper, double our_self_area_m2);

// kappa' = kappa * ratio for min, avg and max (kappa ~ 1/dA, Eqs. 16-18).
ParameterRange rescale(const ParameterRange& kappa, double ratio);

// The species row with kappa_pp_self scaled by its self ratio and kappa_pw by wall_area_ratio;
// gamma and q0 unchanged (they do not depend on the area, Eqs. 13-14).
SpeciesRow consistent_species(const SpeciesRow& paper, double self_ratio, double wall_area_ratio);

// The dissimilar-pair rule: sqrt(ratio_a * ratio_b).
double pair_area_ratio(double self_ratio_a, double self_ratio_b);
PairRow consistent_pair(const PairRow& paper, double self_ratio_a, double self_ratio_b);

}  // namespace tribo::study
