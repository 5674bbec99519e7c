// is_png: walks the chunk list of a PNG (length, type, data, CRC-32 each) from the signature to
// IEND, so that a truncated or corrupted file fails (PNG specification, sections 5.2-5.6).
#include "plots/validate.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace tribo::plots {

namespace {

constexpr std::array<std::uint32_t, 256> crc_table() {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
    return t;
}

// CRC-32 of bytes [begin, end) as PNG defines it (over the chunk type and data).
std::uint32_t crc32(const unsigned char* begin, const unsigned char* end) {
    static constexpr auto table = crc_table();
    std::uint32_t c = 0xffffffffu;
    for (const unsigned char* p = begin; p != end; ++p) c = table[(c ^ *p) & 0xffu] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

std::uint32_t be32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

}  // namespace

bool is_png(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::size_t size = bytes.size();
    static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 8 || !std::equal(signature, signature + 8, data)) return false;
    std::size_t pos = 8;
    bool first = true;
    while (pos + 12 <= size) {  // a chunk is at least length(4) + type(4) + CRC(4)
        const std::uint32_t length = be32(data + pos);
        const std::string type(bytes, pos + 4, 4);
        if (length > size - pos - 12) return false;  // runs past the end: truncated
        const unsigned char* body = data + pos + 8;
        if (crc32(data + pos + 4, body + length) != be32(body + length)) return false;
        if (first) {
            if (type != "IHDR" || length != 13 || be32(body) == 0 || be32(body + 4) == 0) return false;
            first = false;
        }
        pos += 12 + std::size_t(length);
        if (type == "IEND") return length == 0 && pos == size;
    }
    return false;  // no IEND
}

}  // namespace tribo::plots
