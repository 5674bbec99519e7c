# tribo_study: the studies of the paper built from the physics libraries, one library per
# subfolder, low to high (each links and includes only those before it; tools/include-graph.py
# checks the includes):
#   core          the context of a study, the samples, the agreement criteria, the experiments,
#                 parallel runs, run limits
#   calibration   the charging tables of Tables 3-6, single contacts, the area-consistent kappa_c
#   verification  the single collisions of `tribo verify` and their tables
#   job           one DEM run on either engine: `tribo dem`, its records, restarts, input overlays
#   campaigns     many runs: dem --all, the sweep, the bare tube, dem-results, the cross-check, the
#                 reduced models beside the DEM, the feed study, the range widened by the fit's CIs
#   inputs        the unpublished inputs: Morris screening (tornado), the fit
#   design        a charger's product through a free-fall separator (grade, recovery)
#   report        `tribo paper`: its sections and figures
# The program (app/) parses options and calls these; tests assert on their numbers.
find_package(Threads REQUIRED)
function(tribo_study_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(tribo_study_${name} STATIC ${ARG_SOURCES})
  target_include_directories(tribo_study_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(tribo_study_${name} PUBLIC ${ARG_LIBS})
endfunction()
add_subdirectory(core)
add_subdirectory(calibration)
add_subdirectory(verification)
add_subdirectory(job)
add_subdirectory(campaigns)
add_subdirectory(inputs)
add_subdirectory(design)
add_subdirectory(report)
# Everything above, for the program, the benchmarks and the tests.
add_library(tribo_study INTERFACE)
target_link_libraries(tribo_study INTERFACE tribo_study_report tribo_study_design tribo_study_inputs tribo_study_campaigns
  tribo_study_job tribo_study_verification tribo_study_calibration tribo_study_core)
