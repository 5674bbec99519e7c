#pragma once
// The one reader of input files. Every file tribo reads whole (case and materials TOML, the CSV
// tables, text copied into a report) comes through read_input_file, which refuses what is not a
// regular file before reading a byte of it (a device such as /dev/zero, a FIFO, a socket, a
// folder), refuses a file over its kind's size limit, reads at most that limit, and stops with
// io::Interrupted when SIGINT, SIGTERM or SIGHUP asked to stop (io/interrupt.h). Refusals are
// InputError (exit 2) naming the file, the key "(file)" and the path; `origin` (e.g. "--saturation"
// or "charging.species_parameters in case.toml") says where the path came from.
#include <cstdint>
#include <string>

namespace tribo::io {

// Size limits per kind of input, each far above any real file of that kind and far below what
// would exhaust memory or time when read and parsed.
// A case, materials or unpublished-inputs TOML file is a few kB: 256 KiB is 18 times the largest
// shipped one (unpublished.toml, 14 kB). toml11 3.7 costs about a microsecond a byte and more
// the further into the file a value lies (measured: a 1 MiB file of 4096 keys 1.4 s, 256 KiB of
// one string 0.4 s, on a loaded 2-core machine), so this bound keeps any accepted file's parse
// under half a second; input/toml_access.cpp bounds its structure as well.
inline constexpr std::uintmax_t max_toml_bytes = 256u << 10;
// A parameter or paper table, a calibration target list, a sensitivity design: the largest shipped
// CSV is 140 kB, 64 MiB is 470 times that. A table is held as one std::string per cell (32 bytes
// however short), so 64 MiB of one-digit cells is about 1 GB in memory: the most to give a table.
inline constexpr std::uintmax_t max_csv_bytes = 64u << 20;
// A DEM result table (particles.csv: 155 bytes a particle, 13 cells): 46 kB for the 300 particles
// of a shipped sample, 16 MB for the 10^5-particle scale case; 512 MiB admits 3 million particles
// (about 1.5 GB in memory as cells).
inline constexpr std::uintmax_t max_dem_table_bytes = 512u << 20;
// A text file copied into a result (a fit's report, a sweep's table, a fingerprinted input).
inline constexpr std::uintmax_t max_text_bytes = 64u << 20;

// The whole file as bytes, read in chunks with the stop flag checked between them. `kind` names
// the expected format in errors ("TOML", "CSV").
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes, const std::string& kind,
                            const std::string& origin = "");

// A text file of at most max_text_bytes (read_input_file).
std::string read_whole_file(const std::string& path);

}  // namespace tribo::io
