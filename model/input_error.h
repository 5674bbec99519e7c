#pragma once
// The one error type for bad input: it names where the value came from (a file, or the command
// line), the key, the offending value, and what is wrong with it. Caught once, at the top level.
#include <stdexcept>
#include <string>

namespace tribo {

class InputError : public std::runtime_error {
public:
    InputError(std::string source, std::string key, std::string value, const std::string& problem)
        : std::runtime_error(source + ": " + key + " = '" + printable(value) + "': " + problem),
          source_(std::move(source)), key_(std::move(key)), value_(std::move(value)) {}
    const std::string& source() const { return source_; }
    const std::string& key() const { return key_; }
    const std::string& value() const { return value_; }

    // The value as it is shown in the message: control characters and quotes as \xNN (so that the
    // message stays one line of the form FILE: KEY = 'VALUE': problem whatever a file holds), and
    // at most 200 bytes.
    static std::string printable(const std::string& v) {
        static const char* hex = "0123456789abcdef";
        std::string out;
        for (const char ch : v) {
            const auto c = static_cast<unsigned char>(ch);
            if (out.size() >= 200) return out + "...";
            if (c < 0x20 || c == 0x7f || c == '\'') {
                out += "\\x";
                out += hex[c >> 4];
                out += hex[c & 15];
            } else {
                out += ch;
            }
        }
        return out;
    }

private:
    std::string source_, key_, value_;
};

}  // namespace tribo
