# The tribo program: main.cpp and one thin cli_*.cpp per subcommand (options, then a call into
# study/ or bench/).
add_executable(tribo
  main.cpp
  cli_verify.cpp
  cli_paper.cpp
  cli_dem.cpp
  cli_sweep.cpp
  cli_fit.cpp
  cli_crosscheck.cpp
  cli_sensitivity.cpp
  cli_bench.cpp
  cli_calibrate.cpp
  cli_reduced.cpp
  cli_feed.cpp
  cli_separate.cpp
  cli_dem_results.cpp
)
target_include_directories(tribo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo PRIVATE tribo_study tribo_bench CLI11::CLI11 fmt::fmt)
