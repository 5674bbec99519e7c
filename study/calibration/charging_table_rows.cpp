#include "study/calibration/charging_table_rows.h"

#include <fmt/format.h>

namespace tribo::study {

namespace {
ParameterRange range_of(const input::CsvTable& t, std::size_t k, const std::string& prefix) {
    return {t.number(k, prefix + "_min"), t.number(k, prefix + "_avg"), t.number(k, prefix + "_max")};
}
std::string num(double v) { return fmt::format("{}", v); }  // shortest text that reads back exactly
std::string mm(double r_m) { return fmt::format("{:.9g}", r_m * 1e3); }  // 0.794, not 0.7940000000000001
void add_range(std::vector<std::string>& row, const ParameterRange& r) {
    row.push_back(num(r.min));
    row.push_back(num(r.avg));
    row.push_back(num(r.max));
}
}  // namespace

std::vector<SpeciesRow> species_rows(const input::CsvTable& t) {
    std::vector<SpeciesRow> rows;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        SpeciesRow r;
        r.material = t.text(k, "material");
        r.radius_m = t.number(k, "radius_mm") * 1e-3;
        r.kappa_pp_self = range_of(t, k, "kappa_pp_self");
        r.kappa_pw = range_of(t, k, "kappa_pw");
        r.gamma_pw = range_of(t, k, "gamma_pw");
        r.q0_avg_C = t.number(k, "q0_avg_C");
        rows.push_back(r);
    }
    return rows;
}

std::vector<PairRow> pair_rows(const input::CsvTable& t) {
    std::vector<PairRow> rows;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        PairRow r;
        r.material_a = t.text(k, "material_a");
        r.radius_a_m = t.number(k, "radius_a_mm") * 1e-3;
        r.material_b = t.text(k, "material_b");
        r.radius_b_m = t.number(k, "radius_b_mm") * 1e-3;
        r.kappa_pp = range_of(t, k, "kappa_pp");
        r.gamma_pp = range_of(t, k, "gamma_pp");
        r.source = t.has_column("source") ? t.text(k, "source") : "";
        rows.push_back(r);
    }
    return rows;
}

io::CsvRows species_csv(const std::vector<SpeciesRow>& rows, const std::string& comment) {
    io::CsvRows out;
    out.comment = comment;
    out.columns = {"material", "radius_mm", "kappa_pp_self_min", "kappa_pp_self_avg", "kappa_pp_self_max", "kappa_pw_min",
                   "kappa_pw_avg", "kappa_pw_max", "gamma_pw_min", "gamma_pw_avg", "gamma_pw_max", "q0_avg_C"};
    bool notes = false;
    for (const SpeciesRow& r : rows) notes = notes || !r.note.empty();
    if (notes) out.columns.push_back("note");
    for (const SpeciesRow& r : rows) {
        std::vector<std::string> row{r.material, mm(r.radius_m)};
        add_range(row, r.kappa_pp_self);
        add_range(row, r.kappa_pw);
        add_range(row, r.gamma_pw);
        row.push_back(num(r.q0_avg_C));
        if (notes) row.push_back(r.note);
        out.rows.push_back(row);
    }
    return out;
}

io::CsvRows pair_csv(const std::vector<PairRow>& rows, const std::string& comment) {
    io::CsvRows out;
    out.comment = comment;
    out.columns = {"material_a", "radius_a_mm", "material_b", "radius_b_mm", "kappa_pp_min", "kappa_pp_avg",
                   "kappa_pp_max", "gamma_pp_min", "gamma_pp_avg", "gamma_pp_max", "source"};
    for (const PairRow& r : rows) {
        std::vector<std::string> row{r.material_a, mm(r.radius_a_m), r.material_b, mm(r.radius_b_m)};
        add_range(row, r.kappa_pp);
        add_range(row, r.gamma_pp);
        row.push_back(r.source);
        out.rows.push_back(row);
    }
    return out;
}

}  // namespace tribo::study
