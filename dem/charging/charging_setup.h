#pragma once
// The charge channels of a case, from the parameter tables it references (Table 3 per species,
// Tables 4-6 per pair of species), looked up by material and radius.
#include "model/dem_case.h"
#include "dem/charging/charge_tracker.h"

#include <vector>

namespace tribo::charging {

// Throws InputError naming the table, the species (or pair) and the case when a lookup fails.
std::vector<model::ChargeChannel> load_channels(const model::DemCase& c);

}  // namespace tribo::charging
