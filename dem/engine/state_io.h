#pragma once
// The bytes of a run's state, for restart files: plain values and vectors of plain values
// (doubles, ints, fixed-size Eigen vectors, the engine's POD records) copied as they are in
// memory, with their sizes. A restart file is read back by the same program on the same machine
// kind (its version is checked by the caller), so no byte-order conversion is needed; every
// read is bounds-checked and throws StateError on a truncated or foreign stream.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace tribo::engine {

// A restart state that is truncated, foreign, or does not fit the run it is loaded into (an
// index or count out of range): the caller names the restart file it came from.
struct StateError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class StateWriter {
public:
    template <class T>
    void pod(const T& v) {
        static_assert(std::is_standard_layout_v<T> || std::is_arithmetic_v<T>, "plain data only");
        bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
    template <class T>
    void vec(const std::vector<T>& v) {
        pod(static_cast<std::uint64_t>(v.size()));
        if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void vec(const std::vector<bool>& v) {
        pod(static_cast<std::uint64_t>(v.size()));
        for (const bool b : v) pod(static_cast<char>(b));
    }
    void str(const std::string& s) {
        pod(static_cast<std::uint64_t>(s.size()));
        bytes_ += s;
    }
    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

// Whether the byte of a bool read from a restart file is 0 or 1 (any other is not a bool value:
// using it is undefined behaviour).
inline bool valid_bool(const bool& b) {
    unsigned char c = 0;
    std::memcpy(&c, &b, 1);
    return c <= 1;
}

class StateReader {
public:
    explicit StateReader(const std::string& bytes) : bytes_(bytes) {}
    template <class T>
    void pod(T& v) {
        take(&v, sizeof(T));
    }
    template <class T>
    void vec(std::vector<T>& v) {
        v.resize(count(sizeof(T)));
        if (!v.empty()) take(v.data(), v.size() * sizeof(T));
    }
    void vec(std::vector<bool>& v) {
        v.resize(count(1));
        for (std::size_t k = 0; k < v.size(); ++k) {
            char b = 0;
            pod(b);
            v[k] = b != 0;
        }
    }
    void str(std::string& s) {
        s.resize(count(1));
        if (!s.empty()) take(s.data(), s.size());
    }
    bool done() const { return at_ == bytes_.size(); }

private:
    std::size_t count(std::size_t element) {
        std::uint64_t n = 0;
        pod(n);
        if (element != 0 && n > (bytes_.size() - at_) / element) throw StateError("restart state: truncated or corrupt");
        return static_cast<std::size_t>(n);
    }
    void take(void* to, std::size_t n) {
        if (n > bytes_.size() - at_) throw StateError("restart state: truncated or corrupt");
        std::memcpy(to, bytes_.data() + at_, n);
        at_ += n;
    }
    const std::string& bytes_;
    std::size_t at_ = 0;
};

}  // namespace tribo::engine
