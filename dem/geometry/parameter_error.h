#pragma once
// The one refusal of a bad geometry parameter: "WHAT: PARAMETER must be RULE, got VALUE".
#include <sstream>
#include <stdexcept>
#include <string>

namespace tribo::geometry {

[[noreturn]] inline void reject_parameter(const char* what, const std::string& parameter, double value,
                                          const std::string& rule) {
    std::ostringstream message;
    message << what << ": " << parameter << " must be " << rule << ", got " << value;
    throw std::invalid_argument(message.str());
}

}  // namespace tribo::geometry
