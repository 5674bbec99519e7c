# tribo_bench: the benchmarks behind `tribo bench` (figures only, never timing asserts) and the
# LIGGGHTS decks of the same workloads (liggghts/).
add_library(tribo_bench STATIC
  bench_dem.cpp
  bench_kernels.cpp
  bench_reduced.cpp
)
target_include_directories(tribo_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_bench PUBLIC tribo_study GSL::gsl fmt::fmt)
