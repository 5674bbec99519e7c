#pragma once
// The area-consistent reading of particle-particle kappa_c (a case's charging.pp_kappa =
// "area_consistent", a declared reading in cases/unpublished.toml): every species' self ratio
// dA_paper / dA_ours, from the same apparatus collision as `tribo calibrate --area-consistent`
// (study/calibration/area_consistent_kappa_tables.h: Eq. 19's area over our CVODE collision at the documented PP
// drop height and angle), put into the case for dem/charging to scale Tables 3-6 with.
#include "model/dem_case.h"

namespace tribo::input { class MaterialLibrary; }

namespace tribo::study {

// The case with charging.pp_self_area_ratio filled when its reading is area_consistent (and
// charging is on); otherwise the case unchanged. `lib`: the case's materials with its declared
// inputs in force (input::case_library), so a fitted modulus moves our area. A species without a
// row in the species table is an InputError naming the table.
model::DemCase with_pp_area_ratios(model::DemCase c, const input::MaterialLibrary& lib);

}  // namespace tribo::study
