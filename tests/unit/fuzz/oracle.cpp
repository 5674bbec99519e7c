#include "oracle.h"

#include "csv_lines.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tribo::fuzz {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}
bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Numbers compare as numbers: the program may print 1e300 as 1e+300 or convert mm to m and back.
bool same_value(const std::string& printed, const std::string& expected) {
    if (printed == expected) return true;
    char* end_p = nullptr;
    char* end_e = nullptr;
    const double p = std::strtod(printed.c_str(), &end_p), e = std::strtod(expected.c_str(), &end_e);
    if (printed.empty() || expected.empty() || *end_p != '\0' || *end_e != '\0') return false;
    if (std::isnan(p) || std::isnan(e)) return std::isnan(p) && std::isnan(e);
    if (std::isinf(p) || std::isinf(e)) return p == e;
    // 1e-9 relative: far above the rounding of a unit conversion, far below any other number.
    return std::abs(p - e) <= 1e-9 * std::max(std::abs(p), std::abs(e));
}

std::string normal_path(const fs::path& p) {
    std::error_code ec;
    const fs::path c = fs::weakly_canonical(p, ec);
    return (ec ? p.lexically_normal() : c).string();
}

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const char* const kSanitizerMarks[] = {"ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                                       "SUMMARY: UndefinedBehaviorSanitizer", "SUMMARY: AddressSanitizer"};

std::string first_line(const std::string& s, std::size_t max = 300) {
    std::string l = s.substr(0, s.find('\n'));
    return l.size() > max ? l.substr(0, max) + "..." : l;
}

}  // namespace

std::optional<ErrorLine> parse_error(const std::string& err) {
    const std::string prefix = "tribo: error: ";
    const auto at = err.find(prefix);
    if (at == std::string::npos) return std::nullopt;
    const std::string s = err.substr(at + prefix.size());
    const auto colon = s.find(": ");
    const auto eq = s.find(" = '", colon == std::string::npos ? 0 : colon);
    if (colon == std::string::npos || eq == std::string::npos) return std::nullopt;
    const auto close = s.find("': ", eq + 4);
    if (close == std::string::npos) return std::nullopt;
    return ErrorLine{s.substr(0, colon), s.substr(colon + 2, eq - colon - 2), s.substr(eq + 4, close - eq - 4), s.substr(close + 3)};
}

std::optional<std::string> non_finite_text(const std::string& file_name, const std::string& raw) {
    std::string text = raw;
    if (file_name == "contact_stats.csv") {
        CsvLines t = CsvLines::parse(raw);
        const auto col = std::find(t.header.begin(), t.header.end(), "t_since_entry_hi_s") - t.header.begin();
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            if (static_cast<std::size_t>(col) < t.rows[r].size() && t.rows[r][col] == "inf")
                text = t.with_cell(r, col, "ALL_TIMES"), t = CsvLines::parse(text);
    }
    const auto ends = [&](const char* ext) {
        const std::string e = ext;
        return file_name.size() > e.size() && file_name.compare(file_name.size() - e.size(), e.size(), e) == 0;
    };
    if (ends(".csv") || ends(".toml")) {
        // Comment lines are prose (contact_stats.csv and materials.toml explain their infinities there).
        std::string kept;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            if (line.empty() || line[0] != '#') kept += line + "\n";
        text = kept;
    }
    if (file_name == "materials.toml") {
        for (std::size_t at = text.find("youngs_modulus_Pa = inf"); at != std::string::npos; at = text.find("youngs_modulus_Pa = inf"))
            text.replace(at, std::strlen("youngs_modulus_Pa = inf"), "youngs_modulus_Pa = RIGID");
    }
    const std::string l = lower(text);
    for (const char* word : {"nan", "inf", "infinity"}) {
        for (std::size_t at = l.find(word); at != std::string::npos; at = l.find(word, at + 1)) {
            const std::size_t end = at + std::strlen(word);
            if ((at == 0 || !word_char(l[at - 1])) && (end == l.size() || !word_char(l[end]))) {
                const std::size_t b = l.rfind('\n', at) == std::string::npos ? 0 : l.rfind('\n', at) + 1;
                return first_line(text.substr(b));
            }
        }
    }
    return std::nullopt;
}

