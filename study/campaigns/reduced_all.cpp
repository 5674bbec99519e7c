#include "study/campaigns/reduced_all.h"
#include "input/dem_case.h"
#include "input/unpublished.h"
#include "model/dem_result_files.h"
#include "study/calibration/area_consistent_kappa_case.h"
#include "study/core/dem_case_match.h"
#include "study/core/samples.h"

#include "dem/charging/charging_setup.h"
#include "input/csv_formats.h"
#include "input/csv_table.h"
#include "model/input_error.h"
#include "reduced/dem_files.h"

#include <fmt/format.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress

namespace fs = std::filesystem;

namespace {
double summary_value(const std::string& dir, const std::string& key) {
    // Only the row asked for is read: other values may be nan (a mean over no particles).
    const std::string file = dir + "/" + std::string(model::summary_file);
    const input::CsvTable t = input::CsvTable::load(file);
    for (std::size_t k = 0; k < t.rows(); ++k)
        if (t.text(k, "key") == key) return t.number(k, "value", input::range::non_negative);
    throw InputError(file, key, "", "missing");
}

void mean_cv(const std::vector<double>& v, double& mean, double& cv) {
    mean = v.empty() ? 0.0 : gsl_stats_mean(v.data(), 1, v.size());
    cv = v.size() > 1 && mean != 0.0 ? gsl_stats_sd(v.data(), 1, v.size()) / mean : 0.0;
}

std::vector<std::string> set_names(const SampleSurrogate& s) {
    std::vector<std::string> names;
    for (const auto& set : s.prediction.sets) names.push_back(set.channel);
    return names;
}

std::string range_text(double lo, double hi) { return "[" + sci(std::min(lo, hi), 3) + ", " + sci(std::max(lo, hi), 3) + "]"; }
}  // namespace

SampleSurrogate reduce_sample(const model::DemCase& given, const std::string& dir, const input::CsvTable& experiments,
                              const ReducedAllOptions& o) {
    if (!given.charging.enabled) throw InputError(given.path, "charging", "", "the case has no [charging] section");
    // The case as the DEM run ran it (its declared inputs from a calibration in force), or an
    // InputError when the folder holds a run of another case.
    const model::DemCase c = case_of_dem_run(given, dir);
    SampleSurrogate s;
    s.c = c;
    s.dem_dir = dir;
    const auto channels = charging::load_channels(with_pp_area_ratios(c, input::case_library(c)));
    s.input = reduced::read_dem_statistics(dir, c);
    s.dem = reduced::read_dem_bulk(dir, c);
    s.experiment = find_experiment(experiments, c.name, condition_of(c));
    s.dem_wall_s = summary_value(dir, "wall_time_s");
    reduced::PredictionOptions po;
    po.replicates = o.replicates;
    po.seed = static_cast<std::uint64_t>(o.seed);
    po.record_tau_s = reduced::residence_grid(s.input, o.grid_points);
    s.prediction = reduced::predict_sample(s.input, channels, po);
    for (const auto& ch : channels) s.moments_bulk_C.push_back(reduced::exchange_moments(s.input, ch).bulk_C);
    std::vector<std::string> names;
    for (const auto& ch : channels) names.push_back(ch.name);
    if (o.interval_draws > 0 && reduced::are_corners(names))
        s.interval = reduced::prediction_interval(s.input, channels, o.interval_draws, static_cast<std::uint64_t>(o.seed) + 7919);

    // The DEM's particles (exit charges per channel, wall dA) and the surrogate's wall dA per particle.
    const input::CsvTable parts = reduced::load_particles(dir + "/" + std::string(model::particles_file), c);
    std::vector<double> dem_pw;
    for (std::size_t k = 0; k < parts.rows(); ++k) {
        if (parts.empty(k, "residence_s")) continue;
        DemParticle p;
        p.species = reduced::species_of(parts, k, "species", c);
        p.residence_s = parts.number(k, "residence_s");
        for (const auto& ch : s.dem.channels) p.exit_C.push_back(parts.number(k, "q_exit_" + ch + "_C"));  // set for every exit
        s.dem_particles.push_back(p);
        dem_pw.push_back(parts.number(k, "dA_pw_m2"));
    }
    const reduced::PopulationEvents ev = reduced::generate_population_events(s.input, po.seed);
    std::vector<double> pop_pw(s.input.feed_species.size(), 0.0);
    for (std::size_t k = 0; k < pop_pw.size(); ++k)
        for (std::size_t e = ev.wall_begin[k]; e < ev.wall_begin[k + 1]; ++e) pop_pw[k] += ev.wall_dA_m2[e];
    mean_cv(dem_pw, s.dem_pw_dA_mean, s.dem_pw_dA_cv);
    mean_cv(pop_pw, s.pop_pw_dA_mean, s.pop_pw_dA_cv);
    return s;
}

