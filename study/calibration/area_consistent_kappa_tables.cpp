#include "study/calibration/area_consistent_kappa_tables.h"

#include "input/csv_formats.h"
#include "model/input_error.h"
#include "study/calibration/area_consistent_kappa.h"
#include "verify/kappa_fit.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::study {

using io::fixed;
using io::sci;

namespace {
std::string name(const std::string& m, double r) { return fmt::format("{} {:g}", m, r * 1e3); }
std::string trio(const ParameterRange& k) { return fixed(k.min, 3) + " / " + fixed(k.avg, 3) + " / " + fixed(k.max, 3); }

const AreaConsistentSpecies& find_species(const std::vector<AreaConsistentSpecies>& sp, const input::CsvTable& pairs,
                                          std::size_t k, const std::string& side) {
    const std::string m = pairs.text(k, "material_" + side);
    const double r = pairs.number(k, "radius_" + side + "_mm") * 1e-3;
    for (const AreaConsistentSpecies& s : sp)
        if (s.paper.material == m && std::abs(s.paper.radius_m - r) <= 1e-12) return s;
    pairs.fail(k, "material_" + side, fmt::format("has no species row at radius {:g} mm: its area ratio is unknown", r * 1e3));
}
}  // namespace

AreaConsistentSpecies self_areas(const input::MaterialLibrary& lib, const SpeciesRow& p, const verify::ApparatusSettings& s) {
    AreaConsistentSpecies a;
    a.paper = p;
    a.paper_area_m2 = verify::sphere_surface(p.radius_m) / p.kappa_pp_self.avg;  // Eq. 19
    const auto c = verify::particle_impact_collision(
        lib, {p.material, p.material, p.radius_m, p.radius_m, s.pp_drop_height_m, s.pp_impact_angle_deg}, s);
    a.our_area_m2 = verify::contact_areas(c, s, false).cvode_m2;
    a.self_ratio = self_area_ratio(p, a.our_area_m2);
    a.consistent = consistent_species(p, a.self_ratio, 1.0);
    return a;
}

