#include "reduced/dem_files.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>

#include "io/input_file.h"
#include "model/input_error.h"

#include <set>

namespace tribo::reduced {

using input::number_column;
using input::text_column;
namespace range = input::range;

namespace {
// A contact lasts at least about 10 us here (Hertz times of mm spheres), so one particle cannot
// start more than 1e6 contacts per second; a larger rate is nonsense, and would make the
// population balance draw that many events.
constexpr input::Range contact_rate{0.0, 1e6, false, false, false, "must lie in [0, 1e6] per second"};
}  // namespace

int species_of(const input::CsvTable& t, std::size_t row, const std::string& column, const model::DemCase& c) {
    const std::string& name = t.text(row, column);
    for (std::size_t s = 0; s < c.species.size(); ++s)
        if (c.species[s].name == name) return static_cast<int>(s);
    t.fail(row, column, "not a species of the case " + c.path);
}

int partner_of(const input::CsvTable& t, std::size_t row, const std::string& column, const model::DemCase& c) {
    return t.text(row, column) == "wall" ? -1 : species_of(t, row, column, c);
}

bool all_times_row(const input::CsvTable& stats, std::size_t row) { return stats.text(row, "t_since_entry_hi_s") == "inf"; }

input::CsvTable load_particles(const std::string& path, const model::DemCase& c) {
    input::CsvTable t = input::CsvTable::load(path, "", io::max_dem_table_bytes);
    t.require_rows("one row per particle fed in");
    std::vector<input::ColumnRule> rules{text_column("species"),
                                         number_column("id", range::count, false, false),
                                         number_column("t_insert_s", range::non_negative),
                                         number_column("t_exit_s", range::non_negative, true),
                                         number_column("residence_s", range::positive, true),
                                         number_column("dA_pw_m2", range::non_negative),  // read by the surrogate
                                         number_column("n_*", range::count),
                                         number_column("dA_*", range::non_negative),
                                         number_column("max_impact_speed_m_s", range::non_negative, false, false)};
    // The exit charge of every channel of the case (empty for a particle still inside).
    if (c.charging.enabled)
        for (const std::string& ch : c.charging.channels) rules.push_back(number_column("q_exit_" + ch + "_C", range::particle_charge, true));
    rules.push_back(number_column("q_exit_*", range::particle_charge, true));
    t.check(rules);
    std::set<double> seen;
    for (std::size_t k = 0; k < t.rows(); ++k) {
        species_of(t, k, "species", c);
        if (t.has_column("id")) {
            if (!seen.insert(t.number(k, "id")).second) t.fail(k, "id", "names a particle twice");
        }
        if (t.empty(k, "t_exit_s") != t.empty(k, "residence_s"))
            t.fail(k, "residence_s", "must be empty exactly when t_exit_s is (a particle still inside)");
        if (!t.empty(k, "t_exit_s") && t.number(k, "t_exit_s") < t.number(k, "t_insert_s"))
            t.fail(k, "t_exit_s", "is before t_insert_s");
    }
    return t;
}

model::ContactStatistics load_contact_stats(const std::string& path, const model::DemCase& c) {
    input::CsvTable t = input::CsvTable::load(path, "", io::max_dem_table_bytes);
    t.require_rows("rates per species, partner and bin of time since entry");
    t.check({text_column("species"),
             text_column("partner"),
             number_column("t_since_entry_lo_s", range::non_negative),
             text_column("t_since_entry_hi_s"),  // a number or inf: below
             number_column("exposure_particle_s", range::non_negative),
             number_column("events", range::count),
             number_column("rate_per_s", contact_rate, true),
             number_column("dA_*", range::non_negative, true)});
    model::ContactStatistics stats;
    for (const model::SpeciesSpec& s : c.species) stats.species.push_back(s.name);
    std::vector<bool> has_rates(c.species.size(), false);
    std::map<std::pair<int, int>, std::size_t> bins;  // binned rows so far per species and partner
    for (std::size_t k = 0; k < t.rows(); ++k) {
        model::ContactStatisticsRow r;
        r.species = species_of(t, k, "species", c);
        r.partner = partner_of(t, k, "partner", c);
        r.t_lo_s = t.number(k, "t_since_entry_lo_s");
        if (all_times_row(t, k)) {
            if (r.t_lo_s != 0.0) t.fail(k, "t_since_entry_lo_s", "must be 0 on the all-times row (t_since_entry_hi_s = inf)");
        } else {
            r.t_hi_s = t.number(k, "t_since_entry_hi_s", range::positive);
            if (!(r.t_hi_s > r.t_lo_s)) t.fail(k, "t_since_entry_hi_s", "must be above t_since_entry_lo_s");
            has_rates[r.species] = true;
        }
        r.exposure_particle_s = t.number(k, "exposure_particle_s");
        r.events = static_cast<long long>(t.number(k, "events"));
        r.rate_per_s = t.optional_number(k, "rate_per_s");
        if (!r.rate_per_s && r.exposure_particle_s > 0.0) t.fail(k, "rate_per_s", "is empty although exposure_particle_s > 0");
        if (!r.all_times()) {
            if (stats.bin_s == 0.0) stats.bin_s = r.t_hi_s - r.t_lo_s;  // one width for the whole file (> 0: hi > lo)
            std::size_t& n = bins[{r.species, r.partner}];
            if (std::abs((r.t_hi_s - r.t_lo_s) - stats.bin_s) > 1e-9 || std::abs(r.t_lo_s - n * stats.bin_s) > 1e-9)
                t.fail(k, "t_since_entry_lo_s",
                       fmt::format("bins must be of one width ({} s) and follow each other from 0", stats.bin_s));
            ++n;
        }
        std::array<double, 6> dA{};
        bool all_dA = true;  // the dA columns are optional (the reduced model draws dA from dA_distribution.csv)
        for (std::size_t q = 0; q < dA.size(); ++q) {
            const std::string& column = model::contact_stats_columns[7 + q];
            const auto v = t.has_column(column) ? t.optional_number(k, column) : std::nullopt;
            all_dA = all_dA && v.has_value();
            if (v) dA[q] = *v;
        }
        if (all_dA) r.dA_m2 = dA;
        stats.rows.push_back(r);
    }
    for (std::size_t s = 0; s < c.species.size(); ++s)
        if (!has_rates[s])
            throw InputError(path, "species", c.species[s].name,
                             "has no rate rows (a bin of time since entry with t_since_entry_hi_s < inf)");
    return stats;
}

input::CsvTable load_dA_distribution(const std::string& path, const model::DemCase& c) {
    input::CsvTable t = input::CsvTable::load(path, "", io::max_dem_table_bytes);
    t.check({text_column("species"),
             text_column("partner"),
             number_column("events", range::count),
             number_column("level", range::unit_interval),
             number_column("dA_m2", range::non_negative)});
    for (std::size_t k = 0; k < t.rows(); ++k) species_of(t, k, "species", c), partner_of(t, k, "partner", c);
    return t;
}

}  // namespace tribo::reduced
