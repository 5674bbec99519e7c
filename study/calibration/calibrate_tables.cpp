#include "study/calibration/calibrate_tables.h"

#include "input/csv_formats.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

using charging::SaturationFit;

namespace {
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
const Format e = spec_format("{:.6e}"), f6 = spec_format("{:.6f}");
}  // namespace

Calibration calibrate_paper(const std::string& dir) {
    Calibration cal;
    const input::CsvTable t1 = input::load_saturation_charges(dir + "/saturation_charge.csv");
    cal.fits = charging::fit_saturation_table(t1);

    Table fits;
    fits.title = "Eq. 15 fitted to Table 1: sigma_sat(r) = a + b / r through the 3.18 and 4.76 mm measurements";
    fits.columns = {Column("cup", "cup"),
                    Column("particle", "particle"),
                    Column("a_C_m2", "a [C/m2]", e, sci_format(3)),
                    Column("b_C_m", "b [C/m]", e, sci_format(3)),
                    Column("sigma_0794_C_m2", "sigma(0.794) [C/m2]", e, sci_format(3)),
                    Column("sigma_159_C_m2", "sigma(1.59)", e, sci_format(3)),
                    Column("sigma_198_C_m2", "sigma(1.98)", e, sci_format(3))};
    for (const SaturationFit& f : cal.fits)
        fits.add({f.cup, f.particle, f.a_C_m2, f.b_C_m, f.sigma_at(0.794e-3), f.sigma_at(1.59e-3), f.sigma_at(1.98e-3)});
    cal.tables.push_back(fits);

    // Table 2: same-material and aluminium rows must follow from Table 1 (within 2.5%: the
    // paper's rounding of Tables 1 and 2 to three digits); cross-material rows are reported.
    const input::CsvTable t2 = input::load_sigma_sat_theory(dir + "/sigma_sat_theory.csv");
    Table tab2;
    tab2.title = "Table 2 from Table 1 by Eq. 15 (the paper's group = cup, row = particle)";
    tab2.columns = {Column("cup", "cup"),
                    Column("particle", "particle"),
                    Column("radius_mm", "r [mm]", Format{}, fixed_format(3)),
                    Column("sigma_eq15_C_m2", "Eq. 15 [C/m2]", e, sci_format(3)),
                    Column("sigma_table2_C_m2", "Table 2 [C/m2]", e, sci_format(3)),
                    Column("rel_diff", "rel. diff.", f6, fixed_format(4)),
                    Column("checked", "verdict")};
    int cross_not = 0, cross = 0;
    for (std::size_t k = 0; k < t2.rows(); ++k) {
        const std::string cup = t2.text(k, "group"), particle = t2.text(k, "row");
        const double r = t2.number(k, "radius_mm") * 1e-3, printed = t2.number(k, "sigma_sat_C_per_m2");
        const bool checked = t2.text(k, "same_or_wall") == "yes";
        const double sigma = charging::find_fit(cal.fits, cup, particle).sigma_at(r);
        const double d = rel(sigma, printed);
        std::string verdict;
        if (checked) {
            cal.checks.push_back({fmt::format("Table 2 {}/{} {:g} mm", cup, particle, r * 1e3), sigma, printed, d, 0.025});
            verdict = d <= 0.025 ? "reproduced" : "NOT reproduced";
        } else {
            ++cross;
            if (d > 0.025) ++cross_not;
            verdict = d <= 0.025 ? "follows" : fmt::format("does not follow (x{:.2f})", printed / sigma);
        }
        tab2.add({cup, particle, r * 1e3, sigma, printed, d, differ(verdict, checked ? "yes" : "no")});
    }
    tab2.notes.push_back(fmt::format("{} of the {} cross-material rows of Table 2 do not follow from Table 1 by Eq. 15; "
                                     "tribo does not force them (the simulations use Tables 4-6 as given).",
                                     cross_not, cross));
    cal.tables.push_back(tab2);

    // Gamma_PW of Table 3 by Eq. 13 with the aluminium-cup fit (3%: rounding propagated).
    const input::CsvTable t3 = input::load_species_parameters(dir + "/species_params.csv");
    Table g3;
    g3.title = "Gamma_PW of Table 3 by Eq. 13 (sigma_sat on aluminium / eps0)";
    g3.columns = {Column("particle", "particle"),
                  Column("radius_mm", "r [mm]", Format{}, fixed_format(3)),
                  Column("gamma_pw_eq13_V_m", "Eq. 13 [V/m]", e, sci_format(3)),
                  Column("gamma_pw_table3_V_m", "Table 3 avg [V/m]", e, sci_format(3)),
                  Column("rel_diff", "rel. diff.", f6, fixed_format(4))};
    for (std::size_t k = 0; k < t3.rows(); ++k) {
        const std::string m = t3.text(k, "material");
        const double r = t3.number(k, "radius_mm") * 1e-3, printed = t3.number(k, "gamma_pw_avg");
        const double g = charging::gamma_wall(charging::find_fit(cal.fits, "Aluminium", m), r);
        cal.checks.push_back({fmt::format("Table 3 Gamma_PW {} {:g} mm", m, r * 1e3), g, printed, rel(g, printed), 0.03});
        g3.add({m, r * 1e3, g, printed, rel(g, printed)});
    }
    cal.tables.push_back(g3);

    // Gamma_PP of Tables 4-6 by Eq. 14: sigma_i charged against j's material, sigma_j against i's.
    const input::CsvTable t4 = input::load_pair_parameters(dir + "/pair_params.csv");
    Table g4;
    g4.title = "Gamma_PP of Tables 4-6 by Eq. 14 (sigma_i on material j minus sigma_j on material i, over eps0)";
    g4.columns = {Column("", "pair").text_only(),
                  Column("material_a", "").csv_only(),
                  Column("radius_a_mm", "").csv_only(),
                  Column("material_b", "").csv_only(),
                  Column("radius_b_mm", "").csv_only(),
                  Column("source", "source"),
                  Column("gamma_pp_eq14_V_m", "Eq. 14 [V/m]", e, sci_format(3)),
                  Column("gamma_pp_paper_V_m", "paper avg [V/m]", e, sci_format(3)),
                  Column("rel_diff", "rel. diff.", f6, fixed_format(4)),
                  Column("", "verdict").text_only()};
    for (std::size_t k = 0; k < t4.rows(); ++k) {
        const std::string a = t4.text(k, "material_a"), b = t4.text(k, "material_b"), src = t4.text(k, "source");
        const double ra = t4.number(k, "radius_a_mm") * 1e-3, rb = t4.number(k, "radius_b_mm") * 1e-3;
        const double printed = t4.number(k, "gamma_pp_avg");
        const double g = charging::gamma_pair(charging::find_fit(cal.fits, b, a).sigma_at(ra),
                                              charging::find_fit(cal.fits, a, b).sigma_at(rb));
        const double d = rel(g, printed);
        const bool same = a == b;
        // Same material, two sizes (Table 4): 5% (the rounding of Tables 1-2 propagates to ~3%).
        if (same) cal.checks.push_back({fmt::format("{} Gamma_PP {} {:g}/{:g} mm", src, a, ra * 1e3, rb * 1e3), g, printed, d, 0.05});
        const std::string verdict = same ? (d <= 0.05 ? "reproduced" : "NOT reproduced")
                                         : (d <= 0.05 ? "follows" : fmt::format("does not follow (x{:.2f})", printed / g));
        g4.add({fmt::format("{} {:g} / {} {:g}", a, ra * 1e3, b, rb * 1e3), a, ra * 1e3, b, rb * 1e3, src, g, printed, d,
                verdict});
    }
    g4.notes.push_back("Cross-material Gamma_PP (Tables 5-6) are computed from the particle-on-cup measurements of "
                       "Table 1; where they do not follow, the simulations use the paper's values as given.");
    cal.tables.push_back(g4);
    return cal;
}

Table calibrate_user(const std::string& csv, const std::vector<double>& radii, const std::string& wall_cup) {
    const auto fits = charging::fit_saturation_table(input::load_saturation_charges(csv, "--saturation"));
    Table t;
    t.title = "Eq. 15 fitted to " + csv + (wall_cup.empty() ? "" : "; Gamma_PW by Eq. 13 for the " + wall_cup + " cup");
    t.columns = {Column("cup", "cup"),
                 Column("particle", "particle"),
                 Column("radius_mm", "r [mm]", Format{}, fixed_format(3)),
                 Column("sigma_sat_C_m2", "sigma_sat [C/m2]", e, sci_format(4)),
                 Column("q_sat_C", "q_sat [C]", e, sci_format(4)),
                 Column("gamma_pw_V_m", "Gamma_PW [V/m]", e, sci_format(4))};
    for (const auto& f : fits)
        for (double r : radii) {
            const double s = f.sigma_at(r);
            const bool wall = f.cup == wall_cup;
            t.add({f.cup, f.particle, r * 1e3, s, s * 4 * M_PI * r * r,
                   wall ? Cell(charging::gamma_wall(f, r)) : differ("-", Cell())});
        }
    return t;
}

}  // namespace tribo::study
