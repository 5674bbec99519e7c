#include "study/design/separation.h"

#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/input_error.h"
#include "reduced/dem_files.h"
#include "separator/free_fall.h"
#include "separator/grade_recovery.h"
#include "study/core/dem_case_match.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

namespace tribo::study {

namespace {

using separator::Landing;
using separator::Side;

const char* where_name(Landing::Where w) {
    switch (w) {
        case Landing::Where::bin: return "bin";
        case Landing::Where::positive_plate: return "positive_plate";
        case Landing::Where::negative_plate: return "negative_plate";
        case Landing::Where::outside_bins: return "outside_bins";
    }
    return "";
}

separator::Plates plates_of(const model::SeparatorSpec& s) {
    return {s.voltage_V, s.gap_m, s.length_m, s.drop_to_bins_m, s.bin_edges_m};
}

separator::Air air_of(const model::SeparatorSpec& s) {
    separator::Air a;
    a.drag = s.drag == "stokes" ? separator::Drag::stokes
             : s.drag == "schiller_naumann" ? separator::Drag::schiller_naumann : separator::Drag::none;
    a.viscosity_Pa_s = s.air_viscosity_Pa_s;
    a.density_kg_m3 = s.air_density_kg_m3;
    return a;
}

// Entry across the inlet: x uniform in [-w/2, w/2] from the 53 high bits of a 64-bit Mersenne
// twister (both fully specified by the C++ standard, so the same on every platform).
double entry_x(std::mt19937_64& rng, double width_m) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return width_m * (u - 0.5);
}

struct Exited {
    std::string id;
    int species;
    double mass_kg, diameter_m, x0_m;
    std::vector<double> charge_C;  // per channel
};

std::vector<Exited> exited_particles(const std::string& dem_dir, const model::DemCase& c, const model::SeparatorSpec& s) {
    const std::string path = (std::filesystem::path(dem_dir) / "particles.csv").string();
    if (!c.charging.enabled)
        throw InputError(dem_dir + "/case.toml", "charging.enabled", "false",
                                "a run without charging has no charges to separate");
    const input::CsvTable t = reduced::load_particles(path, c);
    const input::MaterialLibrary lib = input::case_library(c);
    std::mt19937_64 rng(s.seed);
    std::vector<Exited> out;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        if (t.empty(k, "t_exit_s")) continue;
        const int sp = reduced::species_of(t, k, "species", c);
        const model::SpeciesSpec& spec = c.species[static_cast<std::size_t>(sp)];
        const double r = spec.radius_m, rho = lib.material(spec.material).density_kg_m3;
        Exited e{t.text(k, "id"), sp, rho * 4.0 / 3.0 * std::numbers::pi * r * r * r, 2.0 * r, entry_x(rng, s.inlet_width_m), {}};
        for (const std::string& ch : c.charging.channels) e.charge_C.push_back(t.number(k, "q_exit_" + ch + "_C"));
        out.push_back(std::move(e));
    }
    if (out.empty()) throw InputError(path, "t_exit_s", "", "no particle left the charger in this run");
    return out;
}

}  // namespace

