#include "dem/charging/calibration.h"

#include "model/input_error.h"

#include <map>

namespace tribo::charging {

SaturationFit fit_saturation(std::string cup, std::string particle, double r1, double q1, double r2, double q2) {
    // sigma_k = a + b / r_k for k = 1, 2: b = (sigma_1 - sigma_2) / (1/r1 - 1/r2), a = sigma_1 - b / r1.
    const double s1 = surface_density(q1, r1), s2 = surface_density(q2, r2);
    SaturationFit f;
    f.cup = std::move(cup);
    f.particle = std::move(particle);
    f.b_C_m = (s1 - s2) / (1.0 / r1 - 1.0 / r2);
    f.a_C_m2 = s1 - f.b_C_m / r1;
    return f;
}

std::vector<SaturationFit> fit_saturation_table(const input::CsvTable& t) {
    std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>> points;
    std::vector<std::pair<std::string, std::string>> order;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        const auto key = std::make_pair(t.text(k, "cup"), t.text(k, "particle"));
        if (!points.count(key)) order.push_back(key);
        const double r = t.number(k, "radius_mm", input::range::positive) * 1e-3;
        points[key].emplace_back(r, t.number(k, "qsat_avg_C"));
    }
    std::vector<SaturationFit> fits;
    for (const auto& key : order) {
        const auto& p = points[key];
        if (p.size() != 2 || p[0].first == p[1].first)
            throw InputError(t.path(), "cup/particle", key.first + "/" + key.second,
                             "Eq. 15 needs exactly two different radii per cup and particle");
        fits.push_back(fit_saturation(key.first, key.second, p[0].first, p[0].second, p[1].first, p[1].second));
    }
    return fits;
}

const SaturationFit& find_fit(const std::vector<SaturationFit>& fits, const std::string& cup, const std::string& particle) {
    for (const SaturationFit& f : fits)
        if (f.cup == cup && f.particle == particle) return f;
    throw InputError("saturation data", "cup/particle", cup + "/" + particle, "no measurement for this pair");
}

}  // namespace tribo::charging
