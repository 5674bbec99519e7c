# The tribo program: subcommand parsing and wiring only.
add_library(tribo_app STATIC
  context.cpp
  output.cpp
  collision_setup.cpp
  verify_tables.cpp
  cli_verify.cpp
  cli_paper.cpp
  cli_dem.cpp
  dem_job.cpp
  interrupt.cpp
  progress.cpp
  parallel.cpp
  dem_all.cpp
  sweep.cpp
  cli_sweep.cpp
  bench_dem.cpp
  bench_kernels.cpp
  bench_reduced.cpp
  calibrate_tables.cpp
  cli_calibrate.cpp
  cli_reduced.cpp
  reduced_all.cpp
  feed_study.cpp
  cli_feed.cpp
  dem_results.cpp
  paper_figures.cpp
  report_figure.cpp
  paper_verification.cpp
  paper_report.cpp
)
target_include_directories(tribo_app PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(tribo_app PUBLIC Threads::Threads tribo_plots tribo_reduced tribo_charging tribo_records tribo_run tribo_verify tribo_cases tribo_contact_samples CLI11::CLI11 fmt::fmt)

add_executable(tribo main.cpp)
target_link_libraries(tribo PRIVATE tribo_app)
target_compile_definitions(tribo PRIVATE TRIBO_VERSION="${PROJECT_VERSION}")
target_compile_definitions(tribo_app PUBLIC TRIBO_VERSION="${PROJECT_VERSION}")
