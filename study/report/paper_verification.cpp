#include "study/report/paper_verification.h"

#include "plots/figure.h"
#include "study/report/paper_figures.h"
#include "study/report/report_figure.h"
#include "study/verification/collision_setup.h"
#include "study/verification/verify_tables.h"
#include "verify/normal_impact.h"

#include <fmt/format.h>

#include <functional>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace {

// e in -> e out over materials and speeds (the Chrono-style acceptance sweep), both end rules.
Table restitution_sweep(const input::MaterialLibrary& lib) {
    Table t;
    t.title = "Restitution in against restitution out (CVODE), PTFE r = 1.59 mm on aluminium";
    const Format f12 = spec_format("{:.12f}");
    t.columns = {Column("restitution_input", "e input", Format{}, fixed_format(2)),
                 Column("speed_m_s", "v [m/s]", Format{}, fixed_format(2)),
                 Column("restitution_zero_overlap_end", "e_n (zero-overlap end)", f12, fixed_format(9)),
                 Column("", "|e_n - e|", Format{}, sci_format(2)).text_only(),
                 Column("restitution_no_tension", "e_n (no tension)", f12, fixed_format(6))};
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        for (double v : {0.1, 1.0, 5.0}) {
            CollisionChoice ch;
            ch.radius_mm = 1.59;
            ch.restitution = e;
            ch.speed_m_s = v;
            const auto c = make_collision(lib, ch);
            verify::NormalImpactInput in;
            in.pair = c.pair;
            in.speed = v;
            const double e_zero = verify::cvode_normal_impact(in).restitution;
            in.contact_end = contact::ContactEnd::no_tension;
            const double e_nt = verify::cvode_normal_impact(in).restitution;
            t.add({e, v, e_zero, std::abs(e_zero - e), e_nt});
        }
    }
    t.notes.push_back("With the contact ending at zero overlap the damped Hertz law returns the input restitution at "
                      "every speed (Antypov & Elliott 2011); ending where the force vanishes (no tension) gives more.");
    return t;
}

}  // namespace

std::string verification_section(const input::MaterialLibrary& lib, const Context& ctx, const StagedDirectory& dir,
                                 const PaperProgress& progress) {
    struct Section {
        std::string heading, csv;
        std::function<std::vector<Table>()> make;
    };
    CollisionChoice normal;
    normal.radius_mm = 0.794;
    normal.speed_m_s = 2.0;
    CollisionChoice oblique;
    oblique.radius_mm = 1.59;
    oblique.speed_m_s = 1.566;  // free fall from 12.5 cm
    oblique.angle_deg = 45.0;
    const verify::ApparatusSettings apparatus;
    std::vector<Section> sections{
        {"Normal impact", "verify_normal.csv",
         [&] {
             const auto c = make_collision(lib, normal);
             return std::vector<Table>{pair_parameters_table(c), normal_table(c, 0.0)};
         }},
        {"Oblique impact", "verify_oblique.csv",
         [&] {
             const auto c = make_collision(lib, oblique);
             return std::vector<Table>{pair_parameters_table(c), oblique_table(c, 0.0)};
         }},
        {"Restitution sweep", "verify_restitution.csv", [&] { return std::vector<Table>{restitution_sweep(lib)}; }},
        {"Convergence of the DEM stepper", "verify_convergence.csv",
         [&] {
             CollisionChoice half = normal, full = normal;
             half.dashpot_velocity = "half-step";
             return std::vector<Table>{convergence_table(make_collision(lib, half), 0.0, 8, 0.5),
                                       convergence_table(make_collision(lib, full), 0.0, 8, 0.5)};
         }},
        {"Largest safe time step", "verify_timestep.csv",
         [&] { return std::vector<Table>{timestep_table(lib, TimestepSettings{})}; }},
        {"Single-contact apparatus and kappa_c", "verify_apparatus.csv",
         [&] {
             return std::vector<Table>{table3_table(lib, ctx.paper_data("species_params.csv"), apparatus),
                                       apparatus_rows_table(lib, {"PTFE", "PA66", "PVC"}, apparatus)};
         }},
    };

    std::string report = "## 1. Verification of the contact core\n\n"
                         "Single contacts integrated by SUNDIALS CVODE (Adams, rtol 1e-12, roots for maximum compression, "
                         "separation and stick/slip transitions) against the same contacts stepped by the DEM's velocity "
                         "Verlet (the paper's Fig. 1) with the contact functions the DEM calls. SI units.\n\n";
    for (std::size_t k = 0; k < sections.size(); ++k) {
        const Section& s = sections[k];
        progress("verification: " + s.heading);
        const std::vector<Table> tables = s.make();
        report += "### 1." + std::to_string(k + 1) + " " + s.heading + "\n\n";
        std::string csv;
        for (const Table& t : tables) {
            report += markdown(t);
            CsvRows c = t.csv_rows();
            c.comment = t.title;
            csv += c.str() + "\n";
        }
        report += fmt::format("Numbers: `{}`.\n\n", s.csv);
        dir.write(s.csv, csv);
    }

    // Plot 1: one impact, CVODE against the stepper, and the convergence of the summed dA.
    progress("verification: figures");
    auto c = make_collision(lib, normal);
    verify::NormalImpactInput in;
    in.pair = c.pair;
    in.speed = c.normal_speed;
    in.keep_trajectory = true;
    const auto cvode = verify::cvode_normal_impact(in);
    c.dt = cvode.contact_time_s / 25.0;  // a coarse step, so that the samples are visible
    c.keep_samples = true;
    const auto stepper = verify::verlet_collision(c);
    const std::string what = fmt::format("PTFE r = {} mm on aluminium at {} m/s, Δt = t_c/25", normal.radius_mm, normal.speed_m_s);
    CollisionChoice half = normal;
    half.dashpot_velocity = "half-step";
    const double dt0 = cvode.contact_time_s / 10.0;  // as the convergence table above
    const auto conv_full = verify::convergence_study(make_collision(lib, normal), dt0, 8);
    const auto conv_half = verify::convergence_study(make_collision(lib, half), dt0, 8);
    report += "### 1.7 Figures\n\n";
    for (const auto& f : {figures::contact_overlap(cvode, stepper, what), figures::contact_force(cvode, stepper, what),
                          figures::area_convergence({{"full-step dashpot velocity (DEM default)", conv_full},
                                                     {"half-step dashpot velocity", conv_half}})})
        report += embed_figure(f, dir);
    return report;
}

}  // namespace tribo::study
