#pragma once
// The published bulk-charge experiments (Tables 8-9, cases/paper/experiments.csv), by case id
// and condition (baffle, no-baffle).
#include "input/csv_table.h"
#include "study/core/agreement.h"

#include <string>

namespace tribo::study {

struct Experiment {
    bool has = false;
    double value_C = 0.0, ci95_C = 0.0;
    bool inside(double lo, double hi) const { return has && agreement(value_C, ci95_C, lo, hi).inside; }
    bool intersects(double lo, double hi) const { return has && agreement(value_C, ci95_C, lo, hi).intersects; }
};

inline Experiment find_experiment(const input::CsvTable& experiments, const std::string& case_id,
                                  const std::string& condition = "baffle") {
    Experiment e;
    for (std::size_t k = 0; k < experiments.rows(); ++k)
        if (experiments.text(k, "case_id") == case_id && experiments.text(k, "condition") == condition)
            e = {true, experiments.number(k, "bulk_charge_C"), experiments.number(k, "ci95_C")};
    return e;
}

}  // namespace tribo::study