AreaConsistentTables area_consistent_tables(const input::MaterialLibrary& lib, const std::string& species_path,
                                            const std::string& pair_path, double wall_area_ratio,
                                            const verify::ApparatusSettings& s,
                                            const std::map<std::string, double>& wall_area_factor) {
    AreaConsistentTables out;
    for (const SpeciesRow& p : species_rows(input::load_species_parameters(species_path))) {
        AreaConsistentSpecies a = self_areas(lib, p, s);
        const auto f = wall_area_factor.find(p.material);
        a.consistent = consistent_species(p, a.self_ratio, wall_area_ratio * (f == wall_area_factor.end() ? 1.0 : f->second));
        out.species.push_back(a);
    }
    const input::CsvTable pt = input::load_pair_parameters(pair_path);
    const std::vector<PairRow> pairs = pair_rows(pt);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const double ra = find_species(out.species, pt, k, "a").self_ratio, rb = find_species(out.species, pt, k, "b").self_ratio;
        out.pairs.push_back({pairs[k], consistent_pair(pairs[k], ra, rb), pair_area_ratio(ra, rb)});
    }

    io::Table ts;
    ts.title = fmt::format("Area-consistent kappa_c of {}: kappa' = kappa * dA_paper / dA_ours (similar PP: dA_paper "
                           "by Eq. 19, dA_ours = same-species collision at {} m, {} deg, CVODE; PW: declared "
                           "wall_area_ratio = {})",
                           species_path, s.pp_drop_height_m, s.pp_impact_angle_deg, wall_area_ratio);
    const io::Format g9 = io::spec_format("{:.9g}"), e9 = io::spec_format("{:.9e}");
    ts.columns = {io::Column("", "species [mm]").text_only(),
                  io::Column("material", "").csv_only(),
                  io::Column("radius_mm", "", g9).csv_only(),
                  io::Column("dA_paper_m2", "dA paper [m2]", e9, io::sci_format(3)),
                  io::Column("dA_ours_m2", "dA ours [m2]", e9, io::sci_format(3)),
                  io::Column("area_ratio", "ratio", io::Format{}, io::fixed_format(4)),
                  io::Column("", "kappa_pp_self paper min/avg/max").text_only(),
                  io::Column("kappa_pp_self_paper_avg", "").csv_only(),
                  io::Column("", "consistent min/avg/max").text_only(),
                  io::Column("kappa_pp_self_consistent_avg", "").csv_only(),
                  io::Column("kappa_pw_paper_avg", "kappa_pw paper avg", io::Format{}, io::fixed_format(3)),
                  io::Column("kappa_pw_consistent_avg", "consistent avg", io::Format{}, io::fixed_format(3))};
    std::vector<SpeciesRow> consistent_species_rows;
    for (const AreaConsistentSpecies& a : out.species) {
        ts.add({name(a.paper.material, a.paper.radius_m), a.paper.material, a.paper.radius_m * 1e3, a.paper_area_m2,
                a.our_area_m2, a.self_ratio, trio(a.paper.kappa_pp_self), a.paper.kappa_pp_self.avg,
                trio(a.consistent.kappa_pp_self), a.consistent.kappa_pp_self.avg, a.paper.kappa_pw.avg,
                a.consistent.kappa_pw.avg});
        consistent_species_rows.push_back(a.consistent);
    }
    ts.notes.push_back("One ratio per species scales min, avg and max alike (the area belongs to the collision, the "
                       "spread to the measurement); the consistent kappa_pp_self,avg is Eq. 19 with our area. "
                       "Gamma and q0 do not depend on the area and are unchanged.");
    io::Table tp;
    tp.title = "Area-consistent kappa_pp of " + pair_path + ": ratio = sqrt(ratio_a * ratio_b) of the two species' "
               "self ratios";
    tp.columns = {io::Column("", "pair [mm]").text_only(),
                  io::Column("material_a", "").csv_only(),
                  io::Column("radius_a_mm", "", g9).csv_only(),
                  io::Column("material_b", "").csv_only(),
                  io::Column("radius_b_mm", "", g9).csv_only(),
                  io::Column("", "source").text_only(),
                  io::Column("area_ratio", "ratio", io::Format{}, io::fixed_format(4)),
                  io::Column("", "kappa_pp paper min/avg/max").text_only(),
                  io::Column("kappa_pp_paper_avg", "").csv_only(),
                  io::Column("", "consistent min/avg/max").text_only(),
                  io::Column("kappa_pp_consistent_avg", "").csv_only()};
    std::vector<PairRow> consistent_pair_rows;
    for (const AreaConsistentPair& p : out.pairs) {
        tp.add({name(p.paper.material_a, p.paper.radius_a_m) + " / " + name(p.paper.material_b, p.paper.radius_b_m),
                p.paper.material_a, p.paper.radius_a_m * 1e3, p.paper.material_b, p.paper.radius_b_m * 1e3, p.paper.source,
                p.ratio, trio(p.paper.kappa_pp), p.paper.kappa_pp.avg, trio(p.consistent.kappa_pp), p.consistent.kappa_pp.avg});
        consistent_pair_rows.push_back(p.consistent);
    }
    tp.notes.push_back("Dissimilar pairs: the paper publishes neither their charges nor their areas; the geometric mean "
                       "of the two species' ratios is symmetric and the identity where both species' areas agree.");
    out.tables = {ts, tp};
    const std::string how = fmt::format("kappa_c rescaled to tribo's contact areas (tribo calibrate --area-consistent, "
                                        "wall_area_ratio = {}; PP impact {} m at {} deg)",
                                        wall_area_ratio, s.pp_drop_height_m, s.pp_impact_angle_deg);
    // A case may scale kappa_pw by a declared wall-area ratio of its own at run time: say that this
    // table already holds one, so that it is not applied twice.
    const std::string wall_note = fmt::format("\nkappa_pw already includes wall_area_ratio = {}: a case using this table "
                                              "must not scale kappa_pw by a wall-area ratio again",
                                              wall_area_ratio);
    out.species_csv = species_csv(consistent_species_rows,
                                  "Table 3 of the reference paper (" + species_path + ") with " + how + wall_note);
    out.pair_csv = pair_csv(consistent_pair_rows, "Tables 4-6 of the reference paper (" + pair_path + ") with " + how);
    return out;
}

}  // namespace tribo::study
