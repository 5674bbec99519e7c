# tribo_study: the studies of the paper built from the physics libraries: DEM jobs and their
# result folders, the pitch sweep, the reduced models beside the DEM, the feed study, the
# calibration and verification tables, the agreement criteria and the report with its figures.
# The program (app/) parses options and calls these; tests assert on their numbers.
find_package(Threads REQUIRED)
add_library(tribo_study STATIC
  context.cpp
  samples.cpp
  collision_setup.cpp
  verify_tables.cpp
  verify_runs.cpp
  dem_job.cpp
  run_limits.cpp
  dem_job_liggghts.cpp
  dem_restart.cpp
  crosscheck.cpp
  crosscheck_table.cpp
  input_runs.cpp
  fit_study.cpp
  honest_interval.cpp
  bare_tube.cpp
  parallel.cpp
  dem_all.cpp
  sweep.cpp
  sensitivity.cpp
  tornado_figure.cpp
  calibrate_tables.cpp
  charging_table_rows.cpp
  single_contact_input.cpp
  single_contact.cpp
  area_consistent.cpp
  area_consistent_tables.cpp
  pp_area_ratios.cpp
  reduced_all.cpp
  dem_case_match.cpp
  feed_study.cpp
  dem_results.cpp
  paper_figures.cpp
  report_figure.cpp
  paper_verification.cpp
  dem_comparison.cpp
  paper_unpublished.cpp
  paper_alternatives.cpp
  paper_crosscheck.cpp
  paper_agreement.cpp
  paper_report.cpp
)
target_include_directories(tribo_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_study PUBLIC Threads::Threads tribo_io tribo_plots tribo_reduced tribo_charging tribo_records
  tribo_run tribo_verify tribo_cases tribo_numerics fmt::fmt)
target_compile_definitions(tribo_study PUBLIC TRIBO_VERSION="${PROJECT_VERSION}")
if(TRIBO_HAVE_LIGGGHTS)
  target_link_libraries(tribo_study PUBLIC tribo_liggghts)
  target_compile_definitions(tribo_study PRIVATE TRIBO_HAVE_LIGGGHTS)
endif()
