#pragma once
// The mutations: each takes a valid base file and a seeded generator and returns mutants with
// their expectations (see input_spec.h for the value ranges behind them).
#include "mutant.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace tribo::fuzz {

using Rng = std::mt19937_64;  // fixed seed: the same corpus on every run
// A draw in [0, n); the modulo keeps the corpus the same on every standard library.
inline std::size_t pick(Rng& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }

// Whole-file mutations for any file: empty, truncated, random bytes, binary garbage, UTF-8 BOM,
// CRLF line ends, a directory in its place, no file.
std::vector<Mutant> file_mutants(InputFile f, const std::string& base, Rng& rng);
// TOML key mutations: type changes, special and out-of-range numbers, hex, missing, unknown and
// duplicate keys and tables, unknown names, deep nesting.
std::vector<Mutant> toml_mutants(InputFile f, const std::string& base, Rng& rng, std::size_t per_kind);
// Inputs that hung or exhausted memory: a device, a FIFO, a file over the size limits; in TOML,
// 5000-deep dotted keys, an array of 10^6 elements, 2 * 10^5 keys; in a case, 60 000 channels,
// 20 000, 1100 and 257 extra species; in CSV, a header of 10^5 columns. Each must be refused fast.
std::vector<Mutant> size_mutants(InputFile f, const std::string& base);
// CSV mutations: special, out-of-range and garbage cells, hex, empty cells, header only, a
// dropped, renamed or extra column, a doubled row.
std::vector<Mutant> csv_mutants(InputFile f, const std::string& base, Rng& rng, std::size_t per_kind);

}  // namespace tribo::fuzz
