#include "study/report/paper_unpublished.h"

#include "input/csv_table.h"
#include "input/material_library.h"
#include "input/unpublished.h"
#include "study/calibration/area_consistent_kappa_tables.h"
#include "study/core/agreement.h"
#include "study/core/paper_agreement.h"
#include "study/report/dem_comparison.h"
#include "study/report/paper_alternatives.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

namespace tribo::study {

using namespace tribo::io;  // tables, result folders

namespace fs = std::filesystem;

namespace {

std::string short_text(const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 3) + "..."; }

Table declared_table(const model::DeclaredInputs& decl) {
    Table t;
    t.title = "The declared unpublished inputs (cases/unpublished.toml): default, plausible range and sources";
    t.columns = {Column("input", "input"),
                 Column("target", "target"),
                 Column("unit", "unit"),
                 Column("default", "default"),
                 Column("", "range").text_only(),
                 Column("low", "").csv_only(),
                 Column("high", "").csv_only(),
                 Column("scale", "scale"),
                 Column("default_source", "").csv_only(),
                 Column("range_source", "range source")};
    for (const auto& d : decl.inputs) {
        const std::string def = d.default_value ? input::input_value_text(d, *d.default_value) : "where it lives (" + short_text(d.default_source, 40) + ")";
        const std::string range = d.categorical() ? [&] {
            std::string c;
            for (const auto& x : d.choices) c += (c.empty() ? "" : " | ") + x;
            return c;
        }() : fmt::format("{:.4g} .. {:.4g}", d.low, d.high);
        t.add({d.name, d.target, d.unit, differ(def, d.default_value ? Cell(*d.default_value) : Cell()), range,
               d.categorical() ? Cell() : Cell(d.low), d.categorical() ? Cell() : Cell(d.high),
               d.categorical() ? "reading" : (d.log_scale ? "log" : "linear"), d.default_source,
               differ(short_text(d.range_source, 90), d.range_source)});
    }
    return t;
}

// The fitted wall-area ratio of RESULTS/calibrated (1 without calibrated results) and its
// fitted factors per material (charging.wall_area_factor.<M>).
struct WallAreaInputs {
    double ratio = 1.0;
    std::map<std::string, double> factor;
};
WallAreaInputs fitted_wall_area(const std::string& calibrated, const model::DeclaredInputs& decl) {
    WallAreaInputs w;
    const std::string f = calibrated + "/calibrated_inputs.toml";
    if (!fs::exists(f)) return w;
    const input::InputOverlay o = input::load_input_overlay(f, decl);
    for (const auto& [name, v] : o.values) {
        const model::DeclaredInput* d = input::find_input(decl, name);
        const std::string prefix = "charging.wall_area_factor.";
        if (d->target == "charging.wall_area_ratio") w.ratio = v;
        if (d->target.rfind(prefix, 0) == 0) w.factor[d->target.substr(prefix.size())] = v;
    }
    return w;
}

// chi^2 of the DEM at a fit's values (residuals.csv: dem_check against paper, by the fit's sigma).
double dem_chi2(const fs::path& residuals) {
    if (!fs::exists(residuals)) return 0.0;
    const input::CsvTable r = input::CsvTable::load(residuals.string());
    double chi2 = 0.0;
    for (std::size_t k = 0; k < r.rows(); ++k) {
        const double d = (r.number(k, "dem_check") - r.number(k, "paper")) / r.number(k, "sigma");
        chi2 += d * d;
    }
    return chi2;
}

std::string range_text(const std::array<double, 3>& r) {
    return fmt::format("{:.2f} : {:.2f}", std::min(r[0], r[2]) * 1e9, std::max(r[0], r[2]) * 1e9);
}

// The section's opening and 6.1: the declared inputs, also written as unpublished_inputs.csv.
std::string declared_inputs_part(const model::DeclaredInputs& decl, const StagedDirectory& dir) {
    std::string s = "## 6. What the paper does not publish\n\n"
                    "Every input the paper leaves out is declared once, with a default, a plausible range and the source of "
                    "both. The literature column below runs with the defaults. The calibrated column runs with the values "
                    "`tribo fit` found against the paper's own simulation outputs (`cases/paper/simulation_calibration.csv`, "
                    "four mixtures) only; the experiments were never used to choose or fit anything.\n\n";
    const Table declared = declared_table(decl);
    s += "### 6.1 The declared inputs\n\n" + markdown(declared);
    CsvRows dc = declared.csv_rows();
    dc.comment = declared.title;
    dir.write("unpublished_inputs.csv", dc.str());
    return s;
}

// 6.2 kappa_c consistent with our own contact areas (Eqs. 16-19 with this code's dA).
std::string area_consistent_part(const Context& ctx, const model::DeclaredInputs& decl, const std::string& calibrated) {
    const WallAreaInputs wall = fitted_wall_area(calibrated, decl);
    const double ratio = wall.ratio;
    const auto lib = input::MaterialLibrary::load(ctx.materials_path());
    const AreaConsistentTables act = area_consistent_tables(lib, ctx.paper_data("species_params.csv"), ctx.paper_data("pair_params.csv"),
                                                            ratio, verify::ApparatusSettings{}, wall.factor);
    std::string factors;
    for (const auto& [m, f] : wall.factor) factors += fmt::format(", times {:.4g} for {}", f, m);
    std::string s;
    s += fmt::format("### 6.2 kappa_c consistent with our contact areas\n\nTable 3's kappa_c was fitted through the paper's own "
                     "contact areas (kappa_c proportional to 1/dA, Eqs. 16-19). Particle-particle: rescaled by the paper's area "
                     "(Eq. 19) over ours (the apparatus collision, CVODE); particle-wall: by the declared wall_area_ratio, here "
                     "{:.4g}{} ({}). The calibrated DEM runs use the paper's particle-particle kappa_c with the fitted "
                     "wall values. The declared reading pp_kappa = area_consistent applies the particle-particle rescaling in "
                     "the DEM: particle-particle transfers conserve the bulk charge, so it moves the per-species charges and "
                     "hardly the bulk (the alternatives of 6.4).\n\n",
                     ratio, factors, ratio == 1.0 ? "its default: no calibrated results" : "the calibrated values");
    for (const Table& t : act.tables) s += markdown(t);
    return s;
}

// 6.3 Screening: the shipped RESULTS/sensitivity texts, its figures copied into figures/.
std::string screening_part(const std::string& results, const StagedDirectory& dir) {
    const fs::path sens = fs::path(results) / "sensitivity";
    std::string s = "### 6.3 Screening of every declared input (tribo sensitivity)\n\n";
    if (fs::is_directory(sens)) {
        for (const char* txt : {"sensitivity.txt", "ranking.txt", "summary.txt"})
            if (fs::exists(sens / txt)) s += "```\n" + read_whole_file((sens / txt).string()) + "```\n\n";
        fs::create_directories(dir.file("figures"));
        for (const auto& f : fs::directory_iterator(sens))
            if (f.path().extension() == ".png") {
                // The figure with its siblings (vector copy, gnuplot script and data), as every figure of the report.
                const std::string stem = "sensitivity-" + f.path().stem().string();
                for (const char* ext : {".png", ".svg", ".gp", ".csv"}) {
                    const fs::path from = fs::path(f.path()).replace_extension(ext);
                    if (fs::exists(from))
                        fs::copy_file(from, dir.file("figures/" + stem + ext), fs::copy_options::overwrite_existing);
                }
                s += fmt::format("![{}](figures/{}.png)\n\n", f.path().stem().string(), stem);
            }
    } else {
        s += "Not shipped: `tribo sensitivity --out " + sens.string() + "` makes it.\n\n";
    }
    return s;
}

// 6.4 The fit (RESULTS/fit), its misfit-scaled twin (RESULTS/fit-scaled) and the second
// calibration under a hold-up feed (RESULTS/fit-holdup), with the counts of their target checks.
std::string fit_part(const std::string& results, const StagedDirectory& dir, UnpublishedCounts& counts) {
    const fs::path fit = fs::path(results) / "fit";
    std::string s = "### 6.4 Calibration against the paper's own simulation (tribo fit)\n\n";
    if (fs::exists(fit / "fit.txt")) {
        s += "```\n" + read_whole_file((fit / "fit.txt").string()) + "```\n\n";
        dir.write("fit.csv", read_whole_file((fit / "fit.csv").string()));
        dir.write("fit_residuals.csv", read_whole_file((fit / "residuals.csv").string()));
        if (fs::exists(fit / "targets_check.csv")) {
            const input::CsvTable c = input::CsvTable::load((fit / "targets_check.csv").string());
            counts.fit = true;
            for (std::size_t k = 0; k < c.rows(); ++k) {
                ++counts.fit_rows;
                counts.fit_pp_inside += c.text(k, "pp_inside_ci") == "1";
                counts.fit_ends_within += c.text(k, "ends_within_25pct") == "1";
            }
        }
        counts.fit_chi2 = dem_chi2(fit / "residuals.csv");
    } else {
        s += "Not shipped: `tribo fit --inputs ... --out " + fit.string() + "` makes it.\n\n";
    }
    const fs::path scaled_fit = fs::path(results) / "fit-scaled";
    if (fs::exists(scaled_fit / "fit.txt"))
        s += "The same fit with its CIs scaled by the misfit (`--scale-covariance`, made after the comparison below had been "
             "seen, so its interval is reported beside the committed one, not in its place):\n\n```\n" +
             read_whole_file((scaled_fit / "fit.txt").string()) + "```\n\n";
    const fs::path holdup_fit = fs::path(results) / "fit-holdup";
    if (fs::exists(holdup_fit / "fit.txt") && fs::exists(holdup_fit / "targets_check.csv")) {
        s += "A second calibration, the samples fed to keep a hold-up (`tribo fit --fixed cases/fits/holdup-fixed.toml`, its "
             "count fitted in place of the feed rate; CIs scaled by the misfit from the start):\n\n```\n" +
             read_whole_file((holdup_fit / "fit.txt").string()) + "```\n\n";
        const input::CsvTable c = input::CsvTable::load((holdup_fit / "targets_check.csv").string());
        counts.fit_holdup = true;
        for (std::size_t k = 0; k < c.rows(); ++k) {
            counts.fit_holdup_pp_inside += c.text(k, "pp_inside_ci") == "1";
            counts.fit_holdup_ends_within += c.text(k, "ends_within_25pct") == "1";
        }
        counts.fit_holdup_chi2 = dem_chi2(holdup_fit / "residuals.csv");
    }
    return s;
}

// The end of 6.4: the alternatives tried against the same targets (RESULTS/alternatives), if shipped.
std::string alternatives_part(const std::string& results, const StagedDirectory& dir) {
    std::string s;
    const std::vector<AlternativeCheck> alternatives = alternative_checks(results + "/alternatives");
    if (!alternatives.empty()) {
        const Table at = alternatives_table(alternatives);
        s += "Alternatives tried against the same targets, each one change from the calibrated values (`tribo fit --check "
             "cases/alternatives/NAME.toml`; every row in `alternatives/NAME/check.txt`):\n\n" + markdown(at);
        CsvRows ac = at.csv_rows();
        ac.comment = at.title;
        dir.write("alternatives.csv", ac.str());
    }
    return s;
}

using HonestRanges = std::map<std::string, std::array<double, 2>>;

// The honest ranges of a comparison_honest.csv, by sample (with baffle).
HonestRanges honest_ranges(const std::string& file) {
    HonestRanges out;
    const input::CsvTable h = input::CsvTable::load(file);
    for (std::size_t k = 0; k < h.rows(); ++k)
        if (h.text(k, "condition") == "baffle") out[h.text(k, "sample")] = {h.number(k, "honest_low_C"), h.number(k, "honest_high_C")};
    return out;
}

// A column beside the three: a range per sample and a count of averages inside it.
struct ExtraColumn {
    std::string header, csv_prefix;
    HonestRanges range;
    int* inside;
};

// The columns beside the three that the shipped results allow, in table order.
std::vector<ExtraColumn> extra_columns(const std::string& results, UnpublishedCounts& counts) {
    // The same interval with the CIs scaled by the fit's misfit: made after this comparison had been
    // seen, so it is shown beside the committed column, never in its place.
    const std::string scaled_file = results + "/fit-scaled/honest/comparison_honest.csv";
    counts.honest_scaled = fs::exists(scaled_file);
    std::vector<ExtraColumn> extra;
    if (counts.honest_scaled)
        extra.push_back({"+ misfit-scaled uncertainty (post hoc)", "scaled", honest_ranges(scaled_file), &counts.honest_scaled_inside});
    // The second calibration (hold-up feed), its narrow range and its honest one.
    const std::string holdup = results + "/calibrated-holdup/samples";
    counts.holdup = fs::exists(holdup + "/comparison.csv") && fs::exists(holdup + "/comparison_honest.csv");
    if (counts.holdup) {
        std::map<std::string, std::array<double, 2>> narrow;
        for (const auto& [id, r] : dem_comparison(holdup).baffle_range) narrow[id] = {std::min(r[0], r[2]), std::max(r[0], r[2])};
        extra.push_back({"calibrated, hold-up feed", "holdup", narrow, &counts.holdup_inside});
        extra.push_back({"+ uncertainty", "holdup_honest", honest_ranges(holdup + "/comparison_honest.csv"), &counts.holdup_honest_inside});
    }
    return extra;
}

// 6.5 The experiments (with baffle) against the DEM with literature inputs, calibrated inputs and
// calibrated inputs with their uncertainty, then the extra columns; counts what lies inside.
Table three_columns_table(const input::CsvTable& exp, const DemComparison& lit, const DemComparison& cal,
                          const HonestRanges& honest, const std::vector<ExtraColumn>& extra, UnpublishedCounts& counts) {
    Table t;
    t.title = "Bulk charge [nC]: the experiments against the DEM with literature inputs, calibrated inputs, and calibrated "
              "inputs with their uncertainty (ranges sorted low : high)";
    // Each range: its text "low : high" in nC, its ends in C in CSV, and whether the experiment lies inside.
    const Format e6 = spec_format("{:.6e}");
    auto range_columns = [&](const std::string& header, const std::string& prefix) {
        t.columns.insert(t.columns.end(), {Column("", header).text_only(), Column(prefix + "_low_C", "", e6).csv_only(),
                                           Column(prefix + "_high_C", "", e6).csv_only(), Column(prefix + "_inside", "inside")});
    };
    t.columns = {Column("sample", "sample"), Column("", "experiment +- 95% CI").text_only(),
                 Column("experiment_C", "", e6).csv_only(), Column("experiment_ci95_C", "", e6).csv_only()};
    range_columns("literature", "literature");
    range_columns("calibrated", "calibrated");
    range_columns("calibrated + uncertainty", "honest");
    for (const ExtraColumn& x : extra) range_columns(x.header, x.csv_prefix);
    for (std::size_t k = 0; k < exp.rows(); ++k) {
        if (exp.text(k, "condition") != "baffle") continue;
        const std::string id = exp.text(k, "case_id");
        const double e = exp.number(k, "bulk_charge_C"), ci = exp.number(k, "ci95_C");
        const auto l = lit.baffle_range.find(id);
        const auto c = cal.baffle_range.find(id);
        if (l == lit.baffle_range.end() || c == cal.baffle_range.end()) continue;
        const bool li = agreement(e, ci, l->second[0], l->second[2]).inside;
        const bool ci_in = agreement(e, ci, c->second[0], c->second[2]).inside;
        const auto h = honest.find(id);
        const bool hi = h != honest.end() && agreement(e, ci, h->second[0], h->second[1]).inside;
        ++counts.n;
        counts.literature_inside += li, counts.calibrated_inside += ci_in, counts.honest_inside += hi;
        // A range's cells: its text, its ends sorted low : high, inside (text "-" and empty CSV when missing).
        std::vector<Cell> row{id, fmt::format("{:.2f} +- {:.2f}", e * 1e9, ci * 1e9), e, ci};
        auto add_range = [&](const std::string& text, double lo, double hi, bool inside) {
            row.insert(row.end(), {text, lo, hi, yes_no(inside)});
        };
        add_range(range_text(l->second), std::min(l->second[0], l->second[2]), std::max(l->second[0], l->second[2]), li);
        add_range(range_text(c->second), std::min(c->second[0], c->second[2]), std::max(c->second[0], c->second[2]), ci_in);
        const Cell none = differ("-", Cell());
        auto add_measured = [&](const HonestRanges::const_iterator& it, bool found, bool inside) {
            if (found)
                add_range(fmt::format("{:.2f} : {:.2f}", it->second[0] * 1e9, it->second[1] * 1e9), it->second[0], it->second[1], inside);
            else
                row.insert(row.end(), {none, Cell(), Cell(), none});
        };
        add_measured(h, h != honest.end(), hi);
        for (const ExtraColumn& x : extra) {
            const auto sc = x.range.find(id);
            const bool si = sc != x.range.end() && agreement(e, ci, sc->second[0], sc->second[1]).inside;
            *x.inside += si;
            add_measured(sc, sc != x.range.end(), si);
        }
        t.add(std::move(row));
    }
    return t;
}

// The notes under the three columns: the counts, set beside the paper's own on both criteria.
void add_three_columns_notes(Table& t, const Context& ctx, const DemComparison& lit, const DemComparison& cal,
                             const UnpublishedCounts& counts) {
    const PaperAgreement paper = paper_agreement(ctx.cases_dir + "/paper");
    const AgreementCount lit_all = ours_on_all(paper, lit.baffle_range), cal_all = ours_on_all(paper, cal.baffle_range);
    t.notes.push_back(fmt::format("Experimental average inside the range: literature {} of {}, calibrated {} of {}, calibrated with "
                                  "uncertainty {} of {} (the paper's own model: {}). Experimental 95% CI intersecting the range, "
                                  "the criterion of the paper's \"12 of 15\": literature {} of {}, calibrated {} of {} (the "
                                  "paper's own model: {}). The uncertainty is each calibrated input at the ends of its 95% CI, "
                                  "one at a time (study/campaigns/ci_widened_range.h).",
                                  counts.literature_inside, counts.n, counts.calibrated_inside, counts.n, counts.honest_inside,
                                  counts.n, paper_count_text(paper, false), lit_all.intersects, lit_all.n, cal_all.intersects,
                                  cal_all.n, paper_count_text(paper, true)));
    if (counts.honest_scaled)
        t.notes.push_back(fmt::format("The last column widens each input's CI by the fit's misfit (tribo fit --scale-covariance: "
                                      "times sqrt(chi^2/dof), given in RESULTS/fit-scaled/fit.txt); it was made after the columns "
                                      "before it had been compared, so it is not a blind result: {} of {} inside.",
                                      counts.honest_scaled_inside, counts.n));
    if (counts.holdup)
        t.notes.push_back(fmt::format("The hold-up columns are the second calibration (RESULTS/fit-holdup: each sample fed to keep "
                                      "a hold-up, fitted with its CIs scaled by the misfit), committed before these two columns "
                                      "were computed: {} of {} inside, {} of {} with its uncertainty.",
                                      counts.holdup_inside, counts.n, counts.holdup_honest_inside, counts.n));
}

// 6.6 The bare tube (Table 8) and the pitch sweep with calibrated inputs.
std::string calibrated_bare_tube_part(const input::CsvTable& exp, const DemComparison& lit, const DemComparison& cal,
                                      const std::string& calibrated, UnpublishedCounts& counts) {
    Table nb;
    nb.title = "The bare tube (Table 8, neutralised PTFE) with calibrated inputs [nC]";
    for (const char* h : {"sample", "experiment +- 95% CI", "literature", "calibrated", "inside (calibrated)"})
        nb.columns.push_back(Column("", h).text_only());  // the report's text only
    for (std::size_t k = 0; k < exp.rows(); ++k) {
        if (exp.text(k, "condition") != "no-baffle") continue;
        const std::string id = exp.text(k, "case_id");
        const auto l = lit.no_baffle_range.find(id);
        const auto c = cal.no_baffle_range.find(id);
        if (c == cal.no_baffle_range.end()) continue;
        const double e = exp.number(k, "bulk_charge_C"), ci = exp.number(k, "ci95_C");
        const bool in = agreement(e, ci, c->second[0], c->second[2]).inside;
        ++counts.bare_tube_n, counts.bare_tube_inside_calibrated += in;
        nb.add({id, fmt::format("{:.2f} +- {:.2f}", e * 1e9, ci * 1e9), l != lit.no_baffle_range.end() ? range_text(l->second) : "-",
                range_text(c->second), in ? "yes" : "no"});
    }
    std::string s = "### 6.6 The bare tube and the pitch sweep with calibrated inputs\n\n" + markdown(nb);
    // The bare tube with the inlet's lateral spread over its declared range (study/campaigns/bare_tube.h).
    const std::string spread = calibrated + "/bare-tube/bare_tube.csv";
    if (fs::exists(spread)) {
        const input::CsvTable b = input::CsvTable::load(spread);
        for (std::size_t k = 0; k < b.rows(); ++k) {
            if (b.text(k, "role").rfind("report", 0) != 0 || b.text(k, "experiment_avg_inside_range").empty()) continue;
            ++counts.bare_tube_spread_n;
            counts.bare_tube_spread_inside += b.text(k, "experiment_avg_inside_range") == "1";
        }
        counts.bare_tube_spread = true;
        s += "The paper's inlet moves straight down, so no sphere meets the bare tube's wall and nothing charges (0 above). With the declared lateral spread of the "
             "inlet (`inlet_lateral_speed`, calibrated inputs otherwise; the middle of its range is the report value, chosen "
             "before any run):\n\n```\n" + read_whole_file(calibrated + "/bare-tube/bare_tube.txt") + "```\n\n";
    } else {
        s += "The bare tube with the inlet's lateral spread: not in `" + calibrated + "` (tribo dem-results --inputs makes it).\n\n";
    }
    if (fs::exists(calibrated + "/sweep/sweep.txt"))
        s += "The sweep's 3.18 mm spheres do not take the calibrated feed (fitted to the samples' 1.59 mm streams, it clogs "
             "these larger spheres): they are fed at the sweep's own declared feed, `cases/fits/sweep-feed.toml` (the "
             "calibrated stream's solids volume flow; its `case.toml` records it). Clogged or incomplete runs are counted, "
             "listed and never averaged.\n\n```\n" +
             read_whole_file(calibrated + "/sweep/sweep.txt") + "```\n\n";
    return s;
}

}  // namespace

