#include "study/calibration/single_contact.h"

#include "dem/charging/calibration.h"
#include "input/csv_formats.h"
#include "input/material_library.h"
#include "model/input_error.h"
#include "verify/kappa_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace tribo::study {

using io::fixed;
using io::sci;

namespace {

// q_sat by Eq. 15 from a saturation table (Table 1 format), for rows that leave it empty.
class SaturationSource {
public:
    explicit SaturationSource(const std::string& path) : path_(path) {}
    double q_sat(const SingleContactRow& row, const std::string& column, const std::string& cup,
                 const std::string& particle, double r) {
        if (!fits_) fits_ = charging::fit_saturation_table(input::load_saturation_charges(path_));
        for (const charging::SaturationFit& f : *fits_)
            if (f.cup == cup && f.particle == particle) return f.sigma_at(r) * verify::sphere_surface(r);  // Eq. 15
        throw InputError(row.file, row.key(column), "",
                         fmt::format("is empty, and {} has no {} particle in a {} cup to fit Eq. 15 to", path_,
                                     particle, cup));
    }

private:
    std::string path_;
    std::optional<std::vector<charging::SaturationFit>> fits_;
};

// kappa_c is proportional to dq at fixed dA and charges (Eqs. 16-18), so the ends of dq's 95% CI give
// the ends of kappa_c's range, as the paper evaluates min and max at the CI bounds of its inputs.
template <class Kappa>
ParameterRange kappa_range(const SingleContactRow& r, Kappa kappa_of_dq) {
    const double lo = kappa_of_dq(r.dq_mean_C - r.dq_ci95_C), hi = kappa_of_dq(r.dq_mean_C + r.dq_ci95_C);
    return {std::min(lo, hi), kappa_of_dq(r.dq_mean_C), std::max(lo, hi)};
}

void require_drive(const SingleContactRow& r, double drive, const std::string& what) {
    if (drive == 0.0)
        throw InputError(r.file, r.key("q_initial_C"), fmt::format("{}", r.q_initial_C),
                         "gives no charge-transfer drive (" + what + " = 0): kappa_c is undetermined");
}

SingleContactFit fit_row(const input::MaterialLibrary& lib, const SingleContactRow& r, SaturationSource& sat,
                         const SingleContactOptions& o) {
    SingleContactFit f;
    f.in = r;
    const verify::StepperCollisionInput c =
        r.wall ? verify::wall_drop_collision(lib, {r.material, r.partner_material, r.radius_m, r.drop_height_m, r.angle_deg},
                                             o.apparatus)
               : verify::particle_impact_collision(lib, {r.partner_material, r.material, r.partner_radius_m, r.radius_m,
                                                         r.drop_height_m, r.angle_deg},
                                                   o.apparatus);
    f.normal_speed_m_s = c.normal_speed;
    f.areas = verify::contact_areas(c, o.apparatus, o.with_stepper);
    const double dA = f.areas.cvode_m2;
    std::function<double(double, double)> kappa;  // kappa(dq, area)
    if (r.wall) {
        f.equation = "Eq. 16";
        f.q_sat_C = r.q_sat_C ? *r.q_sat_C : sat.q_sat(r, "q_sat_C", r.partner_material, r.material, r.radius_m);
        require_drive(r, f.q_sat_C - r.q_initial_C, "q_sat - q_i");
        kappa = [&](double dq, double a) { return verify::kappa_wall(r.radius_m, dq, a, f.q_sat_C, r.q_initial_C); };
    } else if (r.similar() && r.q_initial_C == r.partner_q_initial_C) {
        f.equation = "Eq. 19";  // neutral (or equally charged) similar particles: dq carries no information
        kappa = [&](double, double a) { return verify::kappa_similar_neutral(r.radius_m, a); };
    } else if (r.similar()) {
        f.equation = "Eq. 18";
        kappa = [&](double dq, double a) {
            return verify::kappa_similar(r.radius_m, r.q_initial_C, r.partner_q_initial_C, dq, a);
        };
    } else {
        f.equation = "Eq. 17";
        // Eq. 14's pairing: q_i,sat charged against j's material, q_j,sat against i's.
        f.q_sat_C = r.q_sat_C ? *r.q_sat_C : sat.q_sat(r, "q_sat_C", r.partner_material, r.material, r.radius_m);
        f.partner_q_sat_C = r.partner_q_sat_C ? *r.partner_q_sat_C
                                              : sat.q_sat(r, "partner_q_sat_C", r.material, r.partner_material,
                                                          r.partner_radius_m);
        require_drive(r, verify::pair_drive(r.radius_m, f.q_sat_C, r.q_initial_C, r.partner_radius_m, f.partner_q_sat_C,
                                            r.partner_q_initial_C),
                      "the bracket of Eq. 17");
        kappa = [&](double dq, double a) {
            return verify::kappa_pair(r.radius_m, f.q_sat_C, r.q_initial_C, r.partner_radius_m, f.partner_q_sat_C,
                                      r.partner_q_initial_C, dq, a);
        };
    }
    f.kappa = kappa_range(r, [&](double dq) { return kappa(dq, dA); });
    f.kappa_avg_stepper = o.with_stepper ? kappa(r.dq_mean_C, f.areas.stepper_m2) : 0.0;
    if (f.kappa.min < 0.0)
        throw InputError(r.file, r.key("dq_mean_C"), fmt::format("{}", r.dq_mean_C),
                         "has the sign opposite to the charge-transfer drive of " + f.equation +
                             ": the model moves charge the other way (kappa_c < 0)");
    return f;
}

bool same_species(const std::string& ma, double ra, const std::string& mb, double rb) {
    return ma == mb && std::abs(ra - rb) <= 1e-12 * std::max(ra, rb);
}

struct SpeciesFits {
    std::string material;
    double radius_m;
    const SingleContactFit *pw = nullptr, *self = nullptr;
};

// Eq. 13 with the row's q_sat and its CI: "max" is the largest magnitude, as in Table 3.
ParameterRange gamma_pw_range(const SingleContactFit& f) {
    const double S = verify::sphere_surface(f.in.radius_m), e0 = charging::epsilon0;
    const double ci = f.in.q_sat_ci95_C.value_or(0.0), s = f.q_sat_C < 0.0 ? -1.0 : 1.0;
    return {(f.q_sat_C - s * ci) / (S * e0), f.q_sat_C / (S * e0), (f.q_sat_C + s * ci) / (S * e0)};
}

io::Table fits_table(const std::string& csv, const std::vector<SingleContactFit>& fits, bool with_stepper) {
    io::Table t;
    t.title = "kappa_c of each single-contact row of " + csv + " through this code's contact area of its apparatus";
    const io::Format g9 = io::spec_format("{:.9g}"), e9 = io::spec_format("{:.9e}"), f3 = io::fixed_format(3);
    t.columns = {io::Column("row", "row"),
                 io::Column("contact", "contact"),
                 io::Column("", "particle").text_only(),
                 io::Column("material", "").csv_only(),
                 io::Column("radius_mm", "", g9).csv_only(),
                 io::Column("", "partner").text_only(),
                 io::Column("partner_material", "").csv_only(),
                 io::Column("partner_radius_mm", "", g9).csv_only(),
                 io::Column("normal_speed_m_s", "v_n [m/s]", e9, f3),
                 io::Column("dA_cvode_m2", "dA CVODE [m2]", e9, io::sci_format(4)),
                 io::Column("dA_stepper_m2", "dA stepper [m2]", e9, io::sci_format(4)),
                 io::Column("stepper_dt_s", "", io::spec_format("{:.6e}")).csv_only(),
                 io::Column("equation", "Eq."),
                 io::Column("q_sat_C", "").csv_only(),
                 io::Column("partner_q_sat_C", "").csv_only(),
                 io::Column("kappa_min", "kappa min", io::Format{}, f3),
                 io::Column("kappa_avg", "kappa avg", io::Format{}, f3),
                 io::Column("kappa_max", "kappa max", io::Format{}, f3),
                 io::Column("kappa_avg_stepper", "kappa avg (stepper dA)", io::Format{}, f3)};
    // Without the stepper's areas: "-" in text, an empty cell in CSV.
    auto stepper = [&](double v) { return with_stepper ? io::Cell(v) : io::differ("-", io::Cell()); };
    for (const SingleContactFit& f : fits) {
        const SingleContactRow& r = f.in;
        const std::string partner = r.wall ? r.partner_material : species_name(r.partner_material, r.partner_radius_m);
        t.add({r.row, r.wall ? "PW" : "PP", species_name(r.material, r.radius_m), r.material, r.radius_m * 1e3, partner,
               r.partner_material, r.wall ? io::Cell() : io::Cell(r.partner_radius_m * 1e3), f.normal_speed_m_s,
               f.areas.cvode_m2, stepper(f.areas.stepper_m2), with_stepper ? io::Cell(f.areas.dt_s) : io::Cell(),
               f.equation, f.q_sat_C != 0.0 ? io::Cell(f.q_sat_C) : io::Cell(),
               f.partner_q_sat_C != 0.0 ? io::Cell(f.partner_q_sat_C) : io::Cell(), f.kappa.min, f.kappa.avg, f.kappa.max,
               stepper(f.kappa_avg_stepper)});
    }
    t.notes.push_back("kappa_c uses the CVODE area (pi r* delta_max, independent of dt); the stepper's area at its dt "
                      "and the kappa_c it would give are shown beside it. min/max: kappa_c at the ends of the 95% CI "
                      "of dq (kappa_c is proportional to dq).");
    return t;
}

}  // namespace

