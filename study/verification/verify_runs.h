#pragma once
// What `tribo verify normal|oblique|convergence|timestep|apparatus|golden` runs once its options
// are parsed: the collision resolved against the materials file, the tables printed, and the
// numbers of the last table written to a CSV when one is named.
#include "study/core/context.h"
#include "study/verification/collision_setup.h"
#include "study/verification/verify_tables.h"

#include <map>
#include <string>

namespace tribo::study {

// `text` (or choice.text): the user's text of each option given, for messages. A `csv` naming a
// folder, or in a folder that does not exist, is refused before any work.
// One collision, CVODE beside the stepper; dt_s = 0: the collision's largest safe dt.
void run_verify_impact(const Context& ctx, const CollisionChoice& choice, bool oblique, double dt_s, const std::string& csv);
// dt0_s = 0: t_c / 10. Both dashpot velocities are tabulated, the chosen one last (its numbers go to csv).
void run_verify_convergence(const Context& ctx, const CollisionChoice& choice, double dt0_s, int levels, double phase,
                            const std::string& csv);
// radius_mm: the particle radius [mm] of settings (whose radius_m is ignored).
void run_verify_timestep(const Context& ctx, TimestepSettings settings, double radius_mm, const std::string& csv,
                         const std::map<std::string, std::string>& text = {});
// Every collision of the tables is checked against verify/validity.h before any is run: a drop
// height or dt outside what the model and the stepper can resolve is refused by its option.
void run_verify_apparatus(const Context& ctx, const verify::ApparatusSettings& settings, const std::string& csv,
                          const std::map<std::string, std::string>& text = {});
// Writes the golden answers normal.out and oblique.out into folder.
void write_verify_golden(const std::string& folder);

}  // namespace tribo::study
