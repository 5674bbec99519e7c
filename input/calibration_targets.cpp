#include "input/calibration_targets.h"

#include "input/csv_table.h"

#include <algorithm>
#include <set>

namespace tribo::input {

namespace {
constexpr const char* case_column = "case_id";
constexpr const char* end_a_column = "sim_range_end_a_C";
constexpr const char* end_b_column = "sim_range_end_b_C";
constexpr const char* ratio_column = "pp_over_pw";
constexpr const char* ci_column = "pp_over_pw_ci95";
constexpr const char* source_column = "source";
}  // namespace

std::vector<model::CalibrationTarget> load_calibration_targets(const std::string& path,
                                                               const std::vector<std::string>& known_cases,
                                                               const std::string& origin) {
    const CsvTable t = CsvTable::load(path, origin);
    t.check({text_column(case_column), number_column(end_a_column, range::finite), number_column(end_b_column, range::finite),
             number_column(ratio_column, range::positive), number_column(ci_column, range::positive), text_column(source_column)});
    t.require_rows("calibration targets");
    std::vector<model::CalibrationTarget> targets;
    std::set<std::string> seen;
    for (std::size_t r = 0; r < t.rows(); ++r) {
        model::CalibrationTarget c;
        c.case_id = t.text(r, case_column);
        if (std::find(known_cases.begin(), known_cases.end(), c.case_id) == known_cases.end()) {
            std::string list;
            for (const std::string& k : known_cases) list += (list.empty() ? "" : ", ") + k;
            t.fail(r, case_column, "is not a known case (known: " + (list.empty() ? std::string("none") : list) + ")");
        }
        if (!seen.insert(c.case_id).second) t.fail(r, case_column, "is given a second time");
        const double a = t.number(r, end_a_column), b = t.number(r, end_b_column);
        c.sim_range_low_C = std::min(a, b);
        c.sim_range_high_C = std::max(a, b);
        c.pp_over_pw = t.number(r, ratio_column, range::positive);
        c.pp_over_pw_ci95 = t.number(r, ci_column, range::positive);
        c.source = t.text(r, source_column);
        targets.push_back(std::move(c));
    }
    return targets;
}

}  // namespace tribo::input
