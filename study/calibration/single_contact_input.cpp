#include "study/calibration/single_contact_input.h"

#include "input/csv_table.h"
#include "input/material_library.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::study {

namespace {
using input::number_column;
using input::text_column;
namespace range = input::range;

// The apparatus drops from centimetres; 10 m (14 m/s) is far above it and still inside the overlap
// range of verify/validity.h for the polymers of materials.toml.
constexpr input::Range drop_height{0.0, 1e4, true, false, false, "must lie in (0, 10000] mm"};
constexpr input::Range angle{0.0, 90.0, false, true, false, "must lie in [0, 90) deg"};

bool same_radius(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }

void require_material(const input::CsvTable& t, std::size_t k, const std::string& column, const input::MaterialLibrary& lib) {
    if (!lib.has_material(t.text(k, column))) t.fail(k, column, "unknown material (not in " + lib.path() + ")");
}
// PW rows leave the partner's particle columns empty; PP rows fill them.
void require_filled(const input::CsvTable& t, std::size_t k, const std::string& column, bool filled, const char* why) {
    if (t.empty(k, column) == filled) t.fail(k, column, why);
}
}  // namespace

bool SingleContactRow::similar() const {
    return !wall && material == partner_material && same_radius(radius_m, partner_radius_m);
}

std::vector<SingleContactRow> load_single_contact(const std::string& path, const input::MaterialLibrary& lib) {
    const input::CsvTable t = input::CsvTable::load(path);
    t.require_rows("one row per single-contact measurement");
    t.check({text_column("contact"),
             text_column("material"),
             number_column("radius_mm", range::positive),
             text_column("partner_material"),
             number_column("partner_radius_mm", range::positive, true),
             number_column("drop_height_mm", drop_height),
             number_column("angle_deg", angle),
             number_column("q_initial_C", range::particle_charge),
             number_column("partner_q_initial_C", range::particle_charge, true),
             number_column("q_sat_C", range::particle_charge, true),
             number_column("q_sat_ci95_C", range::non_negative, true),
             number_column("partner_q_sat_C", range::particle_charge, true),
             number_column("dq_mean_C", range::particle_charge),
             number_column("dq_ci95_C", range::non_negative)});
    std::vector<SingleContactRow> rows;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        SingleContactRow r;
        r.row = k + 1;
        r.file = path;
        r.where = t.key(k, "");
        r.where.resize(r.where.size() - 2);  // "row R (line L)" without the ", " before a column
        const std::string& kind = t.text(k, "contact");
        if (kind != "PW" && kind != "PP") t.fail(k, "contact", "must be PW (particle-wall) or PP (particle-particle)");
        r.wall = kind == "PW";
        require_material(t, k, "material", lib);
        require_material(t, k, "partner_material", lib);
        r.material = t.text(k, "material");
        r.partner_material = t.text(k, "partner_material");
        r.radius_m = t.number(k, "radius_mm") * 1e-3;
        const char* pp_only = r.wall ? "a PW row leaves it empty (the partner is the plate)"
                                     : "a PP row needs it (the impactor's)";
        require_filled(t, k, "partner_radius_mm", !r.wall, pp_only);
        require_filled(t, k, "partner_q_initial_C", !r.wall, pp_only);
        if (r.wall && !t.empty(k, "partner_q_sat_C")) t.fail(k, "partner_q_sat_C", "a PW row leaves it empty");
        if (!r.wall) {
            r.partner_radius_m = t.number(k, "partner_radius_mm") * 1e-3;
            r.partner_q_initial_C = t.number(k, "partner_q_initial_C");
            r.partner_q_sat_C = t.optional_number(k, "partner_q_sat_C");
        }
        r.drop_height_m = t.number(k, "drop_height_mm") * 1e-3;
        r.angle_deg = t.number(k, "angle_deg");
        r.q_initial_C = t.number(k, "q_initial_C");
        r.q_sat_C = t.optional_number(k, "q_sat_C");
        r.q_sat_ci95_C = t.optional_number(k, "q_sat_ci95_C");
        if (r.q_sat_ci95_C && !r.q_sat_C) t.fail(k, "q_sat_ci95_C", "needs q_sat_C in the same row");
        if (r.q_sat_ci95_C && *r.q_sat_ci95_C > std::abs(*r.q_sat_C))
            t.fail(k, "q_sat_ci95_C", fmt::format("is wider than |q_sat_C| = {:g} C", std::abs(*r.q_sat_C)));
        r.dq_mean_C = t.number(k, "dq_mean_C");
        r.dq_ci95_C = t.number(k, "dq_ci95_C");
        // kappa_c is proportional to dq (Eqs. 16-18): a CI reaching past zero would give a kappa range
        // reaching below zero, which no contact has.
        if (r.dq_ci95_C > std::abs(r.dq_mean_C))
            t.fail(k, "dq_ci95_C", fmt::format("is wider than |dq_mean_C| = {:g} C: the measured transfer's sign is "
                                               "not established", std::abs(r.dq_mean_C)));
        rows.push_back(r);
    }
    return rows;
}

}  // namespace tribo::study
