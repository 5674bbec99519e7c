# tribo_contact_samples: reproducible overlapping contacts for the lane kernels, the fixtures of
# `tribo bench kernels` and of the bit-for-bit lane tests (not part of the DEM library).
add_library(tribo_contact_samples STATIC contact_samples.cpp)
target_include_directories(tribo_contact_samples PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_contact_samples PUBLIC tribo_dem)

# tribo_bench: the benchmarks behind `tribo bench` (figures only, never timing asserts) and the
# LIGGGHTS decks of the same workloads (liggghts/).
add_library(tribo_bench STATIC
  bench_dem.cpp
  bench_kernels.cpp
  bench_near_field.cpp
  bench_reduced.cpp
  bench_scale.cpp
)
target_include_directories(tribo_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_bench PUBLIC tribo_study tribo_contact_samples GSL::gsl fmt::fmt)
if(TRIBO_HAVE_LIGGGHTS)
  target_compile_definitions(tribo_bench PRIVATE TRIBO_HAVE_LIGGGHTS)
endif()
