#pragma once
// Section 1 of `tribo paper`: the verification suite of the contact core (CVODE against the DEM
// stepper) as Markdown, its CSVs and its figures (plot 1), written into the report folder.
#include "study/context.h"
#include "io/output.h"
#include "cases/material_library.h"

#include <functional>
#include <string>

namespace tribo::study {

using PaperProgress = std::function<void(const std::string& step)>;

std::string verification_section(const cases::MaterialLibrary& lib, const Context& ctx, const io::StagedDirectory& dir,
                                 const PaperProgress& progress);

}  // namespace tribo::study
