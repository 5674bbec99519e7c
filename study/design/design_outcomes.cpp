#include "study/design/design_outcomes.h"

#include "study/job/dem_job.h"
#include "study/job/input_runs.h"
#include "study/job/run_outcomes.h"

namespace tribo::study {

namespace {

std::string column(const OutcomeValue& v) { return v.unit == "1" ? v.name : v.name + "_" + v.unit; }

const std::vector<std::string> paper_outcomes{"pw_area_rate_m2_s", "pp_area_rate_m2_s", "pp_over_pw", "residence_s"};

// The outcomes of a run of c with no particle yet: the same names as any run of c.
RunOutcomes empty_outcomes(const model::DemCase& c) {
    RunOutcomes o;
    for (const auto& s : c.species) o.species.push_back(s.name);
    if (c.charging.enabled)
        for (const std::string& ch : c.charging.channels) {
            ChargeOutcome q;
            q.channel = ch;
            q.species_charge_C.resize(c.species.size());
            q.species_charge_to_mass_C_kg.resize(c.species.size());
            o.charges.push_back(q);
        }
    return o;
}

}  // namespace

std::vector<std::string> design_outcome_names(const model::DemCase& c) {
    std::vector<std::string> names = paper_outcomes;
    for (const OutcomeValue& v : outcome_values(empty_outcomes(c))) names.push_back(column(v));
    return names;
}

RunOutcome evaluate_design_run(const model::DemCase& c, bool near_field, const std::atomic<bool>* stop) {
    const DemJobResult r = run_unwritten(c, stop, near_field);
    const auto& s = r.summary;
    RunOutcome out;
    // The paper's figures (Section 4): area rates per particle and second of residence.
    out.values = {s.pw_area_rate_m2_s.mean, s.pp_area_rate_m2_s.mean, s.pp_area_rate_m2_s.mean / s.pw_area_rate_m2_s.mean,
                  s.residence_s.mean};
    const RunOutcomes ro = run_outcomes(records_of(c, r));
    for (const OutcomeValue& v : outcome_values(ro)) out.values.push_back(v.value);
    out.incomplete = s.incomplete;
    out.wall_s = r.run.wall_seconds;
    return out;
}

}  // namespace tribo::study
