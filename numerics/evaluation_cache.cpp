#include "numerics/evaluation_cache.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

namespace tribo::numerics {

namespace {
constexpr std::string_view magic = "# tribo evaluation cache v1";
constexpr std::string_view signature_prefix = "# signature: ";

std::string join(const std::vector<double>& v) {
    std::string s;
    char buf[32];
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) s += ',';
        const auto r = std::to_chars(buf, buf + sizeof buf, v[i]);  // shortest round-trip form
        s.append(buf, r.ptr);
    }
    return s;
}

bool split_numbers(std::string_view text, std::vector<double>& out) {
    out.clear();
    if (text.empty()) return true;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string_view cell = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        double x = 0.0;
        const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), x);
        if (r.ec != std::errc() || r.ptr != cell.data() + cell.size()) return false;
        out.push_back(x);
        if (comma == std::string_view::npos) return true;
        start = comma + 1;
    }
}

void check_evaluation(const Evaluation& e) {
    if (!e.std_errors.empty() && e.std_errors.size() != e.values.size())
        throw std::invalid_argument("evaluation: std_errors must be empty or as many as the values");
}
}  // namespace

EvaluationCache::EvaluationCache(std::string path, std::string signature) : path_(std::move(path)) {
    if (signature.find('\n') != std::string::npos) throw std::invalid_argument("evaluation cache: signature holds a newline");
    if (std::filesystem::exists(path_)) {
        std::ifstream in(path_, std::ios::binary);
        std::stringstream all;
        all << in.rdbuf();
        const std::string text = all.str();
        std::size_t pos = 0;
        int line_no = 0;
        while (pos < text.size()) {
            const std::size_t nl = text.find('\n', pos);
            if (nl == std::string::npos) break;  // cut by an interruption: ignored
            const std::string_view line(text.data() + pos, nl - pos);
            pos = nl + 1;
            ++line_no;
            const auto fail = [&](const std::string& what) {
                throw std::runtime_error(path_ + ": line " + std::to_string(line_no) + ": " + what);
            };
            if (line_no == 1) {
                if (line != magic) fail("not a tribo evaluation cache");
                continue;
            }
            if (line_no == 2) {
                if (line.substr(0, signature_prefix.size()) != signature_prefix || line.substr(signature_prefix.size()) != signature)
                    fail("written for '" + std::string(line.substr(std::min(line.size(), signature_prefix.size()))) +
                         "', not for '" + signature + "'");
                continue;
            }
            const std::size_t s1 = line.find(';');
            const std::size_t s2 = s1 == std::string_view::npos ? s1 : line.find(';', s1 + 1);
            if (s2 == std::string_view::npos) fail("needs inputs;outputs;std_errors");
            std::vector<double> x;
            Evaluation e;
            if (!split_numbers(line.substr(0, s1), x) || !split_numbers(line.substr(s1 + 1, s2 - s1 - 1), e.values) ||
                !split_numbers(line.substr(s2 + 1), e.std_errors))
                fail("a cell is not a number");
            if (!e.std_errors.empty() && e.std_errors.size() != e.values.size()) fail("std_errors and outputs differ in count");
            entries_[std::move(x)] = std::move(e);
        }
    }
    // The file rewritten whole (header and every entry read), then renamed over the old one: a
    // line cut by an interruption is gone, and the file is never half-rewritten.
    const std::string tmp = path_ + ".tmp";
    {
        std::ofstream t(tmp, std::ios::binary | std::ios::trunc);
        t << magic << '\n' << signature_prefix << signature << '\n';
        for (const auto& [x, e] : entries_) t << join(x) << ';' << join(e.values) << ';' << join(e.std_errors) << '\n';
        if (!t) throw std::runtime_error(tmp + ": cannot write");
    }
    std::filesystem::rename(tmp, path_);
    out_.open(path_, std::ios::binary | std::ios::app);
    if (!out_) throw std::runtime_error(path_ + ": cannot open for writing");
}

const Evaluation* EvaluationCache::find(const std::vector<double>& x) const {
    const auto it = entries_.find(x);
    return it == entries_.end() ? nullptr : &it->second;
}

void EvaluationCache::insert(const std::vector<double>& x, Evaluation e) {
    check_evaluation(e);
    // A NaN key would break the map's ordering (NaN compares unequal to itself).
    for (double v : x)
        if (std::isnan(v)) throw std::invalid_argument("evaluation cache: an input is NaN");
    if (out_.is_open()) {
        out_ << join(x) << ';' << join(e.values) << ';' << join(e.std_errors) << '\n';
        out_.flush();
        if (!out_) throw std::runtime_error(path_ + ": write failed");
    }
    entries_[x] = std::move(e);
}

const Evaluation& EvaluationCache::evaluate(const std::vector<double>& x, const Model& model) {
    if (const Evaluation* e = find(x)) return *e;
    Evaluation e = model(x);
    ++model_calls_;
    insert(x, std::move(e));
    return entries_.at(x);
}

Model cached(const Model& model, EvaluationCache& cache) {
    return [model, &cache](const std::vector<double>& x) { return cache.evaluate(x, model); };
}

}  // namespace tribo::numerics
