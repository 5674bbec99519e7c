#include "study/report/paper_design.h"

#include "input/csv_table.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace tribo::study {

namespace {

namespace fs = std::filesystem;

// An outcome's value for people: nC for a charge, uC/kg for a charge to mass (design_tables.h).
std::string people(const std::string& outcome, double v) {
    const auto ends = [&](const std::string& s) { return outcome.size() > s.size() && outcome.compare(outcome.size() - s.size(), s.size(), s) == 0; };
    if (!std::isfinite(v)) return "-";
    if (ends("_C_kg")) return fmt::format("{:.3g} uC/kg", v * 1e6);
    if (ends("_C")) return fmt::format("{:.3g} nC", v * 1e9);
    if (ends("_kg_h")) return fmt::format("{:.3g} kg/h", v);
    return fmt::format("{:.3g}", v);
}

std::string confirmation_text(const input::CsvTable& c) {
    std::string s;
    for (std::size_t k = 0; k < c.rows(); ++k) {
        const std::string d = c.text(k, "design"), obj = c.text(k, "objective");
        if (d == "paper") continue;
        const auto num = [&](const char* col) { return c.optional_number(k, col).value_or(std::nan("")); };
        s += fmt::format("- {} on `{}`: {} ({} runs, {} clogged{}) against the paper's design; difference {} "
                         "[{}, {}] (95% Welch interval, p = {:.3g}); the surface predicted {} +- {}, {} the confirmation's CI.\n",
                         d, obj, people(obj, num("mean")), c.text(k, "runs"), c.text(k, "clogged"),
                         num("rejected") != 0.0 ? ", rejected" : "", people(obj, num("difference_vs_paper")),
                         people(obj, num("difference_ci95_low")), people(obj, num("difference_ci95_high")), num("welch_p"),
                         people(obj, num("predicted")), people(obj, num("predicted_sd")),
                         num("predicted_inside_ci") != 0.0 ? "inside" : "outside");
    }
    for (std::size_t k = 0; k < c.rows(); ++k)
        if (c.text(k, "design") == "paper")
            s += fmt::format("- the paper's design on `{}`: {} +- {} ({} runs, {} clogged).\n", c.text(k, "objective"),
                             people(c.text(k, "objective"), c.number(k, "mean")),
                             people(c.text(k, "objective"), c.optional_number(k, "ci95_half_width").value_or(std::nan(""))),
                             c.text(k, "runs"), c.text(k, "clogged"));
    return s;
}

// The confirmed candidate's variables (design "chosen-K" is rank K of candidates.csv), in SI.
std::string chosen_text(const input::CsvTable& conf, const input::CsvTable& cand) {
    for (std::size_t k = 0; k < conf.rows(); ++k) {
        const std::string d = conf.text(k, "design");
        if (d.rfind("chosen-", 0) != 0 || conf.number(k, "rejected") != 0.0) continue;
        for (std::size_t r = 0; r < cand.rows(); ++r) {
            if (cand.text(r, "rank") != d.substr(7)) continue;
            std::string s = "The chosen design (" + d + ", SI units): ";
            for (const std::string& c : cand.columns())
                if (c != "rank" && c.rfind("predicted", 0) != 0) s += fmt::format("{} = {:.4g}; ", c, cand.number(r, c));
            return s + "\n\n";
        }
    }
    return "No proposed design was confirmed (each had a clogged or stopped replicate, or none was feasible).\n\n";
}

std::string surface_text(const input::CsvTable& t) {
    std::string s = "| outcome | points | replicates | LOO RMSE / replicate SE |\n|---|---:|---:|---:|\n";
    for (std::size_t k = 0; k < t.rows(); ++k)
        s += fmt::format("| {} | {} | {:.2f} | {:.2f} |\n", t.text(k, "outcome"), t.text(k, "points"), t.number(k, "replicates"),
                         t.optional_number(k, "loo_over_se").value_or(std::nan("")));
    return s;
}

}  // namespace

std::string design_section(const std::string& results) {
    const fs::path d = fs::path(results) / "design" / "paper-charger";
    std::string s = "## 8. Designing a charger (`tribo design`)\n\n";
    if (!fs::exists(d / "confirmation.csv"))
        return s + "No design study in " + d.string() + ": `tribo design cases/design/paper-charger.toml --out " + d.string() +
                   "` makes it.\n\n";
    s += "The shipped study `cases/design/paper-charger.toml` (its `design.toml` and `design.txt` in " + d.string() +
         "): a Sobol design of the charger's variables for the PTFE/PA66 mixture at the calibrated inputs, replicates at common "
         "seeds, a Kriging surface per outcome, the best design under the constraints (no clogging), then fresh replicates at "
         "it and at the paper's design (270 deg, 19 mm, 45 mm, one segment, the calibrated feed).\n\n";
    const input::CsvTable conf = input::CsvTable::load((d / "confirmation.csv").string());
    s += chosen_text(conf, input::CsvTable::load((d / "candidates.csv").string()));
    s += confirmation_text(conf) + "\n";
    for (std::size_t k = 0; k < conf.rows(); ++k)
        if (conf.text(k, "design") != "paper" && conf.number(k, "predicted_inside_ci") == 0.0) {
            s += "Where the surface's prediction lies outside the confirmation's CI, the confirmation runs decide: a design at the "
                 "edge of the ranges is where a surface extrapolates from the design's points, and a leave-one-out error well "
                 "above the replicate scatter (below) says it misses structure there.\n\n";
            break;
        }
    s += "The surfaces' leave-one-out error against the scatter of a point's replicate mean (near 1: the surface predicts a "
         "left-out point as well as its replicates measure it):\n\n" +
         surface_text(input::CsvTable::load((d / "surface.csv").string())) + "\n";
    return s;
}

}  // namespace tribo::study
