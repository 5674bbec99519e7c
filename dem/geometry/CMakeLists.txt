# tribo_geometry: charger walls (tube, helicoid baffle, plane, disc) and closest-point queries;
# triangle meshes of the walls and their ASCII STL output. Pure geometry, SI units.
add_library(tribo_geometry
  helicoid_baffle.cpp
  helicoid_closest_point.cpp
  baffle_stack.cpp
  tube.cpp
  plane.cpp
  baffle_mesh.cpp
  tube_mesh.cpp
  stl_writer.cpp
  mesh_distance.cpp
)
target_include_directories(tribo_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_geometry PUBLIC Eigen3::Eigen)
# The tube's closest point is written over lanes (numerics/simd_lanes.h): no fused multiply-adds, so
# that one point rounds as the engine's lanes do.
set_source_files_properties(tube.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