CsvRows bands_csv(const SampleSurrogate& s) {
    CsvRows t;
    t.comment = fmt::format("population balance of {}: charge versus time since entry per species and parameter set, "
                            "over the particles still inside ({} replicates pooled); SI units",
                            s.c.name, s.prediction.sets.empty() ? 0 : s.prediction.sets[0].bulk_C.size());
    t.columns = {"species", "set", "tau_s", "particles", "mean_C", "q05_C", "q25_C", "q50_C", "q75_C", "q95_C"};
    for (const auto& set : s.prediction.sets)
        for (std::size_t sp = 0; sp < set.bands.size(); ++sp) {
            const auto& b = set.bands[sp];
            for (std::size_t g = 0; g < b.tau_s.size(); ++g) {
                if (b.count[g] == 0) continue;
                std::vector<std::string> row = {s.c.species[sp].name, set.channel, fmt::format("{:.6e}", b.tau_s[g]),
                                                std::to_string(b.count[g]), fmt::format("{:.6e}", b.mean_C[g])};
                for (double q : b.quantile_C[g]) row.push_back(fmt::format("{:.6e}", q));
                t.rows.push_back(row);
            }
        }
    return t;
}

CsvRows exit_distribution_csv(const std::vector<SampleSurrogate>& samples) {
    CsvRows t;
    t.comment = "population balance: exit charge per particle, by sample, species and parameter set (replicates pooled); SI units";
    t.columns = {"sample", "species", "set", "mean_C", "q05_C", "q25_C", "q50_C", "q75_C", "q95_C"};
    for (const auto& s : samples)
        for (const auto& set : s.prediction.sets)
            for (std::size_t sp = 0; sp < s.c.species.size(); ++sp) {
                std::vector<std::string> row = {s.c.name, s.c.species[sp].name, set.channel, fmt::format("{:.6e}", set.exit_mean_C[sp])};
                for (double q : set.exit_quantile_C[sp]) row.push_back(fmt::format("{:.6e}", q));
                t.rows.push_back(row);
            }
    return t;
}

