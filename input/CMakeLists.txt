# tribo_input: loading and validating the input files (materials, DEM cases, declared inputs, the
# paper's tables as CSV, separator files); the data itself is in cases/
add_library(tribo_input
  toml_access.cpp
  toml_shape.cpp
  material_library.cpp
  dem_case.cpp
  unpublished.cpp
  csv_table.cpp
  csv_formats.cpp
  number_parse.cpp
  calibration_targets.cpp
  separator_file.cpp
  design_file.cpp
)
target_include_directories(tribo_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tribo_input PUBLIC tribo_io toml11::toml11 fmt::fmt Eigen3::Eigen)
target_compile_definitions(tribo_input PUBLIC TRIBO_DEFAULT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
