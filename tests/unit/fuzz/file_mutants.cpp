#include "mutators.h"

namespace tribo::fuzz {

namespace {
bool is_toml(InputFile f) { return f == InputFile::case_file || f == InputFile::materials; }
}  // namespace

std::vector<Mutant> file_mutants(InputFile f, const std::string& base, Rng& rng) {
    std::vector<Mutant> out;
    out.push_back(make(f, "empty_file", "empty file", Expect::reject, ""));
    for (int k = 0; k < 3; ++k) {
        // Truncation can leave a shorter valid file (a table cut off after a whole line).
        const std::size_t at = 1 + pick(rng, base.size() - 1);
        out.push_back(make(f, "truncation", "truncated to " + std::to_string(at) + " bytes", Expect::either, base.substr(0, at)));
    }
    for (int k = 0; k < 3; ++k) {
        std::string b = base;
        std::string where;
        for (int n = 0; n < 1 + k; ++n) {
            const std::size_t at = pick(rng, b.size());
            b[at] = static_cast<char>(pick(rng, 256));
            if (!where.empty()) where += ',';
            where += std::to_string(at);
        }
        // A changed byte may still leave valid input, or rename a file or a material: the error
        // may then name another file.
        Mutant m = make(f, "random_bytes", "random bytes at offsets " + where, Expect::either, b);
        m.any_file = true;
        out.push_back(m);
    }
    {
        std::string b(512, '\0');
        for (char& ch : b) ch = static_cast<char>(pick(rng, 256));
        out.push_back(make(f, "binary_garbage", "512 random bytes", Expect::reject, b));
    }
    // TOML 1.0 and the CSV reader allow either line end; a byte-order mark is not part of either
    // format but is what many editors write: accepting or rejecting it cleanly are both fine.
    const std::string bom = "\xEF\xBB\xBF";
    out.push_back(make(f, "utf8_bom", "UTF-8 byte-order mark in front", Expect::either, bom + base));
    std::string crlf;
    for (char ch : base) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    out.push_back(make(f, "crlf", "CRLF line ends", Expect::accept, crlf));
    Mutant dir = make(f, "directory", "a directory in place of the file", Expect::reject, "");
    dir.form = Form::directory;
    out.push_back(dir);
    Mutant absent = make(f, "missing_file", "the file does not exist", Expect::reject, "");
    absent.form = Form::absent;
    out.push_back(absent);
    if (is_toml(f)) {
        // 300 000 nested arrays or inline tables: a recursive parser must not overflow its stack.
        const std::size_t depth = 300000;
        out.push_back(make(f, "deep_nesting", "300000 nested arrays", Expect::reject,
                           base + "deep = " + std::string(depth, '[') + std::string(depth, ']') + "\n"));
        std::string inl = "deep = ";
        for (std::size_t k = 0; k < depth; ++k) inl += "{a=";
        inl += '1';
        inl.append(depth, '}');
        inl += '\n';
        out.push_back(make(f, "deep_nesting", "300000 nested inline tables", Expect::reject, base + inl));
    }
    return out;
}

}  // namespace tribo::fuzz
