# tribo_dem: the contact core (pure kernels, dem/contact) and the DEM engine (dem/engine).
add_subdirectory(geometry)

add_library(tribo_dem
  contact/pair_parameters.cpp
  engine/walls.cpp
  engine/neighbour_list.cpp
  engine/engine.cpp
  engine/lane_path.cpp
  engine/pair_batch.cpp
  engine/pair_scan.cpp
  engine/wall_batch.cpp
  engine/tube_batch.cpp
)
# The SIMD lane files (and the pair scan): no fused multiply-adds (AVX-512 has them), so every
# lane rounds as the one-contact code does (numerics/simd_lanes.h).
set_source_files_properties(engine/pair_batch.cpp engine/wall_batch.cpp engine/tube_batch.cpp engine/pair_scan.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(tribo_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_dem PUBLIC tribo_geometry Eigen3::Eigen)
add_subdirectory(records)
add_subdirectory(run)
add_subdirectory(charging)
add_subdirectory(liggghts)
