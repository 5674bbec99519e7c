# tribo_dem: the contact core (pure kernels) and, later, the DEM engine.
add_library(tribo_dem
  contact/contact_law.cpp
)
target_include_directories(tribo_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_dem PUBLIC Eigen3::Eigen)
add_subdirectory(geometry)
