#include "study/core/paper_agreement.h"

#include "input/csv_table.h"
#include "model/input_error.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>

namespace tribo::study {

const std::vector<TextMiss>& paper_text_misses() {
    // Sec. 5.1.4 says the model overestimates the 0.794 mm PTFE average: read as its whole range
    // lying beyond the experiment, whose CI (+-0.031 nC, Table 8) is 6% of the average, so the CI
    // misses it too. Sec. 5.1.3 says the PVC/PA66 study "does not align": its average is outside;
    // its CI (+-7.58 nC, Table 9) is wider than the average, and whether it reaches the range the
    // text does not say.
    static const std::vector<TextMiss> m = {
        {"ssss-ptfe-0.794", true, "Sec. 5.1.4: the model overestimates the average for the 0.794 mm PTFE sample"},
        {"msss-pvc-pa66", false, "Sec. 5.1.3: the PVC-PA66 study does not align with the experimental results"}};
    return m;
}

PaperAgreement paper_agreement(const std::string& paper_dir) {
    PaperAgreement p;
    const input::CsvTable exp = input::CsvTable::load(paper_dir + "/experiments.csv");
    for (std::size_t k = 0; k < exp.rows(); ++k)
        if (exp.text(k, "condition") == "baffle") p.experiments[exp.text(k, "case_id")] = find_experiment(exp, exp.text(k, "case_id"));

    const input::CsvTable cases_table = input::CsvTable::load(paper_dir + "/cases.csv");
    std::set<std::string> samples;
    for (std::size_t k = 0; k < cases_table.rows(); ++k)
        if (cases_table.text(k, "class") != "MIX5") samples.insert(cases_table.text(k, "case_id"));
    p.samples = static_cast<int>(samples.size());

    const std::string sim_file = paper_dir + "/simulation_calibration.csv";
    const input::CsvTable sim = input::CsvTable::load(sim_file);
    std::set<std::string> inside_miss, intersect_miss;
    for (std::size_t k = 0; k < sim.rows(); ++k) {
        PaperRange r;
        r.id = sim.text(k, "case_id");
        const auto e = p.experiments.find(r.id);
        if (e == p.experiments.end())
            throw InputError(sim_file, fmt::format("row {}, case_id", k + 1), r.id,
                             "no published experiment with baffle for it in experiments.csv");
        r.end_a_C = sim.number(k, "sim_range_end_a_C");
        r.end_b_C = sim.number(k, "sim_range_end_b_C");
        r.experiment = e->second;
        r.paper = agreement(r.experiment.value_C, r.experiment.ci95_C, r.end_a_C, r.end_b_C);
        p.on_released.add(r.paper);
        if (!r.paper.inside) inside_miss.insert(r.id);
        if (!r.paper.intersects) intersect_miss.insert(r.id);
        p.released.push_back(r);
    }
    for (const TextMiss& t : paper_text_misses()) {
        if (!p.experiments.count(t.id)) continue;  // a text miss counts only where the experiment is published
        inside_miss.insert(t.id);
        if (t.ci_misses) intersect_miss.insert(t.id);
    }
    p.misses_inside.assign(inside_miss.begin(), inside_miss.end());
    p.misses_intersects.assign(intersect_miss.begin(), intersect_miss.end());
    return p;
}

namespace {
template <class Ids>
AgreementCount ours_on(const Ids& ids, const PaperAgreement& p, const SampleRanges& ours) {
    AgreementCount c;
    for (const std::string& id : ids) {
        const auto r = ours.find(id);
        const auto e = p.experiments.find(id);
        if (r == ours.end() || e == p.experiments.end()) continue;
        c.add(agreement(e->second.value_C, e->second.ci95_C, r->second[0], r->second[2]));
    }
    return c;
}
}  // namespace

AgreementCount ours_on_released(const PaperAgreement& p, const SampleRanges& ours) {
    std::vector<std::string> ids;
    for (const PaperRange& r : p.released) ids.push_back(r.id);
    return ours_on(ids, p, ours);
}

AgreementCount ours_on_all(const PaperAgreement& p, const SampleRanges& ours) {
    std::vector<std::string> ids;
    for (const auto& [id, e] : p.experiments) ids.push_back(id);
    return ours_on(ids, p, ours);
}

std::vector<std::string> missed_where_paper_agrees(const PaperAgreement& p, const SampleRanges& ours) {
    std::vector<std::string> out;
    for (const auto& [id, e] : p.experiments) {
        const auto r = ours.find(id);
        if (r == ours.end() || agreement(e.value_C, e.ci95_C, r->second[0], r->second[2]).intersects) continue;
        if (std::find(p.misses_intersects.begin(), p.misses_intersects.end(), id) == p.misses_intersects.end()) out.push_back(id);
    }
    return out;
}

std::string paper_count_text(const PaperAgreement& p, bool intersects) {
    const int n = p.with_experiment();
    if (!intersects) return fmt::format("at most {} of {}", p.inside_at_most(), n);
    const int most = p.intersects_at_most(), least = p.stated_at_least();
    if (most == least) return fmt::format("{} of {}", most, n);
    if (most > least) return fmt::format("between {} and {} of {}", least, most, n);
    return fmt::format("at most {} of {}, fewer than its stated count allows", most, n);
}

std::string range_text(const SampleRanges& ours, const std::string& id) {
    const auto r = ours.find(id);
    if (r == ours.end()) return "-";
    return fmt::format("{:.2f} : {:.2f} nC", std::min(r->second[0], r->second[2]) * 1e9, std::max(r->second[0], r->second[2]) * 1e9);
}

std::string gap_text(const PaperAgreement& p, const std::string& id, const SampleRanges& ours) {
    const auto e = p.experiments.find(id);
    const auto r = ours.find(id);
    if (e == p.experiments.end() || r == ours.end()) return "no range";
    const double lo = std::min(r->second[0], r->second[2]), hi = std::max(r->second[0], r->second[2]);
    const double x = e->second.value_C, ci = e->second.ci95_C;
    // The gap between the CI and the range, positive where they do not overlap.
    const double gap = x - ci > hi ? x - ci - hi : lo - (x + ci);
    if (gap <= 0) return "its CI reaching the range " + range_text(ours, id);
    return fmt::format("its CI {:.2f} nC beyond the range {}", gap * 1e9, range_text(ours, id));
}

std::string miss_text(const PaperAgreement& p, const std::string& id, const SampleRanges& ours) {
    const auto e = p.experiments.find(id);
    if (e == p.experiments.end()) return id + ": no published experiment";
    return fmt::format("experiment {:.2f} +- {:.2f} nC, {}", e->second.value_C * 1e9, e->second.ci95_C * 1e9, gap_text(p, id, ours));
}

namespace {
std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t k = 0; k < v.size(); ++k) s += (k == 0 ? "" : k + 1 == v.size() ? " and " : ", ") + v[k];
    return s.empty() ? "none" : s;
}
}  // namespace

