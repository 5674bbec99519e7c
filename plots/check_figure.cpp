#include "plots/check_figure.h"

#include "plots/series_rows.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace tribo::plots::detail {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

void check_name(const std::string& name) {
    if (name.empty()) fail("the figure has no name (the file stem)");
    if (name.front() == '.') fail("the name must not start with '.'");
    for (const char c : name) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                        c == '_' || c == '.';
        if (!ok) fail(fmt::format("the name may hold letters, digits, '-', '_' and '.' only, not '{}'", c));
    }
}

bool needs_bounds(Style s) { return s == Style::y_error_bars || s == Style::band; }

void check_lengths(const Series& s) {
    const std::string who = fmt::format("series '{}' ({})", s.label, style_name(s.style));
    const std::size_t n = s.x.size();
    if (n == 0) fail(who + " has no points");
    auto same = [&](const std::vector<double>& v, const char* column, bool required) {
        if (v.empty() && !required) return;
        if (v.size() != n) fail(fmt::format("{}: {} has {} values but x has {}", who, column, v.size(), n));
    };
    same(s.y, "y", s.style != Style::band);
    same(s.y_low, "y_low", needs_bounds(s.style));
    same(s.y_high, "y_high", needs_bounds(s.style));
}

void check_values(const Figure& f, const Series& s) {
    const std::string who = fmt::format("series '{}' ({})", s.label, style_name(s.style));
    auto finite = [&](const std::vector<double>& v, const char* column) {
        for (std::size_t i = 0; i < v.size(); ++i)
            if (!std::isfinite(v[i])) fail(fmt::format("{}: {}[{}] = {} is not a finite number", who, column, i, v[i]));
    };
    auto positive = [&](const std::vector<double>& v, const char* column, const char* axis) {
        for (std::size_t i = 0; i < v.size(); ++i)
            if (v[i] <= 0)
                fail(fmt::format("{}: {}[{}] = {} cannot be shown on the log {} axis (must be > 0)", who, column, i,
                                 v[i], axis));
    };
    finite(s.x, "x");
    finite(s.y, "y");
    finite(s.y_low, "y_low");
    finite(s.y_high, "y_high");
    if (!s.y_low.empty() && !s.y_high.empty())
        for (std::size_t i = 0; i < s.x.size(); ++i)
            if (s.y_low[i] > s.y_high[i])
                fail(fmt::format("{}: y_low[{}] = {} is above y_high[{}] = {}", who, i, s.y_low[i], i, s.y_high[i]));
    if (f.log_x) positive(s.x, "x", "x");
    if (f.log_y && s.style != Style::band) positive(s.y, "y", "y");
    if (f.log_y && needs_bounds(s.style)) positive(s.y_low, "y_low", "y");  // y_high >= y_low
    if (!f.x_tick_labels.empty()) {
        const double last = static_cast<double>(f.x_tick_labels.size()) - 0.5;
        for (std::size_t i = 0; i < s.x.size(); ++i)
            if (s.x[i] < -0.5 || s.x[i] > last)
                fail(fmt::format("{}: x[{}] = {} is outside the categorical axis [-0.5, {}] of {} tick labels", who, i,
                                 s.x[i], last, f.x_tick_labels.size()));
    }
}

void check_label(const Figure& f, const TextLabel& l) {
    const std::string who = fmt::format("text label '{}'", l.text);
    if (!std::isfinite(l.x) || !std::isfinite(l.y)) fail(who + ": its position is not finite");
    if (f.log_x && l.x <= 0) fail(fmt::format("{}: x = {} cannot be shown on the log x axis (must be > 0)", who, l.x));
    if (f.log_y && l.y <= 0) fail(fmt::format("{}: y = {} cannot be shown on the log y axis (must be > 0)", who, l.y));
}

}  // namespace

void check_figure(const Figure& f) {
    check_name(f.name);
    if (f.series.empty()) fail("the figure has no series");
    if (f.log_x && !f.x_tick_labels.empty()) fail("a categorical x axis (x_tick_labels) cannot be logarithmic");
    for (const Series& s : f.series) {
        check_lengths(s);
        check_values(f, s);
    }
    for (const TextLabel& l : f.labels) check_label(f, l);
}

}  // namespace tribo::plots::detail
