#include "study/calibration/charging_table_rows.h"

#include <fmt/format.h>

namespace tribo::study {

namespace {
ParameterRange range_of(const input::CsvTable& t, std::size_t k, const std::string& prefix) {
    return {t.number(k, prefix + "_min"), t.number(k, prefix + "_avg"), t.number(k, prefix + "_max")};
}
// Numbers in the shortest text that reads back exactly; radii in mm as 0.794, not 0.7940000000000001.
const io::Format shortest{}, mm = io::spec_format("{:.9g}");

// min, avg and max of a range: CSV columns PREFIX_min/avg/max; in text the three or only the avg.
void range_columns(io::Table& t, const std::string& prefix, const std::string& header, const io::Format& text,
                   bool all_in_text) {
    for (const char* end : {"min", "avg", "max"}) {
        io::Column c(prefix + "_" + end, all_in_text && std::string(end) != "min" ? end : header, shortest, text);
        if (!all_in_text && std::string(end) != "avg") c.csv_only();
        t.columns.push_back(c);
    }
}
void add_range(std::vector<io::Cell>& row, const ParameterRange& r) { row.insert(row.end(), {r.min, r.avg, r.max}); }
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

std::string species_name(const std::string& material, double radius_m) {
    return fmt::format("{} {:g} mm", material, radius_m * 1e3);
}

io::Table species_table(const std::vector<SpeciesRow>& rows, const std::string& comment) {
    io::Table t;
    t.comment = comment;
    t.columns = {io::Column("material", "material"), io::Column("radius_mm", "r [mm]", mm, io::fixed_format(3))};
    range_columns(t, "kappa_pp_self", "kappa_pp_self min", io::fixed_format(3), true);
    range_columns(t, "kappa_pw", "kappa_pw min", io::fixed_format(3), true);
    range_columns(t, "gamma_pw", "gamma_pw avg [V/m]", io::sci_format(3), false);
    t.columns.push_back(io::Column("q0_avg_C", "", shortest).csv_only());
    bool notes = false;
    for (const SpeciesRow& r : rows) notes = notes || !r.note.empty();
    if (notes) t.columns.push_back(io::Column("note", "").csv_only());
    for (const SpeciesRow& r : rows) {
        std::vector<io::Cell> row{r.material, r.radius_m * 1e3};
        add_range(row, r.kappa_pp_self);
        add_range(row, r.kappa_pw);
        add_range(row, r.gamma_pw);
        row.push_back(r.q0_avg_C);
        row.push_back(r.note);
        t.add(std::move(row));
    }
    return t;
}

io::Table pair_table(const std::vector<PairRow>& rows, const std::string& comment) {
    io::Table t;
    t.comment = comment;
    t.columns = {io::Column("", "pair").text_only(), io::Column("material_a", "").csv_only(),
                 io::Column("radius_a_mm", "", mm).csv_only(), io::Column("material_b", "").csv_only(),
                 io::Column("radius_b_mm", "", mm).csv_only()};
    range_columns(t, "kappa_pp", "kappa_pp min", io::fixed_format(3), true);
    range_columns(t, "gamma_pp", "gamma_pp [V/m]", io::sci_format(3), false);
    t.columns.push_back(io::Column("source", "source"));
    for (const PairRow& r : rows) {
        std::vector<io::Cell> row{species_name(r.material_a, r.radius_a_m) + " / " + species_name(r.material_b, r.radius_b_m),
                                  r.material_a, r.radius_a_m * 1e3, r.material_b, r.radius_b_m * 1e3};
        add_range(row, r.kappa_pp);
        add_range(row, r.gamma_pp);
        row.push_back(r.source);
        t.add(std::move(row));
    }
    return t;
}

io::CsvRows species_csv(const std::vector<SpeciesRow>& rows, const std::string& comment) {
    return species_table(rows, comment).csv_rows();
}

io::CsvRows pair_csv(const std::vector<PairRow>& rows, const std::string& comment) {
    return pair_table(rows, comment).csv_rows();
}

}  // namespace tribo::study