std::string stated_count_note(const PaperAgreement& p) {
    std::vector<std::string> by_rows, by_text, inside_extra;
    for (const std::string& id : p.misses_intersects) {
        const bool row = std::any_of(p.released.begin(), p.released.end(), [&](const PaperRange& r) { return r.id == id; });
        (row ? by_rows : by_text).push_back(id);
    }
    for (const std::string& id : p.misses_inside)
        if (std::find(p.misses_intersects.begin(), p.misses_intersects.end(), id) == p.misses_intersects.end())
            inside_extra.push_back(id);
    const int n = p.with_experiment(), fig = p.figure_only();
    return fmt::format(
        "Which criterion the paper counts: its \"good agreement ... in {} of the {} cases\" (Sec. 6) is the experiment's 95% CI "
        "intersecting its range. Among the {} samples with a published experiment, its known misses on that criterion are {} by "
        "its own Table 9 ranges and {} by its text (Sec. 5.1.4): that leaves at most {} of {}, and at most {} of {} with the {} "
        "samples whose experiments appear only in figures{}. On the average-inside criterion {} misses as well (Sec. 5.1.3): at "
        "most {} of {}, {} of {}, {} its stated count. The paper's own ranges are counted from the released Table 9 rows "
        "(cases/paper/simulation_calibration.csv) by the same code as ours; the other Table 9 ranges are kept back for "
        "validation.\n\n",
        PaperAgreement::stated_agree, PaperAgreement::stated_of, n, join(by_rows), join(by_text), p.intersects_at_most(), n,
        p.intersects_at_most() + fig, p.samples, fig,
        !p.stated_can_be_intersects()                     ? ", short of what it states"
        : p.intersects_at_most() == p.stated_at_least() ? fmt::format("; it states {}, so those {} all agree and its count here is "
                                                                       "{} of {}", PaperAgreement::stated_agree, fig,
                                                                       p.intersects_at_most(), n)
                                                        : "",
        join(inside_extra), p.inside_at_most(), n, p.inside_at_most() + fig, p.samples,
        p.stated_can_be_inside() ? "within" : "short of");
}

