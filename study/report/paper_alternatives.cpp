#include "study/report/paper_alternatives.h"

#include "input/csv_table.h"
#include "input/toml_access.h"
#include "io/input_file.h"
#include "io/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace tribo::study {

namespace fs = std::filesystem;

namespace {
std::string first_comment(const fs::path& file) {
    std::istringstream in(io::read_input_file(file.string(), io::max_toml_bytes, "TOML"));
    for (std::string line; std::getline(in, line);)
        if (line.rfind("# ", 0) == 0) return line.substr(2);
    return "";
}
}  // namespace

std::vector<AlternativeCheck> alternative_checks(const std::string& alternatives_dir) {
    std::vector<AlternativeCheck> out;
    if (!fs::is_directory(alternatives_dir)) return out;
    for (const auto& e : fs::directory_iterator(alternatives_dir)) {
        const fs::path d = e.path();
        if (!fs::exists(d / "targets_check.csv") || !fs::exists(d / "run.toml")) continue;
        AlternativeCheck a;
        a.name = d.filename().string();
        a.what = first_comment(d / "inputs.toml");
        const input::CsvTable c = input::CsvTable::load((d / "targets_check.csv").string());
        const input::TomlDocument run = input::parse_toml_file((d / "run.toml").string());
        for (std::size_t k = 0; k < c.rows(); ++k) {
            ++a.rows;
            a.pp_inside += c.text(k, "pp_inside_ci") == "1";
            a.ends_within += c.text(k, "ends_within_25pct") == "1";
            const std::string id = c.text(k, "case");
            a.case_chi2.emplace_back(id, input::require_number(run, run.root, "", "chi2_" + id));
        }
        a.chi2 = input::require_number(run, run.root, "", "chi2");
        out.push_back(a);
    }
    std::sort(out.begin(), out.end(), [](const AlternativeCheck& a, const AlternativeCheck& b) { return a.chi2 < b.chi2; });
    return out;
}

io::Table alternatives_table(const std::vector<AlternativeCheck>& checks) {
    io::Table t;
    t.title = "Alternatives against the calibration targets (tribo fit --check; the fit's weights; lowest chi^2 first)";
    const io::Format g6 = io::spec_format("{:.6g}");
    t.columns = {io::Column("alternative", "alternative"),
                 io::Column("rows", "").csv_only(),
                 io::Column("pp_inside_ci", "").csv_only(),
                 io::Column("", "PP/PW inside its CI").text_only(),
                 io::Column("ends_within_25pct", "").csv_only(),
                 io::Column("", "both ends within 25%").text_only(),
                 io::Column("chi2", "chi^2", g6, io::spec_format("{:.4g}")),
                 io::Column("", "chi^2 by case").text_only(),
                 io::Column("", "what it changes").text_only()};
    if (!checks.empty())
        for (const auto& [id, v] : checks.front().case_chi2) t.columns.push_back(io::Column("chi2_" + id, "", g6).csv_only());
    for (const AlternativeCheck& a : checks) {
        std::string by_case;
        for (const auto& [id, v] : a.case_chi2) by_case += fmt::format("{}{} {:.3g}", by_case.empty() ? "" : ", ", id, v);
        std::vector<io::Cell> row{a.name,           a.rows, a.pp_inside, fmt::format("{} of {}", a.pp_inside, a.rows),
                                  a.ends_within,    fmt::format("{} of {}", a.ends_within, a.rows),
                                  a.chi2,           by_case, a.what};
        for (const auto& [id, v] : a.case_chi2) row.push_back(v);
        t.add(std::move(row));
    }
    return t;
}

}  // namespace tribo::study
