#include "input/number_parse.h"

#include "model/input_error.h"

#include <charconv>
#include <cmath>

namespace tribo::input {

std::string_view trim(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

std::optional<double> parse_number(std::string_view text) {
    text = trim(text);
    // from_chars takes no '+'; people write "+1.5", so one '+' before a digit or a point is allowed.
    if (text.size() > 1 && text[0] == '+' && (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.'))
        text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    double x = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, x, std::chars_format::general);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return x;
}

bool spells_nan(std::string_view text) {
    const std::optional<double> x = parse_number(text);
    return x && std::isnan(*x);
}

double finite_number(std::string_view text, const std::string& source, const std::string& key) {
    const std::optional<double> x = parse_number(text);
    const std::string cell(trim(text));
    if (!x) throw InputError(source, key, cell, cell.empty() ? "is empty, a number is needed" : "is not a number");
    if (!std::isfinite(*x)) throw InputError(source, key, cell, "is not finite (a finite number is needed)");
    return *x;
}

}  // namespace tribo::input
