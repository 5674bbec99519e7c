#pragma once
// Section 1 of `tribo paper`: the verification suite of the contact core (CVODE against the DEM
// stepper) as Markdown, its CSVs and its figures (plot 1), written into the report folder.
#include "input/material_library.h"
#include "io/result_folder.h"
#include "study/core/context.h"

#include <functional>
#include <string>

namespace tribo::study {

using PaperProgress = std::function<void(const std::string& step)>;

std::string verification_section(const input::MaterialLibrary& lib, const Context& ctx, const io::StagedDirectory& dir,
                                 const PaperProgress& progress);

}  // namespace tribo::study
