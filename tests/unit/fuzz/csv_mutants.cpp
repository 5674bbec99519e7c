#include "csv_lines.h"
#include "mutators.h"

#include <cmath>

namespace tribo::fuzz {

namespace {

struct CellValue {
    const char* category;
    const char* text;
    double value;  // NaN also for text that is no decimal number at all (then always rejected)
    bool number;   // a decimal number (judged by the column's range) or not (always rejected)
};
// std::stod, behind a naive reader, takes "nan", "inf", "0x10" and " 5"; the tables hold decimal
// numbers only, so all but the leading blank (a common CSV habit) are nonsense there.
const CellValue kCells[] = {
    {"nan", "nan", std::nan(""), true},      {"inf", "inf", INFINITY, true},      {"inf", "-inf", -INFINITY, true},
    {"inf", "1e999", INFINITY, true},        {"huge", "1e300", 1e300, true},      {"negative", "-1.5", -1.5, true},
    {"zero", "0", 0.0, true},                {"hex_number", "0x10", 0, false},    {"garbage_cell", "abc", 0, false},
    {"garbage_cell", "1.2.3", 0, false},     {"garbage_cell", "1e", 0, false},    {"garbage_cell", "5abc", 0, false},
    {"empty_cell", "", 0, false},
};

}  // namespace

std::vector<Mutant> csv_mutants(InputFile f, const std::string& base, Rng& rng, std::size_t per_kind) {
    const CsvLines t = CsvLines::parse(base);
    std::vector<Mutant> out;
    std::vector<std::size_t> numeric, text;
    for (std::size_t c = 0; c < t.header.size(); ++c) (number_domain(f, t.header[c]) ? numeric : text).push_back(c);

    for (const CellValue& cv : kCells) {
        for (std::size_t k = 0; k < per_kind; ++k) {
            const std::size_t row = pick(rng, t.rows.size()), col = numeric[pick(rng, numeric.size())];
            const NumberDomain d = *number_domain(f, t.header[col]);
            const bool empty = std::string(cv.text).empty();
            const bool inside = empty ? d.empty_ok : cv.number && d.contains(cv.value);
            Mutant m = make(f, cv.category,
                            "line " + std::to_string(t.line_number(row)) + " column " + t.header[col] + " = '" + cv.text + "'",
                            inside ? Expect::either : Expect::reject, t.with_cell(row, col, cv.text));
            m.keys = {t.header[col]};
            m.values = {cv.text};
            out.push_back(m);
        }
    }
    // A name no row or species has.
    for (std::size_t col : text) {
        const std::string& name = t.header[col];
        if (name == "source") continue;  // free text
        const std::size_t row = pick(rng, t.rows.size());
        // A species or partner of the statistics must be one of the case; a material of a
        // parameter table only makes that row unused.
        const bool must = name == "species" || name == "partner";
        Mutant m = make(f, "unknown_name", "line " + std::to_string(t.line_number(row)) + " column " + name + " = 'Unobtainium'",
                        must ? Expect::reject : Expect::either, t.with_cell(row, col, "Unobtainium"));
        if (must) {
            m.keys = {name};
            m.values = {"Unobtainium"};
        }
        out.push_back(m);
    }
    // Every column the program reads is expected: without one the file is not of its format. May
    // go: the free-text source of pair_params.csv, and contact_stats.csv's dA quantiles, written
    // for the file's reader (the population balance takes dA from dA_distribution.csv).
    for (std::size_t k = 0; k < per_kind; ++k) {
        const std::size_t col = pick(rng, t.header.size());
        // Likewise particles.csv's contact counts, dA_pp_m2 and largest impact speed: records for
        // the user, checked where present, not read by the surrogate.
        const std::string& name = t.header[col];
        const bool optional = name == "source" || (f == InputFile::contact_stats && name.rfind("dA_", 0) == 0) ||
                              (f == InputFile::particles && (name.rfind("n_", 0) == 0 || name == "dA_pp_m2" ||
                                                            name == "max_impact_speed_m_s"));
        Mutant m = make(f, "missing_column", "without column " + t.header[col], optional ? Expect::either : Expect::reject,
                        t.without_column(col));
        if (!optional) m.keys = {t.header[col]};
        out.push_back(m);
    }
    {
        // Two columns of one name: which one is meant is not defined. The error may name the
        // doubled name or the one that is now missing.
        const std::size_t a = pick(rng, t.header.size()), b = (a + 1) % t.header.size();
        Mutant m = make(f, "duplicate_column", "column " + t.header[b] + " renamed " + t.header[a], Expect::reject,
                        t.with_header_cell(b, t.header[a]));
        m.keys = {t.header[a], t.header[b]};
        out.push_back(m);
    }
    // No data rows: no parameters for the case's species, no statistics to reduce.
    out.push_back(make(f, "header_only", "header and comments only", Expect::reject, t.header_only()));
    for (std::size_t k = 0; k < 2; ++k) {
        const std::size_t row = pick(rng, t.rows.size());
        Mutant m = make(f, "extra_cell", "line " + std::to_string(t.line_number(row)) + " with an extra cell", Expect::reject,
                        t.with_extra_cell(row, "1"));
        m.keys = {"line " + std::to_string(t.line_number(row))};
        out.push_back(m);
    }
    {
        // A row twice: two parameter sets for one species or pair, a bin or a particle given twice.
        const std::size_t row = pick(rng, t.rows.size());
        out.push_back(make(f, "duplicate_row", "line " + std::to_string(t.line_number(row)) + " twice", Expect::reject,
                           t.with_row_doubled(row)));
    }
    return out;
}

}  // namespace tribo::fuzz