std::string count_rows_literature(const PaperAgreement& p, const SampleRanges& literature) {
    const AgreementCount c = ours_on_all(p, literature);
    return fmt::format("| DEM: experimental average inside the min-max range (the stricter criterion, which the paper does not "
                       "count; its model: {}) | {} of {} |\n"
                       "| DEM: experimental 95% CI intersecting the range, the criterion of the paper's \"12 of 15\" (its model: "
                       "{}) | {} of {} |\n",
                       paper_count_text(p, false), c.inside, c.n, paper_count_text(p, true), c.intersects, c.n);
}

std::string count_rows_calibrated(const PaperAgreement& p, const SampleRanges& literature, const SampleRanges* calibrated) {
    std::string s;
    if (calibrated) {
        std::string differ;
        // The end of a range nearest the experiment as a fraction of it: how far the DEM reaches.
        const auto reach = [&](const SampleRanges& r, const std::string& id) {
            const auto it = r.find(id);
            const double x = p.experiments.at(id).value_C, lo = std::min(it->second[0], it->second[2]),
                         hi = std::max(it->second[0], it->second[2]);
            return std::clamp(x, lo, hi) / x;
        };
        for (const std::string& id : missed_where_paper_agrees(p, *calibrated)) {
            differ += "; the difference is " + id + ", which the paper's count has agreeing (its range is a Table 9 row kept " +
                      "back) and our range does not reach: " + miss_text(p, id, *calibrated);
            if (literature.count(id) && p.experiments.at(id).value_C != 0.0)
                differ += fmt::format(", its nearest end {:.0f}% of the measured charge (with literature inputs {:.0f}%, {})",
                                      100 * reach(*calibrated, id), 100 * reach(literature, id), gap_text(p, id, literature));
        }
        const AgreementCount c = ours_on_all(p, *calibrated);
        s += fmt::format("| DEM with calibrated inputs: experimental 95% CI intersecting the range (the paper's model: {}{}) | "
                         "{} of {} |\n",
                         paper_count_text(p, true), differ, c.intersects, c.n);
    }
    std::vector<std::string> ids;
    for (const PaperRange& r : p.released) ids.push_back(r.id);
    const AgreementCount lit = ours_on_released(p, literature), cal = calibrated ? ours_on_released(p, *calibrated) : AgreementCount{};
    const auto cells = [&](int paper, int l, int c) {
        return calibrated ? fmt::format("{} / {} / {} of {}", paper, l, c, p.on_released.n) : fmt::format("{} / {} of {}", paper, l, p.on_released.n);
    };
    s += fmt::format("| The paper's own ranges where Table 9 prints them ({}), against ours on the same samples, the paper's model / "
                     "our DEM{}: CI intersecting; average inside | {}; {} |\n",
                     fmt::join(ids, ", "), calibrated ? " / with calibrated inputs (fitted to these ranges: in-sample)" : "",
                     cells(p.on_released.intersects, lit.intersects, cal.intersects),
                     cells(p.on_released.inside, lit.inside, cal.inside));
    return s;
}

}  // namespace tribo::study