SingleContactCalibration calibrate_single_contact(const input::MaterialLibrary& lib, const std::string& csv,
                                                  const SingleContactOptions& o) {
    SingleContactCalibration cal;
    const std::vector<SingleContactRow> rows = load_single_contact(csv, lib);
    SaturationSource sat(o.saturation_csv);
    for (const SingleContactRow& r : rows) cal.fits.push_back(fit_row(lib, r, sat, o));

    // Species: PW rows and similar PP rows, one of each at most per species.
    std::vector<SpeciesFits> species;
    for (const SingleContactFit& f : cal.fits) {
        const SingleContactRow& r = f.in;
        if (!r.wall && !r.similar()) continue;
        auto it = std::find_if(species.begin(), species.end(), [&](const SpeciesFits& s) {
            return same_species(s.material, s.radius_m, r.material, r.radius_m);
        });
        if (it == species.end()) it = species.insert(species.end(), SpeciesFits{r.material, r.radius_m});
        const SingleContactFit*& slot = r.wall ? it->pw : it->self;
        if (slot)
            throw InputError(csv, r.key("material"), species_name(r.material, r.radius_m),
                             fmt::format("a second {} row for this species (the first is row {})",
                                         r.wall ? "PW" : "similar-PP", slot->in.row));
        slot = &f;
    }
    for (const SpeciesFits& s : species) {
        if (!s.pw) {
            cal.notes.push_back(species_name(s.material, s.radius_m) +
                                ": no PW row, so no kappa_pw or gamma_pw: left out of the species table");
            continue;
        }
        SpeciesRow row;
        row.material = s.material;
        row.radius_m = s.radius_m;
        row.kappa_pw = s.pw->kappa;
        row.gamma_pw = gamma_pw_range(*s.pw);
        row.q0_avg_C = 0.0;  // not a single-contact quantity: a case sets its species' initial charges
        if (s.self) {
            row.kappa_pp_self = s.self->kappa;
            row.note = fmt::format("kappa_pw row {}; kappa_pp_self row {} ({})", s.pw->in.row, s.self->in.row,
                                   s.self->equation);
        } else {
            // The paper's own rule for neutralised similar particles (Eq. 19), at the default PP impact.
            const verify::ApparatusSettings& a = o.apparatus;
            const auto c = verify::particle_impact_collision(
                lib, {s.material, s.material, s.radius_m, s.radius_m, a.pp_drop_height_m, a.pp_impact_angle_deg}, a);
            const double k = verify::kappa_similar_neutral(s.radius_m, verify::contact_areas(c, a, false).cvode_m2);
            row.kappa_pp_self = {k, k, k};
            row.note = fmt::format("kappa_pw row {}; kappa_pp_self by Eq. 19 at the default PP impact (no similar-PP row)",
                                   s.pw->in.row);
            cal.notes.push_back(species_name(s.material, s.radius_m) +
                                fmt::format(": no similar-PP row; kappa_pp_self = 4 pi r^2 / dA (Eq. 19) for neutral "
                                            "particles at the PP impact of {} m and {} deg",
                                            a.pp_drop_height_m, a.pp_impact_angle_deg));
        }
        cal.species.push_back(row);
    }
    if (!cal.species.empty())
        cal.notes.push_back("q0_avg_C is written as 0: initial charges are not single-contact quantities; set them in the "
                            "case (species initial_charge_C). gamma_pw is Eq. 13 of each PW row's q_sat (its range from "
                            "q_sat_ci95_C where given).");

    // Pairs: dissimilar PP rows, species a = the measured target, b = the impactor.
    for (const SingleContactFit& f : cal.fits) {
        const SingleContactRow& r = f.in;
        if (r.wall || r.similar()) continue;
        for (const PairRow& p : cal.pairs)
            if ((same_species(p.material_a, p.radius_a_m, r.material, r.radius_m) &&
                 same_species(p.material_b, p.radius_b_m, r.partner_material, r.partner_radius_m)) ||
                (same_species(p.material_b, p.radius_b_m, r.material, r.radius_m) &&
                 same_species(p.material_a, p.radius_a_m, r.partner_material, r.partner_radius_m)))
                throw InputError(csv, r.key("material"), species_name(r.material, r.radius_m),
                                 "a second dissimilar-PP row for the pair with " +
                                     species_name(r.partner_material, r.partner_radius_m) + " (" + p.source + ")");
        PairRow p;
        p.material_a = r.material;
        p.radius_a_m = r.radius_m;
        p.material_b = r.partner_material;
        p.radius_b_m = r.partner_radius_m;
        p.kappa_pp = f.kappa;
        // Eq. 14: Gamma_ab = (sigma_a,sat - sigma_b,sat) / eps0
        const double g = charging::gamma_pair(charging::surface_density(f.q_sat_C, r.radius_m),
                                              charging::surface_density(f.partner_q_sat_C, r.partner_radius_m));
        p.gamma_pp = {g, g, g};
        p.source = fmt::format("single-contact row {}", r.row);
        cal.pairs.push_back(p);
    }
    if (!cal.pairs.empty())
        cal.notes.push_back("gamma_pp is Eq. 14 of each dissimilar row's saturation charges; min = avg = max (their CIs "
                            "are not propagated).");

    cal.tables.push_back(fits_table(csv, cal.fits, o.with_stepper));
    io::Table sp = species_table(cal.species, "Species parameters (Table 3 format) by tribo calibrate --single-contact " +
                                                  csv + "\nkappa_c through this code's contact areas (CVODE); q0_avg_C = 0: set "
                                                        "initial charges in the case");
    sp.title = "Species parameters (Table 3 format) from " + csv;
    io::Table pp = pair_table(cal.pairs, "Pair parameters (Tables 4-6 format) by tribo calibrate --single-contact " + csv +
                                             "\nkappa_c through this code's contact areas (CVODE)");
    pp.title = "Pair parameters (Tables 4-6 format) from " + csv;
    pp.notes = cal.notes;
    cal.tables.push_back(sp);
    cal.tables.push_back(pp);
    return cal;
}

}  // namespace tribo::study
