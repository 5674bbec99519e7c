// The cross-check's rows as a table and as CSV, and read back (study/campaigns/crosscheck.h).
#include "input/csv_table.h"
#include "study/campaigns/crosscheck.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tribo::study {

bool Difference::agree() const { return std::abs(value) <= half; }

Difference difference(const SeriesMean& a, const SeriesMean& b) { return {b.mean - a.mean, std::hypot(a.half, b.half)}; }

bool CrosscheckRow::comparable() const { return tribo.mean != 0.0 || liggghts.mean != 0.0 || tribo_mesh.mean != 0.0; }

CrosscheckCounts count(const std::vector<CrosscheckRow>& rows, double target_fraction, bool baffle) {
    CrosscheckCounts c;
    c.min_seeds = 1 << 30;
    for (const CrosscheckRow& r : rows) {
        if (r.baffle != baffle || !r.comparable()) continue;
        ++c.quantities;
        c.agree += r.engines().agree();
        c.agree_same_surface += r.same_surface().agree();
        bool narrow = true;
        for (const SeriesMean* m : {&r.tribo, &r.liggghts, &r.tribo_mesh}) {
            narrow = narrow && m->half <= target_fraction * std::abs(m->mean);
            c.min_seeds = std::min(c.min_seeds, m->n);
        }
        c.narrow += narrow;
    }
    if (c.quantities == 0) c.min_seeds = 0;
    return c;
}

std::string counts_line(const CrosscheckCounts& n, bool baffle, double mesh_step_deg, double target_fraction) {
    if (baffle)
        return fmt::format("With the baffle: LIGGGHTS against ours on the exact helicoid, {} of {} quantities agree within "
                           "their combined 95% CI; against ours on the same {}-degree mesh, {} of {}; {} of {} have every "
                           "CI half-width under {:.0f}% of the mean; at least {} seeds per case and series.",
                           n.agree, n.quantities, mesh_step_deg, n.agree_same_surface, n.quantities, n.narrow, n.quantities,
                           100.0 * target_fraction, n.min_seeds);
    return fmt::format("The bare tube (no mesh anywhere): {} of {} quantities agree; {} of {} have every CI half-width under "
                       "{:.0f}% of the mean; at least {} seeds per case and series (no particle-particle contacts there: "
                       "those rows are not counted).",
                       n.agree, n.quantities, n.narrow, n.quantities, 100.0 * target_fraction, n.min_seeds);
}

namespace {

std::string series(const SeriesMean& m) { return fmt::format("{:.4g} +- {:.2g} ({})", m.mean, m.half, m.n); }

// The difference, its combined half-width and the difference relative to the reference a.
std::string diff(const Difference& d, const SeriesMean& a) {
    if (a.mean == 0.0) return fmt::format("{:+.3g} +- {:.2g}", d.value, d.half);  // none at all (PP in the bare tube)
    return fmt::format("{:+.3g} +- {:.2g} ({:+.2g}% +- {:.2g}%)", d.value, d.half, 100.0 * d.value / std::abs(a.mean),
                       100.0 * d.half / std::abs(a.mean));
}

const char* yes_no(const Difference& d) { return d.agree() ? "yes" : "NO"; }

}  // namespace

io::TextTable crosscheck_table(const std::vector<CrosscheckRow>& rows) {
    io::TextTable t;
    t.header = {"case", "quantity", "tribo (helicoid)", "tribo (mesh)", "LIGGGHTS (mesh)", "LIGGGHTS - tribo", "agree",
                "LIGGGHTS - tribo (mesh)", "agree", "mesh effect: tribo (mesh) - tribo"};
    for (const CrosscheckRow& r : rows)
        t.rows.push_back({r.case_name, r.quantity + " [" + r.unit + "]", series(r.tribo), series(r.tribo_mesh),
                          series(r.liggghts), diff(r.engines(), r.tribo), yes_no(r.engines()),
                          diff(r.same_surface(), r.tribo_mesh), yes_no(r.same_surface()), diff(r.mesh_effect(), r.tribo)});
    return t;
}

namespace {
constexpr const char* series_prefix[3] = {"tribo", "liggghts", "tribo_mesh"};
SeriesMean CrosscheckRow::*const series_member[3] = {&CrosscheckRow::tribo, &CrosscheckRow::liggghts,
                                                      &CrosscheckRow::tribo_mesh};
}  // namespace

std::string crosscheck_csv(const std::vector<CrosscheckRow>& rows) {
    io::CsvRows csv;
    csv.comment = "tribo crosscheck: our engine on the exact helicoid (tribo), LIGGGHTS 3.8 on its baffle mesh (liggghts) and "
                  "our engine on the same mesh (tribo_mesh), the same cases over seeds; means with 95% CI half-widths over "
                  "seeds (Student t); differences with combined half-widths sqrt(h_a^2 + h_b^2); no near field";
    csv.columns = {"case", "baffle", "quantity", "unit"};
    for (const char* p : series_prefix)
        for (const char* col : {"_mean", "_ci95", "_seeds"}) csv.columns.push_back(std::string(p) + col);
    csv.columns.insert(csv.columns.end(), {"difference", "combined_ci95", "agree", "difference_same_surface",
                                           "combined_ci95_same_surface", "agree_same_surface", "mesh_effect", "mesh_effect_ci95"});
    for (const CrosscheckRow& r : rows) {
        std::vector<std::string> row{r.case_name, r.baffle ? "1" : "0", r.quantity, r.unit};
        for (auto member : series_member) {
            const SeriesMean& m = r.*member;
            row.insert(row.end(), {fmt::format("{:.9e}", m.mean), fmt::format("{:.9e}", m.half), std::to_string(m.n)});
        }
        for (const Difference& d : {r.engines(), r.same_surface()})
            row.insert(row.end(), {fmt::format("{:.9e}", d.value), fmt::format("{:.9e}", d.half), d.agree() ? "1" : "0"});
        row.insert(row.end(), {fmt::format("{:.9e}", r.mesh_effect().value), fmt::format("{:.9e}", r.mesh_effect().half)});
        csv.rows.push_back(row);
    }
    return csv.str();
}

std::vector<CrosscheckRow> read_crosscheck_csv(const std::string& path) {
    const input::CsvTable t = input::CsvTable::load(path);
    std::vector<CrosscheckRow> rows;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        CrosscheckRow r;
        r.case_name = t.text(k, "case");
        r.baffle = t.count(k, "baffle") != 0;
        r.quantity = t.text(k, "quantity");
        r.unit = t.text(k, "unit");
        for (int e = 0; e < 3; ++e) {
            SeriesMean& m = r.*series_member[e];
            const std::string p = series_prefix[e];
            m.mean = t.number(k, p + "_mean");
            m.half = t.number(k, p + "_ci95", input::range::non_negative);
            m.n = static_cast<int>(t.count(k, p + "_seeds"));
        }
        rows.push_back(r);  // differences and agreement recomputed from the numbers, never read from the flags
    }
    return rows;
}

}  // namespace tribo::study
