#include "app/reduced_all.h"

#include "cases/csv_table.h"
#include "cases/input_error.h"
#include "dem/charging/charging_setup.h"
#include "reduced/dem_statistics.h"
#include "reduced/predictor.h"

#include <fmt/format.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>

namespace tribo::app {

namespace fs = std::filesystem;

namespace {
struct Experiment {
    bool has = false;
    double value = 0.0, ci = 0.0;
};
Experiment experiment_of(const cases::CsvTable& exp, const std::string& id) {
    Experiment e;
    for (std::size_t k = 0; k < exp.rows(); ++k)
        if (exp.text(k, "case_id") == id && exp.text(k, "condition") == "baffle")
            e = {true, exp.number(k, "bulk_charge_C"), exp.number(k, "ci95_C")};
    return e;
}
double summary_value(const std::string& dir, const std::string& key) {
    const cases::CsvTable t = cases::CsvTable::load(dir + "/summary.csv");
    for (std::size_t k = 0; k < t.rows(); ++k)
        if (t.text(k, "key") == key) return t.number(k, "value");
    throw InputError(dir + "/summary.csv", key, "", "missing");
}
}  // namespace

ReducedAllResult reduced_all(const std::string& cases_dir, const std::string& dem_dir, int replicates, long seed) {
    const cases::CsvTable exp = cases::CsvTable::load(cases_dir + "/paper/experiments.csv");
    std::vector<std::string> files;
    for (const auto& f : fs::directory_iterator(fs::path(cases_dir) / "samples"))
        if (f.path().extension() == ".toml") files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    ReducedAllResult out;
    Table& t = out.surrogate;
    t.title = fmt::format("Population balance (mean +- SE over {} seeds) against the DEM, bulk charge at the exit [C]", replicates);
    t.text.header = {"sample", "set", "population [C]", "DEM [C]", "(pop - DEM)/SE", "experiment [C]"};
    t.csv.columns = {"sample", "set", "population_mean_C", "population_se_C", "dem_C"};
    // Per-particle charge change of each single species, single size sample (for the predictor).
    std::map<std::pair<std::string, double>, std::array<double, 3>> change;
    int beyond = 0, rows = 0;
    for (const std::string& f : files) {
        const cases::DemCase c = cases::load_dem_case(f);
        const std::string dir = dem_dir + "/" + c.name + "-baffle";
        const auto channels = charging::load_channels(c);
        const reduced::PopulationInput in = reduced::read_dem_statistics(dir, c);
        const reduced::DemBulk dem = reduced::read_dem_bulk(dir);
        const Experiment e = experiment_of(exp, c.name);
        out.dem_wall_s += summary_value(dir, "wall_time_s");
        ++out.samples;
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t ch = 0; ch < channels.size(); ++ch) {
            std::vector<double> bulk;
            for (int r = 0; r < replicates; ++r) {
                double sum = 0.0;
                for (double q : reduced::run_population(in, channels[ch], static_cast<std::uint64_t>(seed + r)).exit_charge_C) sum += q;
                bulk.push_back(sum);
            }
            const double mean = gsl_stats_mean(bulk.data(), 1, bulk.size());
            const double se = gsl_stats_sd(bulk.data(), 1, bulk.size()) / std::sqrt(double(bulk.size()));
            const double d = dem.bulk_exit_C.at(ch);
            const double z = se > 0 ? (mean - d) / se : 0.0;
            beyond += std::abs(z) > 3.0;
            ++rows;
            t.text.rows.push_back({c.name, channels[ch].name, sci(mean, 3) + " +- " + sci(se, 1), sci(d, 3), fixed(z, 1),
                                   e.has ? sci(e.value, 3) + " +- " + sci(e.ci, 1) : "not published"});
            t.csv.rows.push_back({c.name, channels[ch].name, fmt::format("{:.6e}", mean), fmt::format("{:.6e}", se),
                                  fmt::format("{:.6e}", d)});
            if (c.species.size() == 1) {
                const auto& s = c.species[0];
                change[{s.material, s.radius_m}][ch] = d / s.count - channels[ch].species[0].initial_charge;
            }
        }
        out.surrogate_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / replicates;
    }
    t.notes.push_back(fmt::format("{} of {} sample/set rows differ from the DEM by more than 3 standard errors. The "
                                  "population balance takes the DEM's rates per bin of time since entry and picks partners "
                                  "among co-resident particles; it does not carry the near field, which the DEM includes "
                                  "(its effect on the bulk charge is below 0.1%).",
                                  beyond, rows));

    // Linear-combination predictor (Section 5.2): count x (q0 + per-particle change of the SSSS run).
    Table& p = out.predictor;
    p.title = "Linear-combination predictor (Section 5.2) from the DEM's SSSS results, against Table 9";
    p.text.header = {"mixture", "predicted min [C]", "predicted max [C]", "experiment [C]", "avg inside", "CI intersects"};
    p.csv.columns = {"mixture", "predicted_min_C", "predicted_avg_C", "predicted_max_C", "experiment_C", "experiment_ci95_C"};
    std::vector<std::string> mixtures = files;
    mixtures.push_back((fs::path(cases_dir) / "predictor" / "five-part.toml").string());
    int n = 0, inside = 0, cross = 0;
    for (const std::string& f : mixtures) {
        const cases::DemCase c = cases::load_dem_case(f);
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
        const reduced::Prediction pr = reduced::predict_bulk_charge(terms);
        const Experiment e = experiment_of(exp, c.name);
        const bool in = e.has && e.value >= pr.low_C() && e.value <= pr.high_C();
        const bool x = e.has && e.value + e.ci >= pr.low_C() && e.value - e.ci <= pr.high_C();
        if (e.has) ++n, inside += in, cross += x;
        p.text.rows.push_back({c.name, sci(pr.low_C(), 3), sci(pr.high_C(), 3),
                               e.has ? sci(e.value, 3) + " +- " + sci(e.ci, 1) : "no published number",
                               e.has ? (in ? "yes" : "no") : "-", e.has ? (x ? "yes" : "no") : "-"});
        p.csv.rows.push_back({c.name, fmt::format("{:.6e}", pr.bulk_C[0]), fmt::format("{:.6e}", pr.bulk_C[1]),
                              fmt::format("{:.6e}", pr.bulk_C[2]), e.has ? fmt::format("{:.6e}", e.value) : "",
                              e.has ? fmt::format("{:.6e}", e.ci) : ""});
    }
    p.notes.push_back(fmt::format("Mixtures with a published number: {}. Experimental average inside the predicted range: "
                                  "{} of {}; experimental CI intersecting it: {} of {} (the paper: its predicted ranges "
                                  "intersect the experiments for all eight).",
                                  n, inside, n, cross, n));
    return out;
}

}  // namespace tribo::app
