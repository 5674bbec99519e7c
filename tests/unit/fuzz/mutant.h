#pragma once
// One fuzz input: a base input set with one file replaced (new bytes, a directory in its place,
// or no file at all), what the program must do with it, and what its error must name.
#include "input_spec.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tribo::fuzz {

enum class Expect {
    reject,  // nonsense: exit 2 with an error naming the file, the key and the value
    accept,  // a valid variant of a valid input: exit 0
    either,  // may be valid or not: exit 0 (clean outputs) or 2 (a well-formed error)
};

// What takes the file's place: bytes, a directory, nothing, a symbolic link to the device
// /dev/zero (endless zero bytes), a FIFO with no writer (opening it blocks), or a sparse file of
// `sparse_bytes` (no disk used) that is over every size limit.
enum class Form { bytes, directory, absent, device, fifo, sparse };

struct Mutant {
    std::string category;     // e.g. "nan", "missing_key": for the per-category counts
    InputFile file;           // which input file of the set is replaced
    std::string description;  // what was done, for failure reports
    Expect expect = Expect::either;
    Form form = Form::bytes;
    std::string bytes;
    // The file the error must name, relative to the run folder; empty: the replaced file.
    std::string error_file;
    bool any_file = false;             // random bytes may rewrite a path or a name: any file will do
    std::vector<std::string> keys;     // the error's key must contain one of these (empty: any key)
    std::vector<std::string> values;   // the error's value must equal one of these (empty: any value);
                                       // numbers compare as numbers (the program may print 1e+300)
    std::vector<std::string> mentions; // strings the error text must contain (a duplicated key's name)
    std::uintmax_t sparse_bytes = 0;   // Form::sparse: the file's size
    // A rejection that must come before parsing (a device, a FIFO, a file or a structure over a
    // bound) must also come fast: within this many seconds of wall time (0: no bound but the
    // per-run limit). Mutators set it to kRefusalSeconds.
    double max_seconds = 0.0;
};

// The time bound of a refusal before parsing: a fifth of the per-run limit (2 s in the release tree,
// 8 s in the sanitizer tree). Refusing costs milliseconds (one stat, one linear pre-scan); a sound
// tiny run 0.1-0.2 s of CPU; before the bounds these inputs took from 27 s to hours or never ended.
inline constexpr double kRefusalSeconds = TRIBO_FUZZ_TIMEOUT_S / 5.0;

// A mutant of `f` whose replacement is `bytes`.
inline Mutant make(InputFile f, const std::string& category, const std::string& description, Expect e, std::string bytes) {
    Mutant m;
    m.category = category;
    m.file = f;
    m.description = description;
    m.expect = e;
    m.bytes = std::move(bytes);
    return m;
}

}  // namespace tribo::fuzz
