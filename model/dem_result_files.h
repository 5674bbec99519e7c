#pragma once
// The files of a DEM result folder that the reduced model and the report read (formats:
// docs/formats.md), named once for the writer (study/job/dem_job), the readers (reduced/) and the
// compact copies of `tribo dem-results`.
#include <array>
#include <string_view>

namespace tribo::model {

inline constexpr std::string_view particles_file = "particles.csv";
inline constexpr std::string_view contact_stats_file = "contact_stats.csv";
inline constexpr std::string_view dA_distribution_file = "dA_distribution.csv";
inline constexpr std::string_view summary_file = "summary.csv";

// What a run must hold for `tribo reduced`, `tribo feed` and `tribo paper`.
inline constexpr std::array<std::string_view, 4> statistics_files{particles_file, contact_stats_file,
                                                                  dA_distribution_file, summary_file};

}  // namespace tribo::model