std::string unpublished_section(const Context& ctx, const std::string& results, const StagedDirectory& dir,
                                UnpublishedCounts& counts) {
    const model::DeclaredInputs decl = input::load_declared_inputs(ctx.cases_dir + "/unpublished.toml");
    const std::string calibrated = results + "/calibrated";
    std::string s = declared_inputs_part(decl, dir);
    s += area_consistent_part(ctx, decl, calibrated);
    s += screening_part(results, dir);
    s += fit_part(results, dir, counts);
    s += alternatives_part(results, dir);

    // 6.5 The experiments in three columns.
    s += "### 6.5 The experiments in three columns\n\n";
    const DemComparison lit = dem_comparison(results + "/samples");
    const bool has_cal = fs::exists(calibrated + "/samples/comparison.csv");
    const bool has_honest = fs::exists(calibrated + "/samples/comparison_honest.csv");
    counts.calibrated = has_cal, counts.honest = has_honest;
    if (!has_cal) {
        s += "Calibrated results not shipped: `tribo dem-results --inputs FIT/calibrated_inputs.toml --out " + calibrated +
             "` makes them.\n\n";
        return s;
    }
    const DemComparison cal = dem_comparison(calibrated + "/samples");
    const HonestRanges honest = has_honest ? honest_ranges(calibrated + "/samples/comparison_honest.csv") : HonestRanges{};
    const std::vector<ExtraColumn> extra = extra_columns(results, counts);
    const input::CsvTable exp = input::CsvTable::load(ctx.paper_data("experiments.csv"));
    Table t = three_columns_table(exp, lit, cal, honest, extra, counts);
    add_three_columns_notes(t, ctx, lit, cal, counts);
    s += markdown(t);
    CsvRows tc = t.csv_rows();
    tc.comment = t.title + "; SI units";
    dir.write("experiments_three_columns.csv", tc.str());

    s += calibrated_bare_tube_part(exp, lit, cal, calibrated, counts);
    return s;
}

}  // namespace tribo::study
