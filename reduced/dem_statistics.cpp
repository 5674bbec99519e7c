#include "reduced/dem_statistics.h"

#include "cases/csv_table.h"
#include "cases/input_error.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace tribo::reduced {

namespace {
int species_index(const cases::DemCase& c, const std::string& name, const std::string& file) {
    for (std::size_t s = 0; s < c.species.size(); ++s)
        if (c.species[s].name == name) return static_cast<int>(s);
    throw InputError(file, "species", name, "not a species of the case " + c.path);
}
}  // namespace

PopulationInput read_dem_statistics(const std::string& dir, const cases::DemCase& c, double bin_s) {
    const std::string pfile = dir + "/particles.csv", efile = dir + "/events.csv";
    const cases::CsvTable parts = cases::CsvTable::load(pfile);
    const cases::CsvTable events = cases::CsvTable::load(efile);
    const std::size_t ns = c.species.size();
    PopulationInput in;
    in.species.resize(ns);
    std::vector<double> entry(parts.rows(), 0.0), residence(parts.rows(), -1.0);
    std::vector<int> species(parts.rows(), 0);
    double longest = 0.0;
    for (std::size_t k = 0; k < parts.rows(); ++k) {
        const int id = static_cast<int>(parts.number(k, "id"));
        if (id < 0 || id >= static_cast<int>(parts.rows())) throw InputError(pfile, "id", std::to_string(id), "out of range");
        species[id] = species_index(c, parts.text(k, "species"), pfile);
        entry[id] = parts.number(k, "t_insert_s");
        if (!parts.text(k, "residence_s").empty()) {
            residence[id] = parts.number(k, "residence_s");
            longest = std::max(longest, residence[id]);
            in.species[species[id]].residence_s.push_back(residence[id]);
        }
    }
    for (std::size_t id = 0; id < parts.rows(); ++id) {
        in.feed_species.push_back(species[id]);
        in.feed_time_s.push_back(entry[id]);
    }
    const std::size_t bins = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(longest / bin_s)));
    std::vector<std::vector<double>> exposure(ns, std::vector<double>(bins, 0.0));
    for (std::size_t id = 0; id < residence.size(); ++id)
        for (std::size_t b = 0; b < bins && residence[id] > 0; ++b)
            exposure[species[id]][b] += std::max(0.0, std::min((b + 1) * bin_s, residence[id]) - b * bin_s);
    std::vector<std::vector<double>> wall_count(ns, std::vector<double>(bins, 0.0));
    std::vector<std::vector<std::vector<double>>> pair_count(ns, std::vector<std::vector<double>>(ns, std::vector<double>(bins, 0.0)));
    for (std::size_t s = 0; s < ns; ++s) {
        in.species[s].radius_m = c.species[s].radius_m;
        in.species[s].bin_s = bin_s;
        in.species[s].pair_dA.assign(ns, {});
    }
    auto bin_of = [&](int id, double t) {
        return std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, t - entry[id]) / bin_s));
    };
    for (std::size_t k = 0; k < events.rows(); ++k) {
        const std::string kind = events.text(k, "kind");
        const int i = static_cast<int>(events.number(k, "particle_i"));
        const double t = events.number(k, "t_start_s"), dA = events.number(k, "dA_sum_m2");
        if (i < 0 || i >= static_cast<int>(residence.size()))
            throw InputError(efile, "particle_i", std::to_string(i), "not a particle of " + pfile);
        if (kind == "PW") {
            if (residence[i] < 0) continue;
            wall_count[species[i]][bin_of(i, t)] += 1;
            in.species[species[i]].wall_dA.push_back(dA);
        } else if (kind == "PP") {
            const int j = static_cast<int>(events.number(k, "particle_j"));
            if (j < 0 || j >= static_cast<int>(residence.size()))
                throw InputError(efile, "particle_j", std::to_string(j), "not a particle of " + pfile);
            for (const auto& [a, b] : {std::pair{i, j}, std::pair{j, i}}) {
                if (residence[a] < 0) continue;
                pair_count[species[a]][species[b]][bin_of(a, t)] += 1;
                in.species[species[a]].pair_dA[species[b]].push_back(dA);
            }
        } else {
            throw InputError(efile, "kind", kind, "expected PW or PP");
        }
    }
    for (std::size_t s = 0; s < ns; ++s) {
        SpeciesStatistics& st = in.species[s];
        st.wall_rate_per_s.assign(bins, 0.0);
        st.pair_rate_per_s.assign(ns, std::vector<double>(bins, 0.0));
        for (std::size_t b = 0; b < bins; ++b) {
            if (exposure[s][b] <= 0.0) continue;
            st.wall_rate_per_s[b] = wall_count[s][b] / exposure[s][b];
            for (std::size_t p = 0; p < ns; ++p) st.pair_rate_per_s[p][b] = pair_count[s][p][b] / exposure[s][b];
        }
        if (st.residence_s.empty()) throw InputError(pfile, "residence_s", c.species[s].name, "no particle of this species left");
    }
    return in;
}

DemBulk read_dem_bulk(const std::string& dir) {
    const std::string pfile = dir + "/particles.csv";
    const cases::CsvTable parts = cases::CsvTable::load(pfile);
    DemBulk b;
    for (const char* ch : {"min", "avg", "max"}) {
        const std::string col = std::string("q_exit_") + ch + "_C";
        if (!parts.has_column(col)) continue;
        double sum = 0.0;
        for (std::size_t k = 0; k < parts.rows(); ++k)
            if (!parts.text(k, col).empty()) sum += parts.number(k, col);
        b.channels.push_back(ch);
        b.bulk_exit_C.push_back(sum);
    }
    return b;
}

}  // namespace tribo::reduced
