# tribo_charging: the tribocharging model's parameters and kernels (Eqs. 11-19).
add_library(tribo_charging
  calibration.cpp
  charge_tracker.cpp
  charging_setup.cpp
  near_field.cpp
  near_field_sources.cpp
)
target_include_directories(tribo_charging PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_charging PUBLIC tribo_input tribo_dem tribo_geometry fmt::fmt)