std::vector<std::string> judge(const Mutant* m, const RunOutcome& run) {
    std::vector<std::string> problems;
    const ChildResult& c = run.child;
    if (c.timed_out) problems.push_back("hang: killed after " + std::to_string(c.seconds) + " s");
    else if (c.signaled) problems.push_back(std::string("crash: signal ") + std::to_string(c.signal) + " (" + strsignal(c.signal) + ")");
    for (const char* mark : kSanitizerMarks)
        if (contains(run.err, mark)) {
            const auto at = run.err.find(mark);
            problems.push_back("sanitizer report: " + first_line(run.err.substr(at)));
            break;
        }
    if (!problems.empty()) return problems;
    if (m && m->max_seconds > 0 && c.seconds > m->max_seconds)
        problems.push_back("slow: " + std::to_string(c.seconds) + " s, a refusal before parsing may take at most " +
                           std::to_string(m->max_seconds) + " s");
    const std::string where = " (stderr: " + first_line(run.err) + ")";
    if (c.exit_code != 0 && c.exit_code != 2) {
        problems.push_back("exit " + std::to_string(c.exit_code) + ", expected 0 or 2" + where);
        return problems;
    }
    const Expect expect = m ? m->expect : Expect::accept;
    if (c.exit_code == 0 && expect == Expect::reject) problems.push_back("exit 0: nonsense accepted");
    if (c.exit_code == 2 && expect == Expect::accept) problems.push_back("exit 2 for a valid input" + where);

    if (c.exit_code == 2 && m) {
        const auto e = parse_error(run.err);
        if (!e) {
            problems.push_back("exit 2 without an error of the form 'tribo: error: FILE: KEY = 'VALUE': problem'" + where);
        } else {
            const fs::path file = run.dir / (m->error_file.empty() ? Scenario::relative_path(m->file) : m->error_file);
            if (!m->any_file && normal_path(e->source) != normal_path(file))
                problems.push_back("error names " + e->source + ", not the mutated file " + file.string() + where);
            if (m->any_file && e->source.empty()) problems.push_back("error names no file" + where);
            // Only a rejection expected for this very value must name its key and value; an input
            // that may be valid can be refused for a consequence of it.
            if (expect == Expect::reject) {
                if (!m->keys.empty() && std::none_of(m->keys.begin(), m->keys.end(), [&](const std::string& k) { return contains(e->key, k); }))
                    problems.push_back("error key '" + e->key + "' does not name " + m->keys.front() + where);
                if (!m->values.empty() &&
                    std::none_of(m->values.begin(), m->values.end(), [&](const std::string& v) { return same_value(e->value, v); }))
                    problems.push_back("error value '" + first_line(e->value, 80) + "' is not '" + m->values.front() + "'" + where);
                for (const std::string& s : m->mentions)
                    if (!contains(run.err, s)) problems.push_back("error does not mention '" + s + "'" + where);
            }
        }
    }
    if (c.exit_code == 0) {
        if (auto bad = non_finite_text("stdout", run.out)) problems.push_back("non-finite number on stdout: " + *bad);
        std::error_code ec;
        if (!fs::is_directory(run.dir / "out")) problems.push_back("exit 0 but no result folder");
        else
            for (const auto& entry : fs::recursive_directory_iterator(run.dir / "out", ec))
                if (entry.is_regular_file())
                    if (auto bad = non_finite_text(entry.path().filename().string(), read_all(entry.path())))
                        problems.push_back("non-finite number in " + entry.path().filename().string() + ": " + *bad);
    }
    return problems;
}

}  // namespace tribo::fuzz
