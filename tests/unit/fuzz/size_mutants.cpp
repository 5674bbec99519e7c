#include "mutators.h"

#include <utility>

namespace tribo::fuzz {

namespace {
bool is_toml(InputFile f) { return f == InputFile::case_file || f == InputFile::materials; }

// A rejection that must come before parsing and fast (mutant.h: kRefusalSeconds).
Mutant refusal(InputFile f, const std::string& category, const std::string& description, std::string bytes,
               std::vector<std::string> keys) {
    Mutant m = make(f, category, description, Expect::reject, std::move(bytes));
    m.keys = std::move(keys);
    m.max_seconds = kRefusalSeconds;
    return m;
}

std::string repeat(const std::string& s, std::size_t n, const std::string& sep) {
    std::string out;
    out.reserve(n * (s.size() + sep.size()));
    for (std::size_t k = 0; k < n; ++k) out += (k ? sep : "") + s;
    return out;
}
}  // namespace

std::vector<Mutant> size_mutants(InputFile f, const std::string& base) {
    std::vector<Mutant> out;
    // What is not a regular file: the error names the file and its key "(file)".
    Mutant dev = refusal(f, "device", "a symbolic link to /dev/zero", "", {"(file)"});
    dev.form = Form::device;
    out.push_back(dev);
    Mutant fifo = refusal(f, "fifo", "a FIFO no one writes to", "", {"(file)"});
    fifo.form = Form::fifo;
    out.push_back(fifo);
    // 1 GiB of zeros without a byte on disk: over every size limit (io/input_file.h).
    Mutant sparse = refusal(f, "oversize", "a sparse file of 1 GiB", "", {"(file)"});
    sparse.form = Form::sparse;
    sparse.sparse_bytes = std::uintmax_t{1} << 30;
    out.push_back(sparse);
    if (is_toml(f)) {
        // 5000 levels of dotted keys in 10 kB: toml11 builds one table per part.
        const std::string dotted = repeat("a", 5000, ".");
        out.push_back(refusal(f, "dotted_depth", "a table header 5000 dotted keys deep", base + "\n[" + dotted + "]\n", {"line"}));
        out.push_back(refusal(f, "dotted_depth", "a key 5000 dotted parts deep", base + "\n[zz]\n" + dotted + " = 1\n", {"line"}));
        // 10^6 elements (2 MB: over the TOML size limit) and 5000 (10 kB: over the array bound).
        out.push_back(refusal(f, "huge_array", "an array of 10^6 elements",
                              base + "\n[zz]\nbig = [" + repeat("1", 1000000, ",") + "]\n", {"(file)"}));
        out.push_back(refusal(f, "huge_array", "an array of 5000 elements",
                              base + "\n[zz]\nbig = [" + repeat("1", 5000, ",") + "]\n", {"line"}));
        out.push_back(refusal(f, "many_values", "5000 keys", base + "\n[zz]\n" + [] {
            std::string s;
            for (int k = 0; k < 5000; ++k) {
                s += 'k';
                s += std::to_string(k);
                s += " = 1\n";
            }
            return s;
        }(), {"(values)"}));
    }
    if (f == InputFile::case_file) {
        // Channels (each of min, avg, max may appear once): 60 000 (420 kB: over the size limit),
        // 2000 (over the array bound), 4 (over the case's bound).
        const std::string ch = "channels = [\"min\", \"avg\", \"max\"]";
        const std::size_t at = base.find(ch);
        if (at != std::string::npos)
            for (const auto& [n, key] : {std::pair<std::size_t, const char*>{60000, "(file)"}, {2000, "line"}, {4, "charging.channels"}}) {
                std::string b = base;
                b.replace(at, ch.size(), "channels = [" + repeat("\"min\"", n, ", ") + "]");
                out.push_back(refusal(f, "many_channels", std::to_string(n) + " charge channels", b, {key}));
            }
        // Species, each a valid one of one particle: 20 000 (1.4 MB: over the size limit), 1100
        // (over the table bound) and 257 (over the species bound of a case, input/dem_case.cpp).
        const std::size_t charger = base.find("[charger]");
        if (charger != std::string::npos)
            for (const auto& [n, key] : {std::pair<std::size_t, const char*>{20000, "(file)"}, {1100, "(tables)"}, {257, "species"}}) {
                std::string species;
                for (std::size_t k = 0; k < n; ++k)
                    species += "[[species]]\nname = \"S" + std::to_string(k) + "\"\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 1\n\n";
                std::string b = base;
                b.insert(charger, species);
                out.push_back(refusal(f, "many_species", std::to_string(n) + " more species", b, {key}));
            }
    } else if (!is_toml(f)) {
        // A header of 10^5 columns (the header's duplicate check and every lookup were linear in it).
        std::string cols;
        for (int k = 0; k < 100000; ++k) cols += ",x" + std::to_string(k);
        std::string b = base;
        // The first line that is not a comment is the header.
        std::size_t header_end = 0;
        for (std::size_t pos = 0; pos < b.size();) {
            const std::size_t e = b.find('\n', pos);
            if (b[pos] != '#') {
                header_end = e == std::string::npos ? b.size() : e;
                break;
            }
            pos = e == std::string::npos ? b.size() : e + 1;
        }
        b.insert(header_end, cols);
        // Either the widened rows are refused (the data rows have fewer cells) or, read as a
        // table, the file is refused for its rows; both name the file, and both must be fast.
        out.push_back(refusal(f, "wide_header", "10^5 more columns in the header", b, {}));
    }
    return out;
}

}  // namespace tribo::fuzz
