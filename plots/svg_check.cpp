// is_svg: the cheap completeness check of an SVG file (see validate.h).
#include "plots/validate.h"

#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

namespace tribo::plots {

namespace {
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
}  // namespace

bool is_svg(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (s.rfind("\xEF\xBB\xBF", 0) == 0) s.erase(0, 3);  // a UTF-8 byte order mark
    std::size_t b = 0, e = s.size();
    while (b < e && space(s[b])) ++b;
    while (e > b && space(s[e - 1])) --e;
    const std::string_view text(s.data() + b, e - b);
    if (!text.starts_with("<?xml") && !text.starts_with("<svg")) return false;
    if (!text.ends_with("</svg>")) return false;
    for (std::size_t at = text.find("<svg"); at != std::string_view::npos; at = text.find("<svg", at + 1)) {
        const char next = at + 4 < text.size() ? text[at + 4] : '\0';
        if (space(next) || next == '>' || next == '/') return true;  // an element, not e.g. <svgfoo
    }
    return false;
}

}  // namespace tribo::plots
