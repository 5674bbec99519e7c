#include "mutators.h"
#include "toml_lines.h"

#include <cmath>
#include <string>

namespace tribo::fuzz {

namespace {

struct NumberValue {
    const char* category;
    const char* text;  // as written into the file (valid TOML)
    double value;      // what it means
};
// Special and out-of-range numbers; 0x10 is a valid TOML integer (16).
const NumberValue kNumbers[] = {
    {"nan", "nan", std::nan("")},        {"inf", "inf", INFINITY}, {"inf", "-inf", -INFINITY},
    {"huge", "1e300", 1e300},            {"negative", "-1.5", -1.5}, {"zero", "0", 0.0},
    {"hex_number", "0x10", 16.0},
};

// `n` entries drawn without repetition from those for which keep(entry) holds.
template <class Keep>
std::vector<const TomlEntry*> draw(const TomlLines& t, Rng& rng, std::size_t n, Keep keep) {
    std::vector<const TomlEntry*> pool;
    for (const TomlEntry& e : t.entries)
        if (keep(e)) pool.push_back(&e);
    std::vector<const TomlEntry*> out;
    while (!pool.empty() && out.size() < n) {
        const std::size_t k = pick(rng, pool.size());
        out.push_back(pool[k]);
        pool.erase(pool.begin() + static_cast<long>(k));
    }
    return out;
}

// Keys that name another file or a material: a wrong value there is an error about that name.
// (a pair's `materials` is an array of names, not a file).
bool names_a_file(const std::string& key) { return key == "materials" || key == "species_parameters" || key == "pair_parameters"; }
bool names_a_material(const std::string& key) { return key == "material" || key == "wall_material"; }

}  // namespace

std::vector<Mutant> toml_mutants(InputFile f, const std::string& base, Rng& rng, std::size_t per_kind) {
    const TomlLines t = TomlLines::parse(base);
    std::vector<Mutant> out;
    auto is_number = [](const TomlEntry& e) { return e.kind == TomlKind::number; };

    // Special and out-of-range numbers: rejected outside the key's range, either outcome inside.
    for (const NumberValue& nv : kNumbers) {
        for (const TomlEntry* e : draw(t, rng, per_kind, is_number)) {
            const auto domain = number_domain(f, e->key);
            const bool inside = domain && domain->contains(nv.value);
            Mutant m = make(f, nv.category, e->dotted() + " = " + nv.text, inside ? Expect::either : Expect::reject,
                            t.with_value(*e, nv.text));
            m.keys = {e->dotted()};
            // The tube's width and the radius and thickness are checked against each other: a
            // narrow tube may be reported at the particle that no longer fits.
            if (e->key == "tube_inner_diameter_mm") m.keys = {e->dotted(), "radius_mm", "baffle_thickness_mm"};
            m.values = {nv.text, std::string(nv.text) == "0x10" ? "16" : nv.text};
            out.push_back(m);
        }
    }
    // Type changes: each kind of value replaced by one of another kind.
    for (const TomlEntry* e : draw(t, rng, 2 * per_kind, [](const TomlEntry&) { return true; })) {
        const char* replacement = e->kind == TomlKind::string    ? "42"
                                  : e->kind == TomlKind::number  ? "\"12\""
                                  : e->kind == TomlKind::boolean ? "\"yes\""
                                                                 : "7";
        Mutant m = make(f, "type_change", e->dotted() + " = " + replacement, Expect::reject, t.with_value(*e, replacement));
        m.keys = {e->dotted()};
        m.values = {e->kind == TomlKind::number ? "12" : e->kind == TomlKind::boolean ? "yes" : replacement};
        out.push_back(m);
    }
    for (const TomlEntry* e : draw(t, rng, per_kind, is_number)) {
        Mutant m = make(f, "type_change", e->dotted() + " = [1, 2]", Expect::reject, t.with_value(*e, "[1, 2]"));
        m.keys = {e->dotted()};
        out.push_back(m);
    }
    // Names: an unknown material, a file that does not exist.
    for (const TomlEntry& e : t.entries) {
        if (names_a_material(e.key)) {
            Mutant m = make(f, "unknown_name", e.dotted() + " = \"Unobtainium\"", Expect::reject,
                            t.with_value(e, "\"Unobtainium\""));
            m.keys = {e.dotted()};
            m.values = {"Unobtainium"};
            out.push_back(m);
        } else if (names_a_file(e.key) && e.kind == TomlKind::string) {
            Mutant m = make(f, "unknown_name", e.dotted() + " = \"no-such-file\"", Expect::reject,
                            t.with_value(e, "\"no-such-file\""));
            m.error_file = "no-such-file";  // the loader of that file reports it cannot open it
            out.push_back(m);
        } else if (e.key == "channels") {
            Mutant m = make(f, "unknown_name", e.dotted() + " = [\"median\"]", Expect::reject, t.with_value(e, "[\"median\"]"));
            m.keys = {e.dotted()};
            m.values = {"median"};
            out.push_back(m);
        } else if (e.key == "materials" && e.kind == TomlKind::array) {
            Mutant m = make(f, "unknown_name", e.dotted() + " = [\"PTFE\", \"Unobtainium\"]", Expect::reject,
                            t.with_value(e, "[\"PTFE\", \"Unobtainium\"]"));
            m.keys = {e.dotted()};
            m.values = {"Unobtainium"};
            out.push_back(m);
        }
    }
    // Missing keys: required ones must be reported, optional ones fall back to their default.
    for (const TomlEntry* e : draw(t, rng, 2 * per_kind, [](const TomlEntry&) { return true; })) {
        const bool required = required_key(f, e->table, e->key);
        Mutant m = make(f, "missing_key", "without " + e->dotted(), required ? Expect::reject : Expect::either,
                        t.without_line(e->line));
        if (required) m.keys = {e->dotted()};
        out.push_back(m);
    }
    // Unknown keys in a table (or at the top) and an unknown table: a misspelt key must not be ignored.
    for (std::size_t k = 0; k < std::min<std::size_t>(per_kind, t.headers.size()); ++k) {
        const TomlHeader& h = t.headers[pick(rng, t.headers.size())];
        Mutant m = make(f, "unknown_key", h.table + ".bogus_key = 1", Expect::reject, t.with_line_after(h.line, "bogus_key = 1"));
        m.keys = {h.table + ".bogus_key"};
        m.values = {"1"};
        out.push_back(m);
    }
    {
        Mutant m = make(f, "unknown_key", "[bogus_table] at the end", Expect::reject, base + "\n[bogus_table]\nx = 1\n");
        m.keys = {"bogus_table"};
        out.push_back(m);
        Mutant root = make(f, "unknown_key", "bogus_root = 1 at the top", Expect::reject, "bogus_root = 1\n" + base);
        root.keys = {"bogus_root"};
        root.values = {"1"};
        out.push_back(root);
    }
    // Duplicate keys and tables are invalid TOML; the error must point at the key.
    for (const TomlEntry* e : draw(t, rng, per_kind, [](const TomlEntry&) { return true; })) {
        Mutant m = make(f, "duplicate_key", e->dotted() + " twice", Expect::reject, t.with_line_doubled(e->line));
        m.mentions = {e->key};
        out.push_back(m);
    }
    for (const TomlHeader& h : t.headers) {
        if (h.table.find('[') != std::string::npos) continue;  // [[array]] headers may repeat
        Mutant m = make(f, "duplicate_key", "[" + h.table + "] twice", Expect::reject, base + "\n[" + h.table + "]\n");
        m.mentions = {h.table};
        out.push_back(m);
        break;
    }
    return out;
}

}  // namespace tribo::fuzz
