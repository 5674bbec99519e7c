#pragma once
// The points of a design study: the design variables' values at a point of the unit cube (a
// quasi-random Sobol design, numerics/sobol_design.h), and the sample's case at those values.
#include "model/dem_case.h"
#include "model/design_spec.h"

#include <map>
#include <string>
#include <vector>

namespace tribo::study {

// Variable values (model units: m, deg, 1/s, a count) by name.
using DesignPoint = std::map<std::string, double>;

// u in [0, 1)^k (one coordinate per variable, in the spec's order) to values: continuous
// min + u (max - min); integer min + floor(u (max - min + 1)); choice values[floor(u n)].
DesignPoint point_at(const model::DesignSpec& s, const std::vector<double>& u);

// The variables' values scaled back to [0, 1]^k for the response surface (continuous and integer
// by their range, a choice by its value's position among the sorted values).
std::vector<double> unit_of(const model::DesignSpec& s, const DesignPoint& p);

// `n` points of the spec's Sobol design, skipping `skip` points of the sequence (the study's
// seed), each rounded by point_at.
std::vector<DesignPoint> design_points(const model::DesignSpec& s, int n, int skip);

// The sample's case (with the study's declared inputs in force) at point p, with DEM seed
// `seed`; every value then checked by the case loader's own rules (input::validate): an
// InputError names the design file, the variable and the value for a case the loader refuses.
model::DemCase case_at_point(const model::DemCase& base, const model::DesignSpec& s, const DesignPoint& p, std::uint64_t seed);

// "name = value, ..." in the design file's units (mm for the *_mm variables), 4 digits, for people.
std::string point_text(const DesignPoint& p);

// The tube's bore over the largest particle diameter of the case (the constraint
// tube_to_particle_diameter_min, known before any run).
double tube_to_particle_diameter(const model::DemCase& c);

// The paper's design (Section 3: 270 deg, 19 mm bore, 45 mm baffle, one segment) at the base
// case's other values, in the spec's variables (a variable it does not fix keeps the base case's value).
DesignPoint paper_design(const model::DemCase& base, const model::DesignSpec& s);

}  // namespace tribo::study
