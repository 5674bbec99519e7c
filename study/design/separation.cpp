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
    const io::Format e9 = io::finite_or(io::spec_format("{:.9e}"), ""), f3 = io::finite_or(io::spec_format("{:.3f}"), "-");
    r.landings.title = fmt::format("Landings in the separator ({} particles, {} parameter sets)", parts.size(), c.charging.channels.size());
    r.landings.comment = "one row per particle that left the charger and parameter set; SI units; where: bin, positive_plate, negative_plate or outside_bins";
    for (const char* n : {"set", "id", "species"}) r.landings.columns.push_back(io::csv_column(n));
    for (const char* n : {"mass_kg", "charge_C", "charge_to_mass_C_kg", "entry_x_m"}) r.landings.columns.push_back(io::csv_column(n, e9));
    for (const char* n : {"where", "bin"}) r.landings.columns.push_back(io::csv_column(n));
    for (const char* n : {"x_m", "t_s"}) r.landings.columns.push_back(io::csv_column(n, e9));
    r.grade_recovery.title = "Grade and recovery per species on each electrode's side (mass fractions)";
    r.grade_recovery.comment = "grade and recovery of a free-fall separation (mass fractions); SI units";
    r.grade_recovery.columns = {io::Column("set", "set"), io::Column("species", "species"), io::Column("particles", "particles"),
                                io::Column("fed_kg", "fed [kg]", e9).csv_only(),
                                io::Column("mean_charge_to_mass_C_kg", "mean q/m [uC/kg]", e9, f3).scaled_in_text(1e6),
                                io::Column("positive_side_kg", "+side [kg]", e9).csv_only(),
                                io::Column("negative_side_kg", "-side [kg]", e9).csv_only(),
                                io::Column("on_plates_kg", "on plates [kg]", e9).csv_only(),
                                io::Column("outside_bins_kg", "outside [kg]", e9).csv_only(),
                                io::Column("recovery_positive_side", "recovery +side", e9, f3),
                                io::Column("grade_positive_side", "grade +side", e9, f3),
                                io::Column("recovery_negative_side", "recovery -side", e9, f3),
                                io::Column("grade_negative_side", "grade -side", e9, f3),
                                io::Column("on_plates_fraction", "on plates", e9, f3).text_only()};
    r.bins.comment = "mass per collection bin (edges x_lo_m, x_hi_m across the gap), parameter set and species; SI units";
    r.bins.columns = {io::csv_column("set"), io::csv_column("bin"), io::csv_column("x_lo_m", e9), io::csv_column("x_hi_m", e9),
                      io::csv_column("species"), io::csv_column("mass_kg", e9)};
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
            r.landings.add({set, p.id, c.species[static_cast<std::size_t>(p.species)].name, p.mass_kg, q.charge_C, q.charge_C / q.mass_kg,
                            p.x0_m, where_name(l.where), l.bin, l.x_m, l.t_s});
        }
        const auto split = separator::split_by_species(n_species, species, mass, landings, s.bin_edges_m);
        for (int sp = 0; sp < n_species; ++sp) {
            const auto& x = split[static_cast<std::size_t>(sp)];
            const std::string& name = c.species[static_cast<std::size_t>(sp)].name;
            const int n = count[static_cast<std::size_t>(sp)];
            const double plates_kg = x.positive_plate_kg + x.negative_plate_kg;
            r.grade_recovery.add({set, name, n, x.fed_kg, n > 0 ? qm_sum[static_cast<std::size_t>(sp)] / n : std::nan(""),
                                  x.product_kg(Side::positive_electrode, s.bin_edges_m), x.product_kg(Side::negative_electrode, s.bin_edges_m),
                                  plates_kg, x.outside_kg, separator::recovery(split, sp, Side::positive_electrode, s.bin_edges_m),
                                  separator::grade(split, sp, Side::positive_electrode, s.bin_edges_m),
                                  separator::recovery(split, sp, Side::negative_electrode, s.bin_edges_m),
                                  separator::grade(split, sp, Side::negative_electrode, s.bin_edges_m),
                                  x.fed_kg > 0.0 ? plates_kg / x.fed_kg : std::nan("")});
            for (std::size_t b = 0; b < x.bin_kg.size(); ++b)
                r.bins.add({set, static_cast<int>(b), s.bin_edges_m[b], s.bin_edges_m[b + 1], name, x.bin_kg[b]});
        }
    }
    r.grade_recovery.notes.push_back(
        "+side: the bins centred at x > 0, on the positive electrode's side, where negative particles are pushed; -side: x < 0. "
        "Recovery: the species' mass there / its mass fed; grade: the species' mass there / all mass there.");
    return r;
}

}  // namespace tribo::study
