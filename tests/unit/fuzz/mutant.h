#pragma once
// One fuzz input: a base input set with one file replaced (new bytes, a directory in its place,
// or no file at all), what the program must do with it, and what its error must name.
#include "input_spec.h"

#include <string>
#include <utility>
#include <vector>

namespace tribo::fuzz {

enum class Expect {
    reject,  // nonsense: exit 2 with an error naming the file, the key and the value
    accept,  // a valid variant of a valid input: exit 0
    either,  // may be valid or not: exit 0 (clean outputs) or 2 (a well-formed error)
};

enum class Form { bytes, directory, absent };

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
};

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
