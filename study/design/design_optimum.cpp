#include "study/design/design_optimum.h"

#include "numerics/sobol_design.h"
#include "numerics/surface/constrained_optimum.h"
#include "numerics/surface/pareto.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

namespace tribo::study {

namespace {

std::vector<double> as_vector(const Eigen::VectorXd& u) { return {u.data(), u.data() + u.size()}; }

// The discrete variables' level combinations, as fixed unit coordinates (a level's unit value,
// design_point.h), at most `cap` of them (a study with more enumerates the first `cap`).
std::vector<std::vector<numerics::FixedCoordinate>> discrete_combinations(const model::DesignSpec& s, std::size_t cap = 256) {
    std::vector<std::vector<numerics::FixedCoordinate>> combos{{}};
    for (std::size_t i = 0; i < s.variables.size(); ++i) {
        const auto& v = s.variables[i];
        std::vector<double> units;
        if (v.kind == model::VariableKind::integer)
            for (double l = v.min; l <= v.max; l += 1.0) units.push_back((l - v.min) / (v.max - v.min));
        else if (v.kind == model::VariableKind::choice)
            for (std::size_t k = 0; k < v.values.size(); ++k) units.push_back(static_cast<double>(k) / (v.values.size() - 1));
        else
            continue;
        std::vector<std::vector<numerics::FixedCoordinate>> next;
        for (const auto& c : combos)
            for (const double u : units) {
                if (next.size() >= cap) break;
                auto d = c;
                d.push_back({static_cast<int>(i), u});
                next.push_back(d);
            }
        combos = next;
    }
    return combos;
}

// The constraints at a unit point, each <= 0 where satisfied.
std::vector<std::function<double(const std::vector<double>&)>> constraints_of(const model::DesignSpec& s, const model::DemCase& base,
                                                                               const std::map<std::string, OutcomeSurface>& surfaces,
                                                                               const OutcomeSurface& clog) {
    std::vector<std::function<double(const std::vector<double>&)>> g;
    for (const auto& c : s.constraints) {
        const OutcomeSurface* f = &surfaces.at(c.outcome);
        const double sign = c.at_least ? -1.0 : 1.0, bound = c.bound;
        g.push_back([f, sign, bound](const std::vector<double>& u) { return sign * (f->predict(u).mean - bound); });
    }
    if (s.no_clogging && clog.surface)
        g.push_back([&clog](const std::vector<double>& u) { return clog.predict(u).mean - max_clog_fraction; });
    if (s.min_tube_to_particle_diameter > 0.0) {
        double largest = 0.0;
        for (const auto& sp : base.species) largest = std::max(largest, 2.0 * sp.radius_m);
        const double k = s.min_tube_to_particle_diameter, fixed_bore = base.charger.tube_inner_diameter_m;
        g.push_back([&s, largest, k, fixed_bore](const std::vector<double>& u) {
            const DesignPoint p = point_at(s, u);
            const auto it = p.find("tube_inner_diameter_mm");
            return k - (it == p.end() ? fixed_bore : it->second) / largest;
        });
    }
    return g;
}

double sense(const model::DesignObjective& o) { return o.maximise ? 1.0 : -1.0; }

}  // namespace

std::vector<Candidate> propose_designs(const model::DesignSpec& s, const model::DemCase& base,
                                       const std::map<std::string, OutcomeSurface>& surfaces, const OutcomeSurface& clog) {
    const OutcomeSurface& obj = surfaces.at(s.objectives.front().outcome);
    const double sgn = sense(s.objectives.front());
    const auto g = constraints_of(s, base, surfaces, clog);
    std::vector<Candidate> out;
    std::set<std::vector<double>> seen;
    for (const auto& fixed : discrete_combinations(s)) {
        numerics::ConstrainedProblem pb;
        pb.dimension = static_cast<int>(s.variables.size());
        pb.objective = [&](const Eigen::VectorXd& u) { return sgn * obj.predict(as_vector(u)).mean; };
        for (const auto& gi : g) pb.constraints.push_back([gi](const Eigen::VectorXd& u) { return gi(as_vector(u)); });
        pb.fixed = fixed;
        Eigen::VectorXd x;
        if (fixed.size() == s.variables.size()) {  // every variable discrete: the combination itself
            x.resize(pb.dimension);
            for (const auto& f : fixed) x(f.index) = f.value;
            if (std::any_of(g.begin(), g.end(), [&](const auto& gi) { return gi(as_vector(x)) > 0.0; })) continue;
        } else {
            numerics::ConstrainedOptions o;
            o.seed = static_cast<int>(s.seed % 100000);
            const numerics::ConstrainedOptimum best = numerics::maximise_constrained(pb, o);
            if (!best.feasible) continue;
            x = best.x;
        }
        Candidate c;
        c.values = point_at(s, as_vector(x));
        c.unit = unit_of(s, c.values);
        if (!seen.insert(c.unit).second) continue;
        const auto pr = obj.predict(c.unit);
        c.predicted = pr.mean;
        c.predicted_sd = std::sqrt(pr.variance);
        c.predicted_clog = clog.surface ? clog.predict(c.unit).mean : 0.0;
        out.push_back(c);
    }
    std::sort(out.begin(), out.end(), [sgn](const Candidate& a, const Candidate& b) { return sgn * a.predicted > sgn * b.predicted; });
    return out;
}

std::vector<FrontPoint> predicted_front(const model::DesignSpec& s, const model::DemCase& base,
                                        const std::map<std::string, OutcomeSurface>& surfaces, const OutcomeSurface& clog, int n) {
    if (s.objectives.size() < 2) return {};
    const OutcomeSurface &a = surfaces.at(s.objectives[0].outcome), &b = surfaces.at(s.objectives[1].outcome);
    const auto g = constraints_of(s, base, surfaces, clog);
    std::vector<FrontPoint> pts;
    std::set<std::vector<double>> seen;
    for (const auto& u0 : numerics::sobol_design(static_cast<int>(s.variables.size()), n, static_cast<int>(s.seed % 100000) + 1)) {
        const DesignPoint p = point_at(s, u0);
        const std::vector<double> u = unit_of(s, p);
        if (!seen.insert(u).second) continue;
        if (std::any_of(g.begin(), g.end(), [&](const auto& gi) { return gi(u) > 0.0; })) continue;
        const auto pa = a.predict(u), pb = b.predict(u);
        pts.push_back({p, pa.mean, std::sqrt(pa.variance), pb.mean, std::sqrt(pb.variance)});
    }
    std::vector<double> first, second;
    for (const auto& p : pts) first.push_back(p.first), second.push_back(p.second);
    const auto sense_of = [](const model::DesignObjective& o) { return o.maximise ? numerics::Sense::maximise : numerics::Sense::minimise; };
    std::vector<FrontPoint> front;
    for (const int i : numerics::pareto_front(first, sense_of(s.objectives[0]), second, sense_of(s.objectives[1])))
        front.push_back(pts[static_cast<std::size_t>(i)]);
    return front;
}

}  // namespace tribo::study
