#pragma once
// The one strict number parser for text read from files: a decimal number in std::from_chars's
// general format (digits, optional point, optional exponent; an optional leading '-', or '+'
// before a digit or a point), the whole text consumed once spaces and tabs around it are
// trimmed. Hexadecimal ("0x10"), trailing junk ("1.5m", "1,5") and a second sign are refused.
// from_chars also reads "nan", "inf" and "infinity"; parse_number returns those as NaN and
// infinity and leaves the decision to the caller, finite_number refuses them.
#include <optional>
#include <string>
#include <string_view>

namespace tribo::input {

// Spaces and tabs removed from both ends.
std::string_view trim(std::string_view text);

// The number the whole (trimmed) text spells, NaN and infinities included; nullopt if it does not
// spell one, or spells one beyond the range of a double.
std::optional<double> parse_number(std::string_view text);

// True for the spellings of NaN that parse_number accepts ("nan", "NaN", "-nan", ...).
bool spells_nan(std::string_view text);

// A finite number or an InputError(source, key, text, "is not a number" / "is not finite").
double finite_number(std::string_view text, const std::string& source, const std::string& key);

}  // namespace tribo::input