SeparationResult separate_dem_result(const Context& ctx, const std::string& case_file, const std::string& dem_dir,
                                     const model::SeparatorSpec& s) {
    const model::DemCase c = case_of_dem_run(input::load_dem_case(case_file, ctx.materials_default()), dem_dir);
    const std::vector<Exited> parts = exited_particles(dem_dir, c, s);
    const separator::Plates plates = plates_of(s);
    const separator::Air air = air_of(s);
    SeparationResult r;
    r.particles = static_cast<int>(parts.size());
    r.landings.title = fmt::format("Landings in the separator ({} particles, {} parameter sets)", parts.size(), c.charging.channels.size());
    r.landings.csv.columns = {"set", "id", "species", "mass_kg", "charge_C", "charge_to_mass_C_kg", "entry_x_m", "where", "bin", "x_m", "t_s"};
    r.grade_recovery.title = "Grade and recovery per species on each electrode's side (mass fractions)";
    r.grade_recovery.text.header = {"set", "species", "particles", "mean q/m [uC/kg]", "recovery +side", "grade +side",
                                    "recovery -side", "grade -side", "on plates"};
    r.grade_recovery.csv.columns = {"set", "species", "particles", "fed_kg", "mean_charge_to_mass_C_kg", "positive_side_kg",
                                    "negative_side_kg", "on_plates_kg", "outside_bins_kg", "recovery_positive_side",
                                    "grade_positive_side", "recovery_negative_side", "grade_negative_side"};
    r.bins.csv.columns = {"set", "bin", "x_lo_m", "x_hi_m", "species", "mass_kg"};
    const int n_species = static_cast<int>(c.species.size());
    for (std::size_t ch = 0; ch < c.charging.channels.size(); ++ch) {
        const std::string& set = c.charging.channels[ch];
        std::vector<int> species;
        std::vector<double> mass, qm_sum(static_cast<std::size_t>(n_species), 0.0);
        std::vector<int> count(static_cast<std::size_t>(n_species), 0);
        std::vector<Landing> landings;
        for (const Exited& p : parts) {
            const separator::Particle q{p.charge_C[ch], p.mass_kg, p.diameter_m};
            const separator::Entry e{p.x0_m, 0.0, -s.inlet_speed_m_s};
            const Landing l = separator::land(plates, q, e, air);
            species.push_back(p.species);
            mass.push_back(p.mass_kg);
            landings.push_back(l);
            qm_sum[static_cast<std::size_t>(p.species)] += q.charge_C / q.mass_kg;
            ++count[static_cast<std::size_t>(p.species)];
            r.landings.csv.rows.push_back({set, p.id, c.species[static_cast<std::size_t>(p.species)].name, fmt::format("{:.9e}", p.mass_kg),
                                           fmt::format("{:.9e}", q.charge_C), fmt::format("{:.9e}", q.charge_C / q.mass_kg),
                                           fmt::format("{:.9e}", p.x0_m), where_name(l.where), std::to_string(l.bin),
                                           fmt::format("{:.9e}", l.x_m), fmt::format("{:.9e}", l.t_s)});
        }
        const auto split = separator::split_by_species(n_species, species, mass, landings, s.bin_edges_m);
        for (int sp = 0; sp < n_species; ++sp) {
            const auto& x = split[static_cast<std::size_t>(sp)];
            const std::string& name = c.species[static_cast<std::size_t>(sp)].name;
            const int n = count[static_cast<std::size_t>(sp)];
            const double qm = n > 0 ? qm_sum[static_cast<std::size_t>(sp)] / n : std::nan("");
            const double rp = separator::recovery(split, sp, Side::positive_electrode, s.bin_edges_m);
            const double gp = separator::grade(split, sp, Side::positive_electrode, s.bin_edges_m);
            const double rn = separator::recovery(split, sp, Side::negative_electrode, s.bin_edges_m);
            const double gn = separator::grade(split, sp, Side::negative_electrode, s.bin_edges_m);
            const double plates_kg = x.positive_plate_kg + x.negative_plate_kg;
            r.grade_recovery.text.rows.push_back({set, name, std::to_string(n), fmt::format("{:.3f}", qm * 1e6), fmt::format("{:.3f}", rp),
                                                  fmt::format("{:.3f}", gp), fmt::format("{:.3f}", rn), fmt::format("{:.3f}", gn),
                                                  fmt::format("{:.3f}", x.fed_kg > 0.0 ? plates_kg / x.fed_kg : std::nan(""))});
            r.grade_recovery.csv.rows.push_back(
                {set, name, std::to_string(n), fmt::format("{:.9e}", x.fed_kg), fmt::format("{:.9e}", qm),
                 fmt::format("{:.9e}", x.product_kg(Side::positive_electrode, s.bin_edges_m)),
                 fmt::format("{:.9e}", x.product_kg(Side::negative_electrode, s.bin_edges_m)), fmt::format("{:.9e}", plates_kg),
                 fmt::format("{:.9e}", x.outside_kg), fmt::format("{:.9e}", rp), fmt::format("{:.9e}", gp), fmt::format("{:.9e}", rn),
                 fmt::format("{:.9e}", gn)});
            for (std::size_t b = 0; b < x.bin_kg.size(); ++b)
                r.bins.csv.rows.push_back({set, std::to_string(b), fmt::format("{:.9e}", s.bin_edges_m[b]),
                                           fmt::format("{:.9e}", s.bin_edges_m[b + 1]), name, fmt::format("{:.9e}", x.bin_kg[b])});
        }
    }
    r.grade_recovery.notes.push_back(
        "+side: the bins centred at x > 0, on the positive electrode's side, where negative particles are pushed; -side: x < 0. "
        "Recovery: the species' mass there / its mass fed; grade: the species' mass there / all mass there.");
    r.grade_recovery.csv.comment = "grade and recovery of a free-fall separation (mass fractions); SI units";
    r.landings.csv.comment = "one row per particle that left the charger and parameter set; SI units; where: bin, positive_plate, negative_plate or outside_bins";
    r.bins.csv.comment = "mass per collection bin (edges x_lo_m, x_hi_m across the gap), parameter set and species; SI units";
    return r;
}

}  // namespace tribo::study
