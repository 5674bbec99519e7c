#include "input/separator_file.h"

#include "input/toml_access.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::input {

namespace {

// A number at t.key within [lo, hi]; `unit_factor` converts the file's unit to SI.
double number_in(const TomlDocument& doc, const toml::value& t, const std::string& where, const std::string& key, double lo,
                 double hi, double unit_factor, const std::string& unit) {
    const double v = require_number(doc, t, where, key);
    if (!(v >= lo && v <= hi))
        throw InputError(doc.path, join_key(where, key), toml_text(toml::find(t, key)),
                                fmt::format("must lie in [{}, {}] {}", lo, hi, unit));
    return v * unit_factor;
}

}  // namespace

model::SeparatorSpec load_separator(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path, "the separator file");
    reject_unknown_keys(doc, doc.root, "", {"plates", "bins", "inlet", "air"});
    model::SeparatorSpec s;
    s.source_file = path;
    // Ranges: a laboratory or industrial free-fall separator (kV over cm to dm, plates up to a few
    // metres), wide enough for any real one and narrow enough to catch a unit slip (mm given as m).
    const toml::value& plates = require_table(doc, doc.root, "", "plates");
    reject_unknown_keys(doc, plates, "plates", {"voltage_kV", "gap_mm", "length_mm", "drop_to_bins_mm"});
    s.voltage_V = number_in(doc, plates, "plates", "voltage_kV", 0.0, 500.0, 1e3, "kV");
    s.gap_m = number_in(doc, plates, "plates", "gap_mm", 5.0, 2000.0, 1e-3, "mm");
    s.length_m = number_in(doc, plates, "plates", "length_mm", 10.0, 10000.0, 1e-3, "mm");
    s.drop_to_bins_m = number_in(doc, plates, "plates", "drop_to_bins_mm", 0.0, 10000.0, 1e-3, "mm");
    // Bins: `count` bins of `width_mm` side by side, centred on the gap's midplane.
    const toml::value& bins = require_table(doc, doc.root, "", "bins");
    reject_unknown_keys(doc, bins, "bins", {"count", "width_mm"});
    const double count = number_in(doc, bins, "bins", "count", 2.0, 1000.0, 1.0, "");
    if (count != std::floor(count))
        throw InputError(doc.path, "bins.count", toml_text(toml::find(bins, "count")), "must be a whole number");
    const double width = number_in(doc, bins, "bins", "width_mm", 0.1, 1000.0, 1e-3, "mm");
    const int n = static_cast<int>(count);
    for (int k = 0; k <= n; ++k) s.bin_edges_m.push_back((k - 0.5 * n) * width);
    const toml::value& inlet = require_table(doc, doc.root, "", "inlet");
    reject_unknown_keys(doc, inlet, "inlet", {"speed_m_s", "width_mm", "seed"});
    s.inlet_speed_m_s = number_in(doc, inlet, "inlet", "speed_m_s", 0.0, 20.0, 1.0, "m/s");
    s.inlet_width_m = number_in(doc, inlet, "inlet", "width_mm", 0.0, 2000.0, 1e-3, "mm");
    if (!(s.inlet_width_m < s.gap_m))
        throw InputError(doc.path, "inlet.width_mm", toml_text(toml::find(inlet, "width_mm")),
                                "must be narrower than plates.gap_mm");
    const double seed = number_in(doc, inlet, "inlet", "seed", 0.0, 4294967295.0, 1.0, "");
    if (seed != std::floor(seed))
        throw InputError(doc.path, "inlet.seed", toml_text(toml::find(inlet, "seed")), "must be a whole number");
    s.seed = static_cast<std::uint64_t>(seed);
    if (has_key(doc.root, "air")) {
        const toml::value& air = require_table(doc, doc.root, "", "air");
        reject_unknown_keys(doc, air, "air", {"drag", "viscosity_Pa_s", "density_kg_m3"});
        if (has_key(air, "drag")) {
            s.drag = require_string(doc, air, "air", "drag");
            if (s.drag != "none" && s.drag != "stokes" && s.drag != "schiller_naumann")
                throw InputError(doc.path, "air.drag", s.drag, "must be none, stokes or schiller_naumann");
        }
        // Air from -50 to 300 C at normal pressures: 1.4e-5 to 3e-5 Pa s, 0.6 to 1.6 kg/m^3.
        if (has_key(air, "viscosity_Pa_s")) s.air_viscosity_Pa_s = number_in(doc, air, "air", "viscosity_Pa_s", 1e-5, 5e-5, 1.0, "Pa s");
        if (has_key(air, "density_kg_m3")) s.air_density_kg_m3 = number_in(doc, air, "air", "density_kg_m3", 0.5, 2.0, 1.0, "kg/m^3");
    }
    return s;
}

}  // namespace tribo::input
