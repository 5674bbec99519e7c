#include "study/design/design_point.h"

#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/input_error.h"
#include "numerics/sobol_design.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tribo::study {

namespace {

double value_at(const model::DesignVariable& v, double u) {
    switch (v.kind) {
        case model::VariableKind::continuous: return v.min + u * (v.max - v.min);
        case model::VariableKind::integer: return std::min(v.max, v.min + std::floor(u * (v.max - v.min + 1.0)));
        case model::VariableKind::choice: {
            const auto k = std::min(v.values.size() - 1, static_cast<std::size_t>(u * static_cast<double>(v.values.size())));
            return v.values[k];
        }
    }
    return v.min;
}

double unit_value(const model::DesignVariable& v, double x) {
    if (v.kind != model::VariableKind::choice) return (x - v.min) / (v.max - v.min);
    std::vector<double> sorted = v.values;
    std::sort(sorted.begin(), sorted.end());
    const auto k = std::find(sorted.begin(), sorted.end(), x) - sorted.begin();
    return static_cast<double>(k) / static_cast<double>(sorted.size() - 1);
}

// The case field a design variable sets (model units).
void set_variable(model::DemCase& c, const std::string& name, double x, const std::string& source) {
    if (name == "pitch_deg") c.charger.pitch_angle_deg = x;
    else if (name == "tube_inner_diameter_mm") c.charger.tube_inner_diameter_m = x;
    else if (name == "baffle_length_mm") c.charger.baffle_height_m = x;
    else if (name == "baffle_thickness_mm") c.charger.baffle_thickness_m = x;
    else if (name == "inlet_height_mm") c.charger.inlet_height_above_baffle_m = x;
    else if (name == "baffle_segments") c.charger.baffle_segments = static_cast<int>(x);  // a whole number (design_file.cpp)
    else if (name == "segment_angle_deg") c.charger.segment_angle_deg = x;
    else if (name == "feed_rate_per_s") {
        if (c.feed.mode != model::FeedMode::plane)
            throw InputError(source, "variables.feed_rate_per_s", fmt::format("{}", x), "the sample's feed is not a stream at a rate (feed.mode = plane)");
        c.feed.rate_per_s = x;
    } else
        throw InputError(source, "variables." + name, fmt::format("{}", x), "not a design variable");
}

}  // namespace

std::string point_text(const DesignPoint& p) {
    std::string t;
    for (const auto& [name, x] : p) {
        const bool mm = name.size() > 3 && name.compare(name.size() - 3, 3, "_mm") == 0;  // held in metres
        t += fmt::format("{}{} = {:.4g}", t.empty() ? "" : ", ", name, mm ? x * 1e3 : x);
    }
    return t;
}

double tube_to_particle_diameter(const model::DemCase& c) {
    double largest = 0.0;
    for (const auto& sp : c.species) largest = std::max(largest, 2.0 * sp.radius_m);
    return c.charger.tube_inner_diameter_m / largest;
}

DesignPoint point_at(const model::DesignSpec& s, const std::vector<double>& u) {
    DesignPoint p;
    for (std::size_t i = 0; i < s.variables.size(); ++i) p[s.variables[i].name] = value_at(s.variables[i], u.at(i));
    return p;
}

std::vector<double> unit_of(const model::DesignSpec& s, const DesignPoint& p) {
    std::vector<double> u;
    for (const auto& v : s.variables) u.push_back(unit_value(v, p.at(v.name)));
    return u;
}

std::vector<DesignPoint> design_points(const model::DesignSpec& s, int n, int skip) {
    std::vector<DesignPoint> out;
    for (const auto& u : numerics::sobol_design(static_cast<int>(s.variables.size()), n, skip)) out.push_back(point_at(s, u));
    return out;
}

model::DemCase case_at_point(const model::DemCase& base, const model::DesignSpec& s, const DesignPoint& p, std::uint64_t seed) {
    model::DemCase c = base;
    c.seed = seed;
    for (const auto& [name, x] : p) set_variable(c, name, x, s.source_file);
    try {
        input::validate(c, input::case_library(c));
    } catch (const InputError& e) {
        throw InputError(s.source_file, "variables", point_text(p), std::string("gives a case the loader refuses: ") + e.what());
    }
    return c;
}

DesignPoint paper_design(const model::DemCase& base, const model::DesignSpec& s) {
    DesignPoint p;
    for (const auto& v : s.variables) {
        double x = 0.0;
        if (v.name == "pitch_deg") x = 270.0;
        else if (v.name == "tube_inner_diameter_mm") x = 19e-3;
        else if (v.name == "baffle_length_mm") x = 45e-3;
        else if (v.name == "baffle_segments") x = 1.0;
        else if (v.name == "segment_angle_deg") x = 0.0;
        else if (v.name == "baffle_thickness_mm") x = base.charger.baffle_thickness_m;
        else if (v.name == "inlet_height_mm") x = base.charger.inlet_height_above_baffle_m;
        else if (v.name == "feed_rate_per_s") x = base.feed.rate_per_s;
        p[v.name] = x;
    }
    return p;
}

}  // namespace tribo::study
