#pragma once
// A design study file (cases/design/*.toml, read by `tribo design`), as plain data: the sample and
// the declared inputs in force, the design variables with their ranges and kinds, the
// constraints, the objectives, and the plan (points, replicates, confirmation). SI inside: the
// file's mm are metres here; angles stay in degrees as everywhere in tribo.
#include <cstdint>
#include <string>
#include <vector>

namespace tribo::model {

enum class VariableKind { continuous, integer, choice };

struct DesignVariable {
    std::string name;  // one of design_variable_names() (input/design_file.h)
    VariableKind kind = VariableKind::continuous;
    double min = 0.0, max = 0.0;  // continuous and integer
    std::vector<double> values;   // choice: the allowed values
};

// outcome >= bound (at_least) or outcome <= bound (at_most); the outcome by its name
// (study/design: the outcome names of a run).
struct DesignConstraint {
    std::string outcome;
    bool at_least = true;
    double bound = 0.0;
};

struct DesignObjective {
    std::string outcome;
    bool maximise = true;
};

struct DesignSpec {
    std::string source_file, name;
    std::string sample_case;   // resolved path
    std::string inputs_file;   // declared input values in force (tribo fit's calibrated_inputs.toml), or empty
    bool near_field = false;
    std::uint64_t seed = 1;    // of the design's points and the first replicate's DEM seed
    int points = 0, replicates = 0, confirmation_replicates = 0;
    std::vector<DesignVariable> variables;
    bool no_clogging = true;   // a design with a clogged replicate is never chosen
    double min_tube_to_particle_diameter = 0.0;  // tube bore / largest particle diameter
    std::vector<DesignConstraint> constraints;
    std::vector<DesignObjective> objectives;  // one or two
};

}  // namespace tribo::model