namespace {

// Per-particle charge change of each single-species, single-size sample, by material and radius
// (min, avg, max sets), for the predictor.
using SsssChange = std::map<std::pair<std::string, double>, std::array<double, 3>>;

// The surrogate's largest misfits against the DEM, for the notes.
struct Misfit {
    std::string row;       // the sample/set row of the largest |z|
    double z = 0.0;        // (population - DEM) / sigma there
    double moment = 0.0;   // the largest relative difference of the moment equations from the Monte Carlo mean
};

// Every sample reduced, with its rows of the surrogate, interval and assumption tables.
void reduce_samples(const ReducedAllOptions& o, const std::vector<std::string>& files, const input::CsvTable& exp,
                    ReducedAllResult& out, SsssChange& change, Misfit& misfit) {
    Table& t = out.surrogate;
    t.title = fmt::format("Population balance (mean +- SE over {} seeds) against the DEM, bulk charge at the exit [C]", o.replicates);
    const Format e6 = spec_format("{:.6e}");
    t.columns = {Column("sample", "sample"),
                 Column("set", "set"),
                 Column("", "population [C]").text_only(),
                 Column("population_mean_C", "", e6).csv_only(),
                 Column("population_se_C", "", e6).csv_only(),
                 Column("moments_C", "moments [C]", e6, sci_format(3)),
                 Column("dem_C", "DEM [C]", e6, sci_format(3)),
                 Column("", "(pop - DEM)/sigma", Format{}, fixed_format(1)).text_only(),
                 Column("", "experiment [C]").text_only(),
                 Column("experiment_C", "", e6).csv_only(),
                 Column("experiment_ci95_C", "", e6).csv_only()};
    Table& iv = out.interval;
    iv.title = "Prediction interval of the population balance with the parameters drawn within their 95% confidence intervals";
    iv.columns = {Column("sample", "sample"),
                  Column("", "min-max corners [C]").text_only(),
                  Column("", "95% prediction interval [C]").text_only(),
                  Column("interval_low_C", "", e6).csv_only(),
                  Column("interval_median_C", "median [C]", e6, sci_format(3)),
                  Column("interval_high_C", "", e6).csv_only(),
                  Column("", "experiment [C]").text_only(),
                  Column("", "avg inside").text_only(),
                  Column("draws", "").csv_only()};
    Table& as = out.assumptions;
    as.title = "Assumption check: particle-wall dA summed over a particle's residence, DEM against the surrogate";
    as.columns = {Column("sample", "sample"),
                  Column("dem_mean_m2", "DEM mean [m^2]", e6, sci_format(3)),
                  Column("population_mean_m2", "surrogate mean [m^2]", e6, sci_format(3)),
                  Column("", "ratio", Format{}, fixed_format(3)).text_only(),
                  Column("dem_cv", "DEM CV", spec_format("{:.4f}"), fixed_format(2)),
                  Column("population_cv", "surrogate CV", spec_format("{:.4f}"), fixed_format(2)),
                  Column("", "CV ratio", Format{}, fixed_format(2)).text_only()};
    for (const std::string& f : files) {
        const model::DemCase c = input::load_dem_case(f);
        const std::string dir = o.dem_dir + "/" + sample_folder_name(c);
        SampleSurrogate s = reduce_sample(c, dir, exp, o);
        const Experiment& e = s.experiment;
        const std::string e_text = e.has ? sci(e.value_C, 3) + " +- " + sci(e.ci95_C, 1) : "not published";
        for (std::size_t ch = 0; ch < s.prediction.sets.size(); ++ch) {
            const auto& set = s.prediction.sets[ch];
            const double d = s.dem.of(set.channel);
            // The DEM value is one run: compare with the surrogate's error and one run's spread.
            const double sigma = std::hypot(set.bulk_se_C, set.bulk_sd_C);
            const double z = sigma > 0 ? (set.bulk_mean_C - d) / sigma : 0.0;
            out.rows_beyond_3sigma += std::abs(z) > 3.0;
            out.rows_beyond_3se += set.bulk_se_C > 0 && std::abs(set.bulk_mean_C - d) > 3.0 * set.bulk_se_C;
            out.rows_smaller += std::abs(set.bulk_mean_C) < std::abs(d);
            ++out.rows;
            if (std::abs(z) > std::abs(misfit.z)) misfit.z = z, misfit.row = c.name + " " + set.channel;
            const double mom = s.moments_bulk_C.at(ch);
            if (set.bulk_mean_C != 0.0) misfit.moment = std::max(misfit.moment, std::abs(mom - set.bulk_mean_C) / std::abs(set.bulk_mean_C));
            t.add({c.name, set.channel, sci(set.bulk_mean_C, 3) + " +- " + sci(set.bulk_se_C, 1), set.bulk_mean_C, set.bulk_se_C,
                   mom, d, z, e_text, e.has ? Cell(e.value_C) : Cell(), e.has ? Cell(e.ci95_C) : Cell()});
            if (c.species.size() == 1 && ch < 3 && reduced::are_corners(set_names(s))) {
                const auto& sp = c.species[0];
                change[{sp.material, sp.radius_m}][ch] = d / sp.count - sp.initial_charge_C;
            }
        }
        if (s.interval.draws > 0) {
            const auto& sets = s.prediction.sets;
            const bool in = e.inside(s.interval.low_C, s.interval.high_C);
            if (e.has) ++out.interval_with_experiment, out.interval_inside += in;
            iv.add({c.name, range_text(sets.front().bulk_mean_C, sets.back().bulk_mean_C),
                    range_text(s.interval.low_C, s.interval.high_C), s.interval.low_C, s.interval.median_C, s.interval.high_C,
                    e_text, e.has ? (in ? "yes" : "no") : "-", s.interval.draws});
        }
        as.add({c.name, s.dem_pw_dA_mean, s.pop_pw_dA_mean, s.pop_pw_dA_mean / s.dem_pw_dA_mean, s.dem_pw_dA_cv, s.pop_pw_dA_cv,
                s.pop_pw_dA_cv / s.dem_pw_dA_cv});
        out.samples.push_back(std::move(s));
    }
}

// The notes under the surrogate, interval and assumption tables.
void add_sample_notes(const ReducedAllOptions& o, const Misfit& misfit, ReducedAllResult& out) {
    Table& t = out.surrogate;
    Table& iv = out.interval;
    Table& as = out.assumptions;
    t.notes.push_back(fmt::format(
        "{} of {} sample/set rows differ from the DEM by more than 3 sigma (largest: {}, {:+.1f} sigma), sigma = sqrt(SE^2 + "
        "SD^2): the surrogate's Monte Carlo standard error and the spread of one replicate, since the DEM value is one run. "
        "Against the SE alone: {} of {}. The comparison is in-sample: the surrogate is driven by that same run's statistics.",
        out.rows_beyond_3sigma, out.rows, misfit.row, misfit.z, out.rows_beyond_3se, out.rows));
    t.notes.push_back(fmt::format("Moment equations (mean field with exchanges, CVODE; steady feeding): within {:.1f}% of the "
                                  "Monte Carlo mean in every row.",
                                  100.0 * misfit.moment));
    t.notes.push_back("The surrogate takes the DEM's rates per bin of time since entry, draws dA from the DEM's pooled "
                      "distribution per kind of event, and picks partners at random among the co-resident particles, whatever "
                      "their age. It leaves out the near field, which the DEM includes, and the DEM's correlations between "
                      "events: see the assumption check.");
    iv.notes.push_back(fmt::format("{} draws per sample, each parameter from a split normal fitted to its 95% CI (independent "
                                   "parameters: the paper gives no covariances), new event seeds per draw. Experimental average "
                                   "inside the interval: {} of {}.",
                                   o.interval_draws, out.interval_inside, out.interval_with_experiment));
    std::vector<double> cv_ratio;
    for (const auto& smp : out.samples) cv_ratio.push_back(smp.pop_pw_dA_cv / smp.dem_pw_dA_cv);
    std::sort(cv_ratio.begin(), cv_ratio.end());
    as.notes.push_back(fmt::format(
        "The surrogate reproduces the mean wall dA per particle by construction (rates x dA x residence), so the mean ratio "
        "checks the bookkeeping. The spread does not follow: the CV ratio (surrogate / DEM) runs from {:.2f} to {:.2f}. "
        "A ratio above 1 means the DEM's particles are more alike than independent Poisson events with independently drawn "
        "residence times make them: in the DEM every particle meets the baffle edge, the faces and the tube in a similar "
        "sequence, and a long stay comes with many contacts. {} Alone, that would make the surrogate charge less than the "
        "DEM (a wall contact relaxes charge as 1 - e^(-kappa dA/S), concave in dA, so more spread means less mean charge); it "
        "charges less in {} of {} rows, {}",
        cv_ratio.front(), cv_ratio.back(),
        cv_ratio.front() > 1.1 ? "On every sample the DEM's particles are more alike: independence is the assumption that breaks."
                               : "Not on every sample.",
        out.rows_smaller, out.rows,
        2 * out.rows_smaller > out.rows ? "consistent with it."
                                        : "so other simplifications (partners of any age, pooled dA) move the bulk charge as much; "
                                          "the net differences stay within the uncertainties above."));
}

// Linear-combination predictor (Section 5.2): count x (q0 + per-particle change of the SSSS run),
// for every mixture of cases/samples and the five-part mixture.
void add_predictor(const ReducedAllOptions& o, const std::vector<std::string>& files, const input::CsvTable& exp,
                   const SsssChange& change, ReducedAllResult& out) {
    Table& p = out.predictor;
    p.title = "Linear-combination predictor (Section 5.2) from the DEM's SSSS results, against Table 9";
    const Format e6 = spec_format("{:.6e}");
    // Text: the range's ends (low_C, high_C); CSV: the three sets' predictions.
    p.columns = {Column("mixture", "mixture"),
                 Column("", "predicted min [C]", Format{}, sci_format(3)).text_only(),
                 Column("", "predicted max [C]", Format{}, sci_format(3)).text_only(),
                 Column("predicted_min_C", "", e6).csv_only(),
                 Column("predicted_avg_C", "", e6).csv_only(),
                 Column("predicted_max_C", "", e6).csv_only(),
                 Column("", "experiment [C]").text_only(),
                 Column("experiment_C", "", e6).csv_only(),
                 Column("experiment_ci95_C", "", e6).csv_only(),
                 Column("", "avg inside").text_only(),
                 Column("", "CI intersects").text_only()};
    std::vector<std::string> mixtures = files;
    mixtures.push_back((fs::path(o.cases_dir) / "predictor" / "five-part.toml").string());
    for (const std::string& f : mixtures) {
        const model::DemCase c = input::load_dem_case(f);
        if (c.species.size() < 2 && c.name.rfind("ssms", 0) != 0) continue;  // SSSS: the inputs themselves
        std::vector<reduced::PredictorTerm> terms;
        bool ok = true;
        for (const auto& s : c.species) {
            auto it = change.find({s.material, s.radius_m});
            if (it == change.end()) {
                ok = false;
                break;
            }
            reduced::PredictorTerm term;
            term.species = s.name;
            term.count = s.count;
            term.initial_charge_C = s.initial_charge_C;
            for (int k = 0; k < 3; ++k) term.charge_change_C[k] = it->second[k];
            terms.push_back(term);
        }
        if (!ok) continue;
        MixturePrediction m{c.name, reduced::predict_bulk_charge(terms), find_experiment(exp, c.name)};
        const Experiment& e = m.experiment;
        const bool in = e.inside(m.prediction.low_C(), m.prediction.high_C());
        const bool x = e.intersects(m.prediction.low_C(), m.prediction.high_C());
        if (e.has) ++out.mixtures_with_experiment, out.mixtures_inside += in, out.mixtures_intersect += x;
        p.add({c.name, m.prediction.low_C(), m.prediction.high_C(), m.prediction.bulk_C[0], m.prediction.bulk_C[1],
               m.prediction.bulk_C[2], e.has ? sci(e.value_C, 3) + " +- " + sci(e.ci95_C, 1) : "no published number",
               e.has ? Cell(e.value_C) : Cell(), e.has ? Cell(e.ci95_C) : Cell(), e.has ? (in ? "yes" : "no") : "-",
               e.has ? (x ? "yes" : "no") : "-"});
        out.mixtures.push_back(std::move(m));
    }
    p.notes.push_back(fmt::format("Mixtures with a published number: {}. Experimental average inside the predicted range: "
                                  "{} of {}; experimental CI intersecting it: {} of {} (the paper: its predicted ranges "
                                  "intersect the experiments for all eight).",
                                  out.mixtures_with_experiment, out.mixtures_inside, out.mixtures_with_experiment,
                                  out.mixtures_intersect, out.mixtures_with_experiment));
}

}  // namespace

ReducedAllResult reduced_all(const ReducedAllOptions& o) {
    const input::CsvTable exp = input::load_experiments(o.cases_dir + "/paper/experiments.csv");
    const std::vector<std::string> files = sample_case_files(o.cases_dir);
    ReducedAllResult out;
    SsssChange change;
    Misfit misfit;
    reduce_samples(o, files, exp, out, change, misfit);
    add_sample_notes(o, misfit, out);
    add_predictor(o, files, exp, change, out);
    return out;
}

}  // namespace tribo::study
