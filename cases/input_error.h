#pragma once
// The one error type for bad input: it names where the value came from (a file, or the command
// line), the key, the offending value, and what is wrong with it. Caught once, at the top level.
#include <stdexcept>
#include <string>

namespace tribo {

class InputError : public std::runtime_error {
public:
    InputError(std::string source, std::string key, std::string value, const std::string& problem)
        : std::runtime_error(source + ": " + key + " = '" + value + "': " + problem),
          source_(std::move(source)), key_(std::move(key)), value_(std::move(value)) {}
    const std::string& source() const { return source_; }
    const std::string& key() const { return key_; }
    const std::string& value() const { return value_; }

private:
    std::string source_, key_, value_;
};

}  // namespace tribo
