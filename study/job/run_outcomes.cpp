#include "study/job/run_outcomes.h"

#include "input/csv_table.h"
#include "input/unpublished.h"
#include "model/dem_result_files.h"
#include "model/input_error.h"
#include "reduced/dem_files.h"
#include "study/job/dem_job.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

namespace tribo::study {

namespace {
// The case's part of the records: species and the mass of one particle of each.
RunRecords case_records(const model::DemCase& c) {
    const input::MaterialLibrary lib = input::case_library(c);  // the declared inputs in force
    RunRecords out;
    for (const model::SpeciesSpec& s : c.species) {
        out.species.push_back(s.name);
        const double r = s.radius_m;
        out.species_mass_kg.push_back(lib.material(s.material).density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r);
    }
    return out;
}
}  // namespace

RunRecords records_of(const model::DemCase& c, const DemJobResult& r) {
    RunRecords out = case_records(c);
    for (const ChargeResult& ch : r.charges) out.channels.push_back(ch.channel);
    for (std::size_t k = 0; k < r.run.particles.size(); ++k) {
        const engine::ParticleStats& p = r.run.particles[k];
        RunRecords::Particle q{p.species, p.t_exit, {}};
        for (const ChargeResult& ch : r.charges) q.exit_charge_C.push_back(ch.exit_C[k]);  // by position in run.particles
        out.particles.push_back(std::move(q));
    }
    out.holdup = r.run.holdup;
    out.clogged = r.run.clogged;
    out.incomplete = r.summary.incomplete;
    return out;
}

RunRecords records_from_folder(const model::DemCase& c, const std::string& dir) {
    const std::filesystem::path d(dir);
    RunRecords out = case_records(c);
    if (c.charging.enabled) out.channels = c.charging.channels;
    const input::CsvTable p = reduced::load_particles((d / model::particles_file).string(), c);
    for (std::size_t k = 0; k < p.rows(); ++k) {
        RunRecords::Particle q{reduced::species_of(p, k, "species", c), p.empty(k, "t_exit_s") ? -1.0 : p.number(k, "t_exit_s"), {}};
        for (const std::string& ch : out.channels)
            q.exit_charge_C.push_back(p.optional_number(k, "q_exit_" + ch + "_C").value_or(no_value));
        out.particles.push_back(std::move(q));
    }
    const input::CsvTable h = input::CsvTable::load((d / "holdup.csv").string());
    for (std::size_t k = 0; k < h.rows(); ++k)
        out.holdup.push_back({h.number(k, "t_s", input::range::non_negative), static_cast<int>(h.count(k, "particles"))});
    // summary.csv's key,value rows: the counts and flags that make run::incomplete_reason's sentence.
    const input::CsvTable s = input::CsvTable::load((d / model::summary_file).string());
    auto count = [&](const std::string& key) -> long long {
        for (std::size_t k = 0; k < s.rows(); ++k)
            if (s.text(k, "key") == key) return s.count(k, "value");
        throw InputError(s.path(), key, "", "missing: a run's summary.csv always has this row");
    };
    run::RunResult r;
    r.total = static_cast<int>(c.total_particles());
    r.inserted = static_cast<int>(count("particles_inserted"));
    r.exited = static_cast<int>(count("particles_exited"));
    r.escaped = static_cast<int>(count("particles_escaped"));
    r.clogged = count("clogged") != 0;
    r.time_limit_reached = count("time_limit_reached") != 0;
    r.interrupted = count("interrupted") != 0;
    out.clogged = r.clogged;
    out.incomplete = run::incomplete_reason(r);
    return out;
}

Spread spread_of(const std::vector<double>& x) {
    const numerics::MeanCI m = numerics::mean_ci95(x);
    return {m.mean, m.stddev, m.n};
}

double distribution_overlap(std::vector<double> a, std::vector<double> b) {
    if (a.empty() || b.empty()) return no_value;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    // Walk both sorted samples; after all values equal to x are taken, |F_a(x) - F_b(x)| is a
    // candidate for the supremum (the distribution functions are steps at the sample values).
    std::size_t i = 0, j = 0;
    double d = 0.0;
    const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
    while (i < a.size() || j < b.size()) {
        const double x = j == b.size() ? a[i] : i == a.size() ? b[j] : std::min(a[i], b[j]);
        while (i < a.size() && a[i] == x) ++i;
        while (j < b.size() && b[j] == x) ++j;
        d = std::max(d, std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
    }
    return 1.0 - d;
}

SteadyWindow steady_window(std::vector<double> t) {
    SteadyWindow w;
    if (t.size() < 3) return w;
    std::sort(t.begin(), t.end());
    const std::size_t k = t.size() / 10, i = k, j = t.size() - 1 - k;
    w.from_s = t[i];
    w.to_s = t[j];
    w.exits = static_cast<int>(j - i);
    return w;
}

RunOutcomes run_outcomes(const RunRecords& r) {
    RunOutcomes o;
    o.species = r.species;
    o.clogged = r.clogged;
    o.incomplete = r.incomplete;
    const std::size_t n_species = r.species.size();
    std::vector<std::pair<double, double>> exits;  // (t_exit, mass)
    for (const RunRecords::Particle& p : r.particles)
        if (p.t_exit_s >= 0.0) exits.push_back({p.t_exit_s, r.species_mass_kg[static_cast<std::size_t>(p.species)]});
    o.exited = static_cast<int>(exits.size());
    std::sort(exits.begin(), exits.end());
    std::vector<double> times;
    for (const auto& e : exits) times.push_back(e.first);
    o.steady = steady_window(times);
    if (o.steady.exits > 0 && o.steady.to_s > o.steady.from_s) {
        const double span = o.steady.to_s - o.steady.from_s;
        const std::size_t i = exits.size() / 10, j = exits.size() - 1 - i;
        double mass = 0.0;
        for (std::size_t k = i + 1; k <= j; ++k) mass += exits[k].second;
        o.throughput_per_s = o.steady.exits / span;
        o.throughput_kg_h = mass / span * 3600.0;
        double sum = 0.0;
        int n = 0;
        for (const run::HoldupSample& h : r.holdup)
            if (h.t_s >= o.steady.from_s && h.t_s <= o.steady.to_s) {
                sum += h.particles;
                ++n;
            }
        if (n > 0) o.holdup = sum / n;
    }
    for (std::size_t ch = 0; ch < r.channels.size(); ++ch) {
        ChargeOutcome c;
        c.channel = r.channels[ch];
        std::vector<double> q, qm;
        std::vector<std::vector<double>> sq(n_species), sqm(n_species);
        for (const RunRecords::Particle& p : r.particles) {
            if (p.t_exit_s < 0.0 || !std::isfinite(p.exit_charge_C[ch])) continue;
            const auto s = static_cast<std::size_t>(p.species);
            const double charge = p.exit_charge_C[ch], ratio = charge / r.species_mass_kg[s];
            c.bulk_charge_C += charge;
            q.push_back(charge);
            qm.push_back(ratio);
            sq[s].push_back(charge);
            sqm[s].push_back(ratio);
        }
        c.charge_C = spread_of(q);
        c.charge_to_mass_C_kg = spread_of(qm);
        for (std::size_t s = 0; s < n_species; ++s) {
            c.species_charge_C.push_back(spread_of(sq[s]));
            c.species_charge_to_mass_C_kg.push_back(spread_of(sqm[s]));
        }
        if (n_species == 2 && !sqm[0].empty() && !sqm[1].empty()) {
            c.charge_to_mass_contrast_C_kg = c.species_charge_to_mass_C_kg[0].mean - c.species_charge_to_mass_C_kg[1].mean;
            c.charge_to_mass_overlap = distribution_overlap(sqm[0], sqm[1]);
        }
        o.charges.push_back(std::move(c));
    }
    return o;
}

std::string outcome_token(const std::string& name) {
    std::string t;
    for (char ch : name) {
        const auto u = static_cast<unsigned char>(ch);
        t += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : '_';
    }
    return t;
}

std::vector<OutcomeValue> outcome_values(const RunOutcomes& o) {
    std::vector<OutcomeValue> v;
    for (const ChargeOutcome& c : o.charges) {
        const std::string p = outcome_token(c.channel) + "_";
        v.push_back({p + "bulk_charge", "C", c.bulk_charge_C});
        v.push_back({p + "mean_charge", "C", c.charge_C.mean});
        v.push_back({p + "charge_sd", "C", c.charge_C.sd});
        v.push_back({p + "mean_charge_to_mass", "C_kg", c.charge_to_mass_C_kg.mean});
        v.push_back({p + "charge_to_mass_sd", "C_kg", c.charge_to_mass_C_kg.sd});
        for (std::size_t s = 0; s < o.species.size(); ++s) {
            const std::string ps = p + outcome_token(o.species[s]) + "_";
            v.push_back({ps + "mean_charge", "C", c.species_charge_C[s].mean});
            v.push_back({ps + "charge_sd", "C", c.species_charge_C[s].sd});
            v.push_back({ps + "mean_charge_to_mass", "C_kg", c.species_charge_to_mass_C_kg[s].mean});
            v.push_back({ps + "charge_to_mass_sd", "C_kg", c.species_charge_to_mass_C_kg[s].sd});
        }
        if (o.species.size() == 2) {
            v.push_back({p + "charge_to_mass_contrast", "C_kg", c.charge_to_mass_contrast_C_kg});
            v.push_back({p + "charge_to_mass_overlap", "1", c.charge_to_mass_overlap});
        }
    }
    v.push_back({"throughput", "per_s", o.throughput_per_s});
    v.push_back({"mass_throughput", "kg_h", o.throughput_kg_h});
    v.push_back({"holdup", "1", o.holdup});
    return v;
}

numerics::MeanCI ReplicateOutcomes::of(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return stats[k];
    return numerics::mean_ci95({});
}

ReplicateOutcomes aggregate_replicates(const std::vector<RunOutcomes>& runs) {
    ReplicateOutcomes a;
    a.runs = static_cast<int>(runs.size());
    std::map<std::string, std::vector<double>> values;  // by name, over complete runs with a finite value
    for (const RunOutcomes& r : runs) {
        a.clogged += r.clogged ? 1 : 0;
        for (const OutcomeValue& v : outcome_values(r)) {
            if (std::find(a.names.begin(), a.names.end(), v.name) == a.names.end()) {
                a.names.push_back(v.name);
                a.units.push_back(v.unit);
            }
            if (r.complete() && std::isfinite(v.value)) values[v.name].push_back(v.value);
        }
        a.complete += r.complete() ? 1 : 0;
    }
    if (a.runs > 0) a.clog_fraction = static_cast<double>(a.clogged) / a.runs;
    for (const std::string& n : a.names) a.stats.push_back(numerics::mean_ci95(values[n]));
    return a;
}

}  // namespace tribo::study
