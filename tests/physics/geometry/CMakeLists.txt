# Tests of dem/geometry: one executable, one ctest entry per Boost.Test suite.
add_executable(test_geometry test_geometry.cpp test_mesh_distance.cpp test_baffle_stack.cpp)
target_link_libraries(test_geometry PRIVATE tribo_geometry Boost::unit_test_framework)

foreach(suite IN ITEMS
    helicoid_bruteforce
    helicoid_analytic
    helicoid_edges
    helicoid_inputs
    tube_plane_disc
    stl_output
    mesh_distance
    baffle_stack)
  add_test(NAME geometry.${suite} COMMAND test_geometry --run_test=${suite} --log_level=message)
endforeach()
