#pragma once
// `tribo calibrate --single-contact FILE`: kappa_c from measured single-contact charge transfers
// through THIS code's own contact area of each row's apparatus (verify/apparatus: CVODE, with the
// DEM stepper beside it), by Eq. 16 (PW), Eq. 17 (dissimilar PP), Eq. 18 or 19 (similar PP);
// then species and pair tables in the Table 3-6 formats.
#include "study/calibration/charging_table_rows.h"
#include "study/calibration/single_contact_input.h"
#include "verify/apparatus.h"

#include <string>
#include <vector>

namespace tribo::input { class MaterialLibrary; }

namespace tribo::study {

struct SingleContactFit {
    SingleContactRow in;
    std::string equation;            // "Eq. 16", "Eq. 17", "Eq. 18", "Eq. 19"
    double normal_speed_m_s = 0.0;
    verify::ContactAreas areas;      // kappa_c uses the CVODE area (dt-independent); the stepper's is reported
    double q_sat_C = 0.0, partner_q_sat_C = 0.0;  // used (from the row, or Eq. 15); 0 where not needed
    ParameterRange kappa;            // from the dq CI ends
    double kappa_avg_stepper = 0.0;  // kappa_c,avg with the stepper's area
};

struct SingleContactCalibration {
    std::vector<SingleContactFit> fits;
    std::vector<SpeciesRow> species;  // complete species (a PW row; PP self from a similar row or Eq. 19)
    std::vector<PairRow> pairs;       // dissimilar PP rows
    std::vector<std::string> notes;   // what was derived how, and what could not be written
    std::vector<io::Table> tables;    // per-row fits, species (Table 3 format), pairs (Tables 4-6 format)
};

struct SingleContactOptions {
    std::string saturation_csv;  // Table 1 format: q_sat by Eq. 15 where a row leaves q_sat_C empty
    verify::ApparatusSettings apparatus;  // gravity, stepper dt, contact options; the PP impact of Eq. 19's default
    bool with_stepper = true;    // also the DEM stepper's area (slower: finds its largest safe dt unless dt_s > 0)
};

SingleContactCalibration calibrate_single_contact(const input::MaterialLibrary& lib, const std::string& csv,
                                                  const SingleContactOptions& o);

}  // namespace tribo::study
